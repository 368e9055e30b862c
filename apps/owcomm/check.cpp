// `owcomm check [SCENARIO...]`: runs every scenario with an expect: block (default: the data
// folder's scenarios/*.yaml) and fails, naming scenario and metric, when any expectation does
// not hold — max/min/booleans on every seed 1..N of a scenario with check_seeds: N (or --seeds N),
// mean_max/mean_min on the mean over those seeds. Scenarios named in a --pending file are run and
// printed but their failures do not fail the check.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>

#include "inspect.hpp"
#include "ow/scenarios/capturability.hpp"
#include "ow/scenarios/run_folder.hpp"
#include "ow/scenarios/runner.hpp"
#include "ow/scenarios/scenario_loader.hpp"
#include "ow/scenarios/sweep.hpp"
#include "scenario_cli.hpp"

namespace ow::cli {
namespace {

namespace sc = ow::scenarios;
namespace fs = std::filesystem;

struct CheckArgs {
  std::vector<std::string> files;
  std::string dir;
  std::vector<std::string> sets;
  int jobs = 1;
  std::string out;
  int seeds = 0;        // > 0: every scenario on seeds 1..seeds (else its check_seeds)
  std::string pending;  // file of scenario names whose failures are only reported
};

/// One scenario's outcome.
struct Checked {
  std::string name;
  std::vector<sc::ExpectationResult> results;
  double wall_s = 0.0;
  std::string error;  // simulation error, if any
};

Checked checkOne(const sc::ScenarioSpec& spec, const CheckArgs& a) {
  Checked c;
  c.name = spec.name;
  const auto start = std::chrono::steady_clock::now();
  sc::RunOptions options;
  options.repo_root = dataDir();
  try {
    if (spec.sweep) {
      // a sweep scenario: its bisection along its direction gives max_recovered_impulse_ns
      const sc::CapturabilityResult r =
          sc::bisectRecoverableImpulse(spec, spec.sweep->direction, "custom", options);
      sc::MetricValues m{{"max_recovered_impulse_ns", r.recovered_ns}};
      c.results = sc::evaluateExpectations(spec.expect, m);
    } else {
      // each run's folder replaced as a whole, as `owcomm run --out` does (run_folder.hpp):
      // DIR/<scenario>/, DIR/<scenario>_seed<N>/ on several seeds
      const std::string seed = "_seed" + std::to_string(spec.seed);
      std::optional<sc::RunFolder> folder;
      if (!a.out.empty())
        folder.emplace(fs::path(a.out) / (spec.name + (spec.check_seeds > 1 ? seed : "")));
      if (folder) options.out_dir = folder->staging();
      // every expectation, the mean bounds too (a single run leaves those out of its summary)
      c.results =
          sc::evaluateExpectations(spec.expect, sc::runScenario(spec, options).summary.metrics);
      if (folder) folder->publish();
    }
  } catch (const sc::SimulationError& e) {
    c.error = e.what();
  }
  c.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return c;
}

/// The scenario files: given, or every *.yaml of the folder, sorted.
std::vector<fs::path> scenarioFiles(const CheckArgs& a) {
  std::vector<fs::path> files(a.files.begin(), a.files.end());
  if (!files.empty()) return files;
  const fs::path dir = a.dir.empty() ? dataDir() / "scenarios" : fs::path(a.dir);
  if (!fs::is_directory(dir)) throw UsageError("--dir: not a folder: " + dir.string());
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.is_regular_file() && e.path().extension() == ".yaml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

/// Every (scenario, seed) run of the check, loaded first: a malformed file stops the check
/// before anything runs. A scenario on N > 1 seeds is loaded with --set seed=1..N.
std::vector<sc::ScenarioSpec> checkRuns(const CheckArgs& a) {
  std::vector<sc::ScenarioSpec> runs;
  for (const fs::path& f : scenarioFiles(a)) {
    sc::ScenarioSpec s = sc::loadScenarioFile(f, a.sets);
    if (s.expect.empty()) continue;
    const int n = a.seeds > 0 ? a.seeds : s.check_seeds;
    s.check_seeds = std::max(1, n);  // from here: the number of seeds this check runs
    if (n <= 1) {
      runs.push_back(std::move(s));
      continue;
    }
    for (int seed = 1; seed <= n; ++seed) {
      std::vector<std::string> sets = a.sets;
      sets.push_back("seed=" + std::to_string(seed));
      runs.push_back(sc::loadScenarioFile(f, sets));
      runs.back().check_seeds = n;
    }
  }
  if (runs.empty()) throw UsageError("no scenario with an expect: block");
  return runs;
}

/// The scenario names of a --pending file: one per line, '#' starts a comment.
std::set<std::string> pendingNames(const std::string& path) {
  std::set<std::string> names;
  if (path.empty()) return names;
  std::ifstream in(path);
  if (!in) throw UsageError("--pending: cannot read " + path);
  for (std::string line; std::getline(in, line);) {
    line = line.substr(0, line.find('#'));
    line.erase(0, line.find_first_not_of(" \t"));
    line.erase(line.find_last_not_of(" \t\r") + 1);
    if (!line.empty()) names.insert(line);
  }
  return names;
}

/// Per scenario (in run order) and expectation (in file order): the gate over the scenario's seeds.
std::vector<std::pair<std::string, std::vector<sc::SeedGate>>> gatesOf(
    const std::vector<Checked>& runs) {
  std::vector<std::pair<std::string, std::vector<std::vector<sc::ExpectationResult>>>> per_seed;
  for (const Checked& c : runs) {
    if (per_seed.empty() || per_seed.back().first != c.name) per_seed.push_back({c.name, {}});
    auto& results = per_seed.back().second;
    results.resize(std::max(results.size(), c.results.size()));
    for (std::size_t i = 0; i < c.results.size(); ++i) results[i].push_back(c.results[i]);
  }
  std::vector<std::pair<std::string, std::vector<sc::SeedGate>>> out;
  for (const auto& [name, results] : per_seed) {
    out.push_back({name, {}});
    for (const auto& r : results) out.back().second.push_back(sc::gateOverSeeds(r));
  }
  return out;
}

/// "REGRESSION scenario: metric worst = V (max X) on k/N seeds" or "... metric mean = V over N
/// seeds (mean_max X)": which of the two failed.
std::string failureLine(const std::string& name, const sc::SeedGate& g, bool is_pending) {
  const sc::ExpectationResult& e = g.worst;
  std::ostringstream out;
  out << "owcomm check: " << (is_pending ? "PENDING " : "REGRESSION ") << name << ": " << e.metric;
  if (sc::isMeanOp(e.op)) {
    out << " mean = " << g.mean << " over " << g.seeds << " seed" << (g.seeds > 1 ? "s" : "")
        << " (" << sc::toString(e.op) << " " << e.threshold << ")";
  } else {
    out << (g.seeds > 1 ? " worst = " : " = ") << e.value << " (" << sc::toString(e.op) << " "
        << e.threshold << ")";
    if (g.seeds > 1) out << " on " << g.failed_seeds << "/" << g.seeds << " seeds";
  }
  return out.str() + "\n";
}

/// The table (worst and mean over the seeds; the failed column: seeds that fail a per-seed bound,
/// or "mean" for a failed mean bound), then one stderr line per failed gate: REGRESSION, or PENDING
/// for a scenario of the pending list. Returns the number of failed gates that count.
int printGates(const std::vector<std::pair<std::string, std::vector<sc::SeedGate>>>& scenarios,
               const std::set<std::string>& pending) {
  char line[384];
  std::snprintf(line, sizeof(line), "%-30s %-30s %12s %12s %-8s %12s %6s  %s\n", "scenario",
                "metric", "worst", "mean", "op", "threshold", "failed", "result");
  std::cout << line;
  int failed = 0, total = 0;
  std::ostringstream notes;
  for (const auto& [name, gates] : scenarios) {
    const bool is_pending = pending.count(name) != 0;
    for (const sc::SeedGate& g : gates) {
      const sc::ExpectationResult& e = g.worst;
      const char* result = g.pass ? "pass" : (is_pending ? "PENDING" : "FAIL");
      const std::string seeds =
          sc::isMeanOp(e.op) ? (g.pass ? "-" : "mean")
                             : std::to_string(g.failed_seeds) + "/" + std::to_string(g.seeds);
      std::snprintf(line, sizeof(line), "%-30s %-30s %12.6g %12.6g %-8s %12.6g %6s  %s\n",
                    name.c_str(), e.metric.c_str(), e.value, g.mean, sc::toString(e.op),
                    e.threshold, seeds.c_str(), result);
      std::cout << line;
      ++total;
      if (g.pass) continue;
      notes << failureLine(name, g, is_pending);
      if (!is_pending) ++failed;
    }
  }
  std::cerr << notes.str();
  std::cout << scenarios.size() << " scenarios, " << total << " gated expectations, " << failed
            << " failed\n";
  return failed;
}

int checkMain(const CheckArgs& a) {
  if (a.jobs < 1) throw UsageError("--jobs: expected at least 1");
  const std::vector<sc::ScenarioSpec> specs = checkRuns(a);
  const std::set<std::string> pending = pendingNames(a.pending);
  std::vector<Checked> checked(specs.size());
  ProgressBar bar("check");
  std::atomic<int> done{0};
  const auto start = std::chrono::steady_clock::now();
  sc::parallelFor(specs.size(), a.jobs, [&](std::size_t i) {
    checked[i] = checkOne(specs[i], a);
    bar.update(static_cast<double>(++done) / static_cast<double>(specs.size()));
  });
  bar.finish();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  int errors = 0;
  for (const Checked& c : checked) {
    if (c.error.empty()) continue;
    std::cerr << "owcomm check: " << c.name << ": " << c.error << "\n";
    ++errors;
  }
  const int failed = printGates(gatesOf(checked), pending);
  std::cout << specs.size() << " runs, " << failed << " failed gates, " << errors
            << " simulation errors, " << wall << " s wall (" << a.jobs << " jobs)\n";
  if (errors > 0) return kSimulationFailed;
  return failed > 0 ? kExpectationFailed : kScenarioOk;
}

}  // namespace

void addCheckCommand(CLI::App& app) {
  auto args = std::make_shared<CheckArgs>();
  CLI::App* cmd = app.add_subcommand(
      "check",
      "Run every scenario that has an expect: block (default: the data folder's\n"
      "scenarios/*.yaml) and print metric / value / threshold / pass for each expectation;\n"
      "exit 1 naming the scenario and metric of every failed one, and whether the worst seed\n"
      "or the mean over the seeds failed (the regression gate of scripts/test.sh).\n"
      "Sweep scenarios are checked by their bisection (max_recovered_impulse_ns).");
  cmd->add_option("scenarios", args->files, "scenario files (default: every *.yaml of --dir)");
  cmd->add_option("--dir", args->dir,
                  "folder of scenarios (default: the data folder's scenarios/)");
  cmd->add_option("--set", args->sets, "override applied to every scenario, repeatable");
  cmd->add_option("--jobs,-j", args->jobs, "scenarios run at once (threads)")
      ->check(CLI::PositiveNumber);
  cmd->add_option(
      "--out,-o", args->out,
      "also write each run's files to DIR/<scenario>/ (DIR/<scenario>_seed<N>/ on several seeds)");
  cmd->add_option("--seeds", args->seeds,
                  "run every scenario on seeds 1..N, gating each seed (max, min, booleans) and\n"
                  "the mean over them (mean_max, mean_min) (default: its check_seeds)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--pending", args->pending,
                  "file of scenario names (one a line, # comments) whose failures are printed\n"
                  "as PENDING and do not fail the check");
  cmd->footer(kExitCodeHelp);
  cmd->callback([args]() { runCommand("check", [&] { return checkMain(*args); }); });
}

}  // namespace ow::cli

// `owcomm check [SCENARIO...]`: runs every scenario with an expect: block (default: the data
// folder's scenarios/*.yaml) and fails, naming scenario and metric, when any expectation does
// not hold.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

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
      // each run's folder replaced as a whole, as `owcomm run --out` does (run_folder.hpp)
      std::optional<sc::RunFolder> folder;
      if (!a.out.empty()) folder.emplace(fs::path(a.out) / spec.name);
      if (folder) options.out_dir = folder->staging();
      c.results = sc::runScenario(spec, options).summary.expectations;
      if (folder) folder->publish();
    }
  } catch (const sc::SimulationError& e) {
    c.error = e.what();
  }
  c.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return c;
}

int checkMain(const CheckArgs& a) {
  if (a.jobs < 1) throw UsageError("--jobs: expected at least 1");
  // the scenario files: given, or every *.yaml of the folder, sorted
  std::vector<fs::path> files(a.files.begin(), a.files.end());
  if (files.empty()) {
    const fs::path dir = a.dir.empty() ? dataDir() / "scenarios" : fs::path(a.dir);
    if (!fs::is_directory(dir)) throw UsageError("--dir: not a folder: " + dir.string());
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.is_regular_file() && e.path().extension() == ".yaml") files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
  }
  // load all first: a malformed file stops the check before anything runs
  std::vector<sc::ScenarioSpec> specs;
  for (const fs::path& f : files) {
    sc::ScenarioSpec s = sc::loadScenarioFile(f, a.sets);
    if (!s.expect.empty()) specs.push_back(std::move(s));
  }
  if (specs.empty()) throw UsageError("no scenario with an expect: block");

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

  // the table, then one stderr line per failure
  int failed = 0, errors = 0, total = 0;
  char line[320];
  std::snprintf(line, sizeof(line), "%-30s %-28s %12s %-4s %12s  %s\n", "scenario", "metric",
                "value", "op", "threshold", "result");
  std::cout << line;
  for (const Checked& c : checked) {
    if (!c.error.empty()) {
      std::snprintf(line, sizeof(line), "%-30s %-28s %12s %-4s %12s  %s\n", c.name.c_str(), "-",
                    "-", "-", "-", "ERROR");
      std::cout << line;
      ++errors;
      continue;
    }
    for (const sc::ExpectationResult& e : c.results) {
      ++total;
      std::snprintf(line, sizeof(line), "%-30s %-28s %12.6g %-4s %12.6g  %s\n", c.name.c_str(),
                    e.metric.c_str(), e.value, sc::toString(e.op), e.threshold,
                    e.pass ? "pass" : "FAIL");
      std::cout << line;
      if (!e.pass) ++failed;
    }
  }
  for (const Checked& c : checked) {
    if (!c.error.empty()) std::cerr << "owcomm check: " << c.name << ": " << c.error << "\n";
    for (const sc::ExpectationResult& e : c.results) {
      if (e.pass) continue;
      std::cerr << "owcomm check: REGRESSION " << c.name << ": " << e.metric << " = " << e.value
                << " (" << sc::toString(e.op) << " " << e.threshold << ")\n";
    }
  }
  std::cout << specs.size() << " scenarios, " << total << " expectations, " << failed << " failed, "
            << errors << " simulation errors, " << wall << " s wall (" << a.jobs << " jobs)\n";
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
      "exit 1 naming the scenario and metric of every failed one (the regression gate of\n"
      "scripts/test.sh).\n"
      "Sweep scenarios are checked by their bisection (max_recovered_impulse_ns).");
  cmd->add_option("scenarios", args->files, "scenario files (default: every *.yaml of --dir)");
  cmd->add_option("--dir", args->dir,
                  "folder of scenarios (default: the data folder's scenarios/)");
  cmd->add_option("--set", args->sets, "override applied to every scenario, repeatable");
  cmd->add_option("--jobs,-j", args->jobs, "scenarios run at once (threads)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--out,-o", args->out, "also write each run's files to DIR/<scenario>/");
  cmd->footer(kExitCodeHelp);
  cmd->callback([args]() { runCommand("check", [&] { return checkMain(*args); }); });
}

}  // namespace ow::cli

// `owcomm sweep SCENARIO`: a grid / Monte Carlo sweep over any scenario fields, or (--capturability
// or a sweep: block in the scenario) the bisection of the largest recovered push impulse; results
// as JSON lines, --jobs threads, --shard i/N.
#include <atomic>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "inspect.hpp"
#include "ow/renders/report.hpp"
#include "ow/scenarios/atomic_file.hpp"
#include "ow/scenarios/capturability.hpp"
#include "ow/scenarios/run_folder.hpp"
#include "ow/scenarios/runner.hpp"
#include "ow/scenarios/scenario_loader.hpp"
#include "ow/scenarios/sweep.hpp"
#include "scenario_cli.hpp"

namespace ow::cli {
namespace {

namespace sc = ow::scenarios;

struct SweepArgs {
  std::string scenario;
  std::vector<std::string> grid, uniform, sets;
  int samples = 1;
  std::string seed = "1";  ///< --sweep-seed
  int jobs = 1;
  std::string shard = "0/1";
  std::string out;
  bool capturability = false;
};

/// Writes the lines to FILE atomically, or to stdout; then FILE's report (docs/report.md:
/// capturability plot, or the points' metrics) into the folder FILE without its extension
/// (sweep.jsonl -> sweep/report.html; FILE_report/ if FILE has none), so sweeps written side by
/// side get one report each; a warning instead when it cannot be made (gnuplot missing …).
void emit(const std::string& out, const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& l : lines) text += l + "\n";
  if (out.empty()) {
    std::cout << text;
    return;
  }
  const std::filesystem::path jsonl = out;
  std::filesystem::path dir = jsonl;
  dir = jsonl.has_extension() ? dir.replace_extension() : dir += "_report";
  // an earlier sweep's report goes before the new lines appear: never the two side by side
  std::error_code ec;
  std::filesystem::remove(dir / "report.html", ec);
  sc::writeFileAtomically(out, text);
  if (lines.empty()) return;  // an empty shard: nothing to report
  try {
    const ow::renders::SweepReport r = ow::renders::writeSweepReport(dir, jsonl);
    std::cerr << "owcomm sweep: wrote " << r.html.string()
              << (r.capturability ? " (capturability plot)" : "") << "\n";
  } catch (const std::exception& e) {
    std::cerr << "owcomm sweep: warning: no report.html: " << e.what() << "\n";
  }
}

int capturabilityMain(const SweepArgs& a, const sc::ScenarioSpec& spec, const sc::Shard& shard) {
  std::vector<std::pair<std::string, Eigen::Vector3d>> directions;
  if (a.capturability || !spec.sweep) {
    directions = sc::cardinalDirections();
  } else {
    directions = {{"custom", spec.sweep->direction}};
  }
  std::vector<std::size_t> mine;
  for (std::size_t i = 0; i < directions.size(); ++i) {
    if (shard.owns(i)) mine.push_back(i);
  }
  sc::RunOptions options;
  options.repo_root = dataDir();
  std::vector<sc::CapturabilityResult> results(mine.size());
  ProgressBar bar("capturability " + spec.name);
  std::atomic<int> done{0};
  sc::parallelFor(mine.size(), a.jobs, [&](std::size_t k) {
    const auto& [label, d] = directions[mine[k]];
    results[k] = sc::bisectRecoverableImpulse(spec, d, label, options);
    bar.update(static_cast<double>(++done) / static_cast<double>(mine.size()));
  });
  bar.finish();
  std::vector<std::string> lines;
  for (const auto& r : results) lines.push_back(sc::capturabilityJsonLine(spec, r));
  if (!a.out.empty()) emit(a.out, lines);
  std::cout << "capturability of " << spec.name << " (push " << (spec.sweep ? spec.sweep->push : 0)
            << ", " << spec.pushes.front().duration << " s; recovered = not fallen within "
            << spec.duration_s << " s)\n"
            << sc::formatCapturabilityTable(results);
  if (a.out.empty()) emit("", lines);
  return kScenarioOk;
}

int gridMain(const SweepArgs& a, const sc::Shard& shard) {
  sc::SweepPlan plan;
  for (const std::string& g : a.grid) plan.grid.push_back(sc::parseGridAxis(g));
  for (const std::string& u : a.uniform) plan.uniform.push_back(sc::parseUniformAxis(u));
  plan.samples = a.samples;
  plan.seed = parseSeed(a.seed, "--sweep-seed");
  const std::vector<std::vector<std::string>> points = sc::sweepPoints(plan);

  // every point of this shard is loaded (validated) before anything runs or is written
  std::vector<std::size_t> mine;
  std::vector<sc::ScenarioSpec> specs;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!shard.owns(i)) continue;
    std::vector<std::string> overrides = a.sets;
    overrides.insert(overrides.end(), points[i].begin(), points[i].end());
    specs.push_back(sc::loadScenarioFile(a.scenario, overrides));
    sc::toHarnessConfig(specs.back(), dataDir());  // the model must exist and fit
    mine.push_back(i);
  }
  sc::RunOptions options;
  options.repo_root = dataDir();
  std::vector<std::string> lines(mine.size());
  ProgressBar bar("sweep " + (specs.empty() ? std::string() : specs.front().name));
  std::atomic<int> done{0};
  std::atomic<int> failures{0};
  sc::parallelFor(mine.size(), a.jobs, [&](std::size_t k) {
    nlohmann::ordered_json line = {{"index", mine[k]}, {"overrides", points[mine[k]]}};
    try {
      const sc::RunResult r = sc::runScenario(specs[k], options);
      nlohmann::ordered_json summary = sc::summaryToJson(r.summary);
      line["scenario"] = summary["scenario"];
      line["seed"] = summary["seed"];
      line["metrics"] = summary["metrics"];
      line["all_passed"] = summary["all_passed"];
      line["wall_time_s"] = r.wall_time_s;
    } catch (const sc::SimulationError& e) {
      line["error"] = e.what();
      ++failures;
    }
    lines[k] = sc::jsonText(line);
    bar.update(static_cast<double>(++done) / static_cast<double>(mine.size()));
  });
  bar.finish();
  emit(a.out, lines);
  if (!a.out.empty()) {
    std::cerr << "owcomm sweep: " << mine.size() << " of " << points.size() << " points (shard "
              << a.shard << ") -> " << a.out << "\n";
  }
  return failures > 0 ? kSimulationFailed : kScenarioOk;
}

int sweepMain(const SweepArgs& a) {
  sc::Shard shard;
  try {
    shard = sc::parseShard(a.shard);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if (a.jobs < 1) throw UsageError("--jobs: expected at least 1");
  if (!a.out.empty()) sc::checkOutputFile(a.out);  // before anything runs (OutputError: exit 2)
  const bool bisect_mode = a.capturability || (a.grid.empty() && a.uniform.empty());
  if (bisect_mode && (!a.grid.empty() || !a.uniform.empty())) {
    throw UsageError("--capturability cannot be combined with --grid or --uniform");
  }
  if (bisect_mode) {
    const sc::ScenarioSpec spec = sc::loadScenarioFile(a.scenario, a.sets);
    if (!a.capturability && !spec.sweep) {
      throw UsageError(
          "nothing to sweep: give --grid/--uniform axes, --capturability, or a sweep: block in "
          "the scenario");
    }
    sc::toHarnessConfig(spec, dataDir());
    return capturabilityMain(a, spec, shard);
  }
  return gridMain(a, shard);
}

}  // namespace

void addSweepCommand(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand(
      "sweep",
      "Run a scenario over many points and print one JSON line per point (or write them to\n"
      "--out atomically). A point is a set of --set overrides: the cartesian product of the\n"
      "--grid axes, times --samples Monte Carlo draws of the --uniform axes (draw s depends on\n"
      "--sweep-seed and s only, so shards agree). --shard i/N keeps the points with index\n"
      "mod N = i, for splitting a sweep over machines; --jobs N runs N points at once.\n"
      "--capturability (or a scenario with a sweep: block) bisects the largest impulse of the\n"
      "swept push that the robot recovers, forward/backward/left/right (the sweep: block's\n"
      "direction without --capturability), and prints it next to the LIPM ankle limit.");
  cmd->add_option("scenario", args->scenario, "scenario YAML file")->required();
  cmd->add_option("--grid", args->grid,
                  "grid axis KEY.PATH=[v1,v2,...] (YAML flow sequence) or KEY.PATH=A..B "
                  "(integers), repeatable");
  cmd->add_option("--uniform", args->uniform,
                  "Monte Carlo axis KEY.PATH=LOW:HIGH, drawn uniformly, repeatable");
  cmd->add_option("--samples", args->samples, "Monte Carlo draws per grid point")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--sweep-seed", args->seed, "seed of the Monte Carlo draws, in [0, 2^64 - 1]");
  cmd->add_option("--set", args->sets, "override applied to every point first, repeatable");
  cmd->add_option("--jobs,-j", args->jobs, "parallel runs (threads)")->check(CLI::PositiveNumber);
  cmd->add_option("--shard", args->shard, "run only shard i of N: points with index mod N = i")
      ->default_str("0/1");
  cmd->add_option("--out,-o", args->out,
                  "JSON-lines file (written atomically; default stdout); its report.html goes to "
                  "the folder FILE without extension");
  cmd->add_flag("--capturability", args->capturability,
                "bisect the recovered impulse in the four horizontal directions");
  cmd->footer(std::string(kExitCodeHelp) +
              "\nA point whose simulation fails gets an \"error\" line; the sweep then exits 4.");
  cmd->callback([args]() { runCommand("sweep", [&] { return sweepMain(*args); }); });
}

}  // namespace ow::cli

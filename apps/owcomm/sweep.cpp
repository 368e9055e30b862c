// `owcomm sweep SCENARIO`: a grid / Monte Carlo sweep over any scenario fields, or (--capturability
// or a sweep: block in the scenario) the bisection of the largest recovered push impulse; results
// as JSON lines (docs/sweeps.md), --jobs threads, --shard i/N.
#include <unistd.h>

#include <atomic>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "inspect.hpp"
#include "ow/estimator/input_limits.hpp"
#include "ow/renders/report.hpp"
#include "ow/scenarios/atomic_file.hpp"
#include "ow/scenarios/capturability.hpp"
#include "ow/scenarios/run_folder.hpp"
#include "ow/scenarios/runner.hpp"
#include "ow/scenarios/scenario_loader.hpp"
#include "ow/scenarios/sweep.hpp"
#include "scenario_cli.hpp"
#include "sweep_output.hpp"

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
  bool flat = false;
};

/// The identity of the sweep `a` asks for (sweepId(): the same in every shard).
sc::SweepIdentity identityOf(const SweepArgs& a, const std::string& mode,
                             const std::string& scenario_name) {
  sc::SweepIdentity id;
  id.mode = mode;
  id.scenario_name = scenario_name;
  try {
    id.scenario_text =
        ow::readInputFile(a.scenario, "a scenario YAML file", sc::kMaxScenarioFileBytes);
  } catch (const ow::InputFileError& e) {
    throw sc::ScenarioError(e.what());
  }
  id.sets = a.sets;
  return id;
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
  // one line per direction, headed by the sweep's id and the direction's index
  sc::SweepIdentity identity = identityOf(a, "capturability", spec.name);
  for (const auto& [label, d] : directions) identity.labels.push_back(label);
  const std::string id = sc::sweepId(identity);
  std::vector<std::string> lines;
  for (std::size_t k = 0; k < results.size(); ++k) {
    lines.push_back(sc::capturabilityJsonLine(
        spec, results[k], sc::sweepLineHead(id, mine[k], shard, directions.size())));
  }
  if (!a.out.empty()) emitSweepLines(a.out, lines, a.flat, "sweep");
  std::cout << "capturability of " << spec.name << " (push " << (spec.sweep ? spec.sweep->push : 0)
            << ", " << spec.pushes.front().duration << " s; recovered = not fallen within "
            << spec.duration_s << " s)\n"
            << sc::formatCapturabilityTable(results);
  if (a.out.empty()) emitSweepLines("", lines, a.flat, "sweep");
  return kScenarioOk;
}

int gridMain(const SweepArgs& a, const sc::Shard& shard) {
  sc::SweepPlan plan;
  for (const std::string& g : a.grid) plan.grid.push_back(sc::parseGridAxis(g));
  for (const std::string& u : a.uniform) plan.uniform.push_back(sc::parseUniformAxis(u));
  plan.samples = a.samples;
  plan.seed = parseSeed(a.seed, "--sweep-seed");
  const std::vector<std::vector<std::string>> points = sc::sweepPoints(plan);
  sc::SweepIdentity identity = identityOf(a, "grid", sc::loadScenarioFile(a.scenario, a.sets).name);
  identity.plan = plan;
  const std::string id = sc::sweepId(identity);

  // every point of this shard is loaded (validated) before anything runs or is written
  std::vector<std::size_t> mine;
  std::vector<sc::ScenarioSpec> specs;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!shard.owns(i)) continue;
    specs.push_back(sc::loadSweepPoint(a.scenario, a.sets, points[i], dataDir()));
    mine.push_back(i);
  }
  sc::RunOptions options;
  options.repo_root = dataDir();
  std::vector<std::string> lines(mine.size());
  ProgressBar bar("sweep " + (specs.empty() ? std::string() : specs.front().name));
  std::atomic<int> done{0};
  std::atomic<int> failures{0};
  sc::parallelFor(mine.size(), a.jobs, [&](std::size_t k) {
    nlohmann::ordered_json line = sc::sweepLineHead(id, mine[k], shard, points.size());
    line["overrides"] = points[mine[k]];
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
  emitSweepLines(a.out, lines, a.flat, "sweep");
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

namespace {

/// The report of `lines` (nested metrics) for the sweep file `jsonl` into `dir`; when the file
/// holds them flat, made from a nested copy of the same file name (the report reads "metrics")
/// in a folder beside it, removed afterwards.
ow::renders::SweepReport writeReport(const std::filesystem::path& dir,
                                     const std::filesystem::path& jsonl,
                                     const std::vector<std::string>& lines, bool flat) {
  if (!flat) return ow::renders::writeSweepReport(dir, jsonl);
  const std::filesystem::path copy_dir = dir / (".nested-" + std::to_string(::getpid()));
  std::filesystem::create_directories(copy_dir);
  std::string text;
  for (const std::string& l : lines) text += l + "\n";
  sc::writeFileAtomically(copy_dir / jsonl.filename(), text);
  const auto remove_copy = [&] {
    std::error_code ec;
    std::filesystem::remove_all(copy_dir, ec);
  };
  try {
    const ow::renders::SweepReport r =
        ow::renders::writeSweepReport(dir, copy_dir / jsonl.filename());
    remove_copy();
    return r;
  } catch (...) {
    remove_copy();
    throw;
  }
}

}  // namespace

void emitSweepLines(const std::string& out, const std::vector<std::string>& lines, bool flat,
                    const char* command) {
  std::string text;
  for (const std::string& l : lines) {
    text += (flat ? sc::jsonText(sc::flattenMetrics(nlohmann::ordered_json::parse(l))) : l) + "\n";
  }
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
    const ow::renders::SweepReport r = writeReport(dir, jsonl, lines, flat);
    std::cerr << "owcomm " << command << ": wrote " << r.html.string()
              << (r.capturability ? " (capturability plot)" : "") << "\n";
  } catch (const std::exception& e) {
    std::cerr << "owcomm " << command << ": warning: no report.html: " << e.what() << "\n";
  }
}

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
      "direction without --capturability), and prints it next to the LIPM ankle limit.\n"
      "Every line starts with sweep_id (the same in every shard of one sweep), index (the\n"
      "point's), shard and n_points, so `owcomm merge` can join and check the shards\n"
      "(docs/sweeps.md).");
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
  cmd->add_flag("--flat", args->flat,
                "write each point's metrics as top-level keys (\"dcm_est_rmse_m\": ...) instead "
                "of a nested \"metrics\" object");
  cmd->footer(std::string(kExitCodeHelp) +
              "\nA point whose simulation fails gets an \"error\" line; the sweep then exits 4.");
  cmd->callback([args]() { runCommand("sweep", [&] { return sweepMain(*args); }); });
}

}  // namespace ow::cli

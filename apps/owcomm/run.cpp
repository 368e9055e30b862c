// `owcomm run SCENARIO [--out DIR] [--seed N] [--set KEY=VALUE]... [--render [--width W]
// [--height H] [--fps F]]`: one scenario, its metrics table on stdout; in DIR timeseries.csv,
// summary.json, trajectory.bin, support_polygon.csv, footsteps.csv (a run that steps),
// report.html and, with --render, video.mp4.
#include <iostream>
#include <memory>
#include <optional>

#include "inspect.hpp"
#include "ow/renders/render_error.hpp"
#include "ow/scenarios/run_folder.hpp"
#include "ow/scenarios/runner.hpp"
#include "ow/scenarios/scenario_loader.hpp"
#include "render_cli.hpp"
#include "scenario_cli.hpp"

namespace ow::cli {
namespace {

namespace fs = std::filesystem;

struct RunArgs {
  std::string scenario;
  std::string out;
  std::vector<std::string> sets;
  std::string seed;  ///< "" unless --seed
  bool no_timeseries = false;
  bool json = false;
  bool no_trajectory = false;
  bool render = false;
  VideoOptions video;
};

/// The scenario of `a`, its --seed and --set overrides applied; a sweep scenario is refused (it is
/// `owcomm sweep`'s).
ow::scenarios::ScenarioSpec loadRunScenario(const RunArgs& a) {
  std::vector<std::string> overrides = a.sets;
  if (!a.seed.empty()) {
    overrides.insert(overrides.begin(), "seed=" + std::to_string(parseSeed(a.seed, "--seed")));
  }
  const ow::scenarios::ScenarioSpec spec = ow::scenarios::loadScenarioFile(a.scenario, overrides);
  if (spec.sweep) {
    // one run of a sweep scenario would be its push at the impulse in the file: not its result
    throw UsageError(a.scenario +
                     ": has a sweep: block, a bisection over many runs: use `owcomm sweep " +
                     a.scenario + "` (or `owcomm check` for its expectations)");
  }
  return spec;
}

/// The files beside the run's outputs in `dir` (the staging folder): trajectory.bin, the support
/// polygon, the report (footsteps.csv, of a run that stepped, is the runner's). In --json mode
/// stdout is the JSON only, so the "wrote" line goes to stderr.
void writeRunFiles(const RunArgs& a, const fs::path& dir, TrajectoryRecorder* recorder,
                   const ow::scenarios::RunResult& r) {
  std::ostream& log = a.json ? std::cerr : std::cout;
  log << "wrote " << a.out << "/{" << (a.no_timeseries ? "" : "timeseries.csv,") << "summary.json";
  if (!r.footsteps.empty()) log << ",footsteps.csv";
  if (recorder != nullptr) {
    recorder->commit();
    log << ",trajectory.bin";
    if (writeSupportPolygonCsv(dir / "support_polygon.csv", r.support_polygon,
                               recorder->polygonAfterSettle())) {
      log << ",support_polygon.csv";
    }
  }
  log << "}\n";
  // the report plots timeseries.csv; the staging folder becomes a.out
  if (!a.no_timeseries) writeReportOrWarn("run", dir, log, a.out);
}

/// Prints the metrics (table or JSON) and the failed expectations; returns the exit code.
int printResult(const RunArgs& a, const std::string& name, const ow::scenarios::RunResult& r) {
  if (a.json) {
    std::cout << ow::scenarios::jsonText(ow::scenarios::summaryToJson(r.summary), 2) << "\n";
  } else {
    std::cout << ow::scenarios::formatRunReport(r);
  }
  for (const auto& e : r.summary.expectations) {
    if (!e.pass) {
      std::cerr << "owcomm run: " << name << ": expectation failed: " << e.metric << " = "
                << e.value << ", " << ow::scenarios::toString(e.op) << " " << e.threshold << "\n";
    }
  }
  return r.allPassed() ? kScenarioOk : kExpectationFailed;
}

int runMain(const RunArgs& a) {
  if (a.render && a.out.empty()) throw UsageError("--render needs --out DIR");
  if (a.render && a.no_trajectory)
    throw UsageError("--render needs the trajectory: drop --no-trajectory");
  if (a.render) checkVideoOptions(a.video);
  const ow::scenarios::ScenarioSpec spec = loadRunScenario(a);

  // the run's folder: checked now, before simulating (OutputError: exit 2); every file goes to a
  // staging folder that replaces DIR as a whole once the run's files are complete
  std::optional<ow::scenarios::RunFolder> folder;
  if (!a.out.empty()) folder.emplace(a.out);
  ow::scenarios::RunOptions options;
  options.repo_root = dataDir();
  if (folder) options.out_dir = folder->staging();
  options.write_timeseries = !a.no_timeseries;
  ProgressBar bar("run " + spec.name);
  options.progress = [&bar](double f) { bar.update(f); };

  // the trajectory for rendering (now or later with `owcomm render DIR`), streamed to the folder
  std::optional<TrajectoryRecorder> recorder;
  if (folder && !a.no_trajectory) {
    recorder.emplace(spec, ow::scenarios::resolveModelPath(spec, dataDir()),
                     folder->staging() / "trajectory.bin");
    options.on_start = [&recorder](const mjModel* m, const mjData* d, const std::string& text) {
      recorder->start(m, d, text);
    };
    options.on_step = [&recorder](const ow::sim::StepRecord& r, const mjModel* m, const mjData* d) {
      recorder->step(r, m, d);
    };
  }
  const ow::scenarios::RunResult r = ow::scenarios::runScenario(spec, options);
  bar.finish();
  const int code = printResult(a, spec.name, r);
  if (!folder) return code;
  writeRunFiles(a, folder->staging(), recorder ? &*recorder : nullptr, r);
  folder->publish();
  if (!a.render) return code;

  // the video last, into the published folder: without OSMesa or ffmpeg everything above is
  // already written, and a run killed while rendering leaves a whole run without video
  const fs::path dir = folder->dir();
  try {
    renderRunVideo(dir, readTrajectoryFile(dir / "trajectory.bin"), a.video);
  } catch (const ow::renders::RenderError& e) {
    std::cerr << "owcomm run: --render: no video: " << e.what() << "\n";
    return kRenderFailed;
  } catch (const InputError& e) {
    std::cerr << "owcomm run: --render: no video: " << e.what() << "\n";
    return kRenderFailed;
  }
  if (!a.no_timeseries) {  // again, now linking video.mp4
    writeReportOrWarn("run", dir, a.json ? std::cerr : std::cout);
  }
  return code;
}

}  // namespace

void addRunCommand(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand(
      "run",
      "Run one scenario: simulate, compare the estimated, raw and low-pass DCMs with the truth,\n"
      "check its expect: block, print the metrics; with --out write timeseries.csv,\n"
      "summary.json (docs/scenarios.md), trajectory.bin (for `owcomm render DIR`),\n"
      "support_polygon.csv, footsteps.csv (a run that walks or steps) and report.html\n"
      "atomically; with --render also video.mp4\n"
      "(docs/rendering.md). A scenario with a sweep: block is `owcomm sweep`'s (exit 2).");
  cmd->add_option("scenario", args->scenario, "scenario YAML file")->required();
  cmd->add_option("--out,-o", args->out,
                  "output folder, replaced as a whole by the run (created; it may hold only an "
                  "earlier run's files; default: write nothing)");
  cmd->add_option("--seed", args->seed, "master seed in [0, 2^64 - 1] (same as --set seed=N)");
  cmd->add_option("--set", args->sets,
                  "override KEY.PATH=VALUE before validation, repeatable, in order "
                  "(e.g. --set pushes[0].impulse_ns=[30,0,0])");
  cmd->add_flag("--no-timeseries", args->no_timeseries, "write summary.json only");
  cmd->add_flag("--json", args->json, "print summary.json instead of the table");
  cmd->add_flag("--no-trajectory", args->no_trajectory,
                "do not write trajectory.bin (then `owcomm render DIR` cannot render the run)");
  cmd->add_flag("--render", args->render,
                "render DIR/video.mp4 after the run (off-screen, OSMesa + ffmpeg; needs --out)");
  addVideoOptions(cmd, args->video);
  cmd->footer(
      std::string(kExitCodeHelp) +
      "\n5 --render could not make the video (OSMesa or ffmpeg missing …; named on stderr):\n"
      "every other file is written; 5 takes precedence over 1. A missing gnuplot only\n"
      "skips report.html (a warning).");
  cmd->callback([args]() { runCommand("run", [&] { return runMain(*args); }); });
}

}  // namespace ow::cli

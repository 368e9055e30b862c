// `owcomm render DIR [--width W] [--height H] [--fps F]`: the video of a finished run from
// DIR/trajectory.bin (written by `owcomm run --out DIR`), then DIR/report.html refreshed to show
// it.
#include <iostream>
#include <memory>

#include "inspect.hpp"
#include "ow/estimator/input_limits.hpp"
#include "ow/models/mjcf_compat.hpp"
#include "ow/renders/render_error.hpp"
#include "ow/renders/report.hpp"
#include "ow/sim/world.hpp"
#include "render_cli.hpp"
#include "run_trajectory.hpp"
#include "scenario_cli.hpp"

namespace ow::cli {
namespace {

namespace fs = std::filesystem;

struct RenderArgs {
  std::string dir;
  VideoOptions video;
};

int renderMain(const RenderArgs& a) {
  checkVideoOptions(a.video);
  try {
    const RunTrajectory trajectory = readTrajectoryFile(fs::path(a.dir) / "trajectory.bin");
    renderRunVideo(a.dir, trajectory, a.video);
  } catch (const InputError& e) {
    std::cerr << "owcomm render: " << e.what() << "\n";
    return kScenarioInputError;
  } catch (const ow::renders::RenderError& e) {
    std::cerr << "owcomm render: no video: " << e.what() << "\n";
    return kRenderFailed;
  }
  writeReportOrWarn("render", a.dir);
  return kScenarioOk;
}

}  // namespace

void addVideoOptions(CLI::App* cmd, VideoOptions& options) {
  cmd->add_option("--width", options.width, "video width (px, even)")->capture_default_str();
  cmd->add_option("--height", options.height, "video height (px, even)")->capture_default_str();
  cmd->add_option("--fps", options.fps, "video frames per second")->capture_default_str();
  cmd->add_option("--quality", options.quality,
                  "render quality: draft (no shadows or reflections) or report "
                  "(docs/rendering.md)")
      ->capture_default_str();
  cmd->add_option("--render-jobs", options.render_jobs,
                  "frames rendered at once, each on its own thread and OpenGL context "
                  "(0: " +
                      std::to_string(ow::renders::kDefaultRenderWorkers) + ")")
      ->capture_default_str();
}

void checkVideoOptions(const VideoOptions& o) {
  if (o.width <= 0 || o.height <= 0 || o.width % 2 != 0 || o.height % 2 != 0) {
    throw UsageError("--width/--height: expected positive even numbers (H.264 yuv420p), got " +
                     std::to_string(o.width) + "x" + std::to_string(o.height));
  }
  if (!(o.fps > 0.0) || o.fps > 1000.0) {
    throw UsageError("--fps: expected 0 < fps <= 1000, got " + std::to_string(o.fps));
  }
  ow::renders::RenderQuality quality{};
  if (!ow::renders::parseRenderQuality(o.quality, quality)) {
    throw UsageError("--quality: expected draft or report, got '" + o.quality + "'");
  }
  if (o.render_jobs < 0 || o.render_jobs > 64) {
    throw UsageError("--render-jobs: expected 0 (the default) to 64, got " +
                     std::to_string(o.render_jobs));
  }
}

namespace {

/// A run that stepped: its footsteps (`path`) drawn in every frame of `clip`. A malformed file is
/// an input error (exit 3), not a failed render.
void addFootsteps(const fs::path& path, ow::renders::Trajectory& clip) {
  if (!fs::exists(path)) return;
  std::shared_ptr<const std::vector<ow::renders::Footprint>> footsteps;
  try {
    footsteps = std::make_shared<const std::vector<ow::renders::Footprint>>(
        ow::renders::readFootstepsCsv(path));
  } catch (const ow::renders::RenderError& e) {
    throw InputError(e.what());
  }
  for (ow::renders::FrameOverlay& o : clip.overlay) o.footsteps = footsteps;
}

}  // namespace

ow::renders::RenderStats renderRunVideo(const fs::path& dir, const RunTrajectory& trajectory,
                                        const VideoOptions& options) {
  // the model the run simulated, loaded anew (renderTrajectory needs only its geometry): the
  // MJCF text the run wrote (model.xml: edits, URDF import and MuJoCo 2.2 copy included),
  // standing for the model file so relative assets resolve; a folder without one (written
  // before model.xml existed) loads the model file itself
  const fs::path saved = dir / kRunModelFile;
  ow::models::MjModelPtr model;
  try {
    std::vector<std::string> notes;
    if (fs::exists(saved)) {
      model = ow::models::loadMjcfText(trajectory.model_path,
                                       ow::readRobotXmlFile(saved, "an MJCF file", "mujoco"));
    } else {
      ow::sim::readSimulationModelFile(trajectory.model_path);  // size and nesting first
      model = ow::models::loadMjcfCompatible(trajectory.model_path, notes);
    }
  } catch (const ow::InputFileError& e) {
    throw InputError(std::string(e.what()) + " (model of the run)");
  } catch (const ow::models::MjcfLoadError& e) {
    throw InputError(std::string(e.what()) + " (model of the run)");
  }
  if (model->nq != trajectory.nq) {
    throw InputError(trajectory.model_path + ": model of the run: expected nq = " +
                     std::to_string(trajectory.nq) + " as recorded in trajectory.bin, got " +
                     std::to_string(model->nq) + " (the model changed since the run)");
  }
  ow::renders::RenderSettings settings;
  settings.width = options.width;
  settings.height = options.height;
  settings.fps = options.fps;
  ow::renders::RenderQuality quality = ow::renders::RenderQuality::kReport;
  ow::renders::parseRenderQuality(options.quality, quality);  // checked by checkVideoOptions
  ow::renders::applyRenderQuality(quality, settings);
  settings.workers = options.render_jobs;
  const fs::path video = dir / "video.mp4";
  ow::renders::Trajectory clip = toRenderTrajectory(trajectory);
  addFootsteps(dir / "footsteps.csv", clip);
  const ow::renders::RenderStats stats =
      ow::renders::renderTrajectory(model.get(), clip, settings, video);
  std::cout << "wrote " << video.string() << " (" << stats.frames << " frames, " << options.width
            << "x" << options.height << " at " << options.fps << " fps, " << options.quality
            << " quality, in " << static_cast<int>(stats.total_seconds + 0.5) << " s)\n";
  return stats;
}

bool writeReportOrWarn(const char* command, const fs::path& dir, std::ostream& log,
                       const fs::path& shown) {
  try {
    const ow::renders::RunReport r = ow::renders::writeRunReport(dir);
    const fs::path html = shown.empty() ? r.html : shown / r.html.filename();
    log << "wrote " << html.string() << (r.has_video ? " (with the video)" : "") << "\n";
    return true;
  } catch (const std::exception& e) {  // RenderError (gnuplot missing …) or a file error
    std::cerr << "owcomm " << command << ": warning: no report.html: " << e.what() << "\n";
    return false;
  }
}

void addRenderCommand(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Render the video of a finished run: DIR/trajectory.bin (written by `owcomm run --out DIR`)\n"
      "-> DIR/video.mp4 (H.264, off-screen with OSMesa, encoded by ffmpeg; docs/rendering.md),\n"
      "then rewrite DIR/report.html to show it.");
  cmd->add_option("dir", args->dir, "run folder of `owcomm run --out DIR`")->required();
  addVideoOptions(cmd, args->video);
  cmd->footer(
      "Exit codes: 0 ok, 2 usage error, 3 DIR/trajectory.bin or the run's model missing or\n"
      "malformed, 5 no video (OSMesa or ffmpeg missing, encoder failed; the message says which).\n"
      "A missing gnuplot only skips report.html (a warning).");
  cmd->callback([args]() { runCommand("render", [&] { return renderMain(*args); }); });
}

}  // namespace ow::cli

// Video and report of a run folder, shared by `owcomm run --render` and `owcomm render DIR`.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>

#include "ow/renders/video.hpp"
#include "run_trajectory.hpp"

namespace ow::cli {

/// exit code of run --render and render when the video cannot be made (no OSMesa, no ffmpeg …);
/// every other output of the run is written anyway
inline constexpr int kRenderFailed = 5;

/// Resolution, frame rate and quality of the video (RenderSettings defaults: 1280x720 at 30 fps,
/// report quality, kDefaultRenderWorkers renderers).
struct VideoOptions {
  int width = 1280;
  int height = 720;
  double fps = 30.0;
  std::string quality = "report";  ///< a renderQualityName: draft or report
  int render_jobs = 0;             ///< renderers at once (threads); 0: the default
};

/// Adds --width, --height, --fps, --quality, --render-jobs to cmd.
void addVideoOptions(CLI::App* cmd, VideoOptions& options);

/// Throws UsageError unless width and height are positive and even (H.264 yuv420p), fps > 0,
/// quality names a level (draft, report) and render_jobs is 0 … 64.
void checkVideoOptions(const VideoOptions& options);

/// Renders dir/video.mp4 from trajectory with the MJCF it names (loaded anew); throws InputError
/// when that model cannot be loaded or does not fit, RenderError when rendering or encoding fails.
ow::renders::RenderStats renderRunVideo(const std::filesystem::path& dir,
                                        const RunTrajectory& trajectory,
                                        const VideoOptions& options);

/// (Re)writes dir/report.html; prints "wrote …" on `log` (stdout; stderr where stdout is JSON), or
/// one warning line "owcomm COMMAND: warning: no report.html: …" on stderr when the report cannot
/// be made (e.g. gnuplot missing). Returns whether the report was written. `shown`: the folder the
/// "wrote" line names, if not `dir` (a run's staging folder is renamed to its final name after).
bool writeReportOrWarn(const char* command, const std::filesystem::path& dir,
                       std::ostream& log = std::cout, const std::filesystem::path& shown = {});

void addRenderCommand(CLI::App& app);

}  // namespace ow::cli

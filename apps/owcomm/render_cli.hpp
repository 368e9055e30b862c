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

/// Resolution and frame rate of the video (RenderSettings defaults: 1280x720 at 30 fps).
struct VideoOptions {
  int width = 1280;
  int height = 720;
  double fps = 30.0;
};

/// Adds --width, --height, --fps to cmd.
void addVideoOptions(CLI::App* cmd, VideoOptions& options);

/// Throws UsageError unless width and height are positive and even (H.264 yuv420p) and fps > 0.
void checkVideoOptions(const VideoOptions& options);

/// Renders dir/video.mp4 from trajectory with the MJCF it names (loaded anew); throws InputError
/// when that model cannot be loaded or does not fit, RenderError when rendering or encoding fails.
ow::renders::RenderStats renderRunVideo(const std::filesystem::path& dir,
                                        const RunTrajectory& trajectory,
                                        const VideoOptions& options);

/// (Re)writes dir/report.html; prints "wrote …" on `log` (stdout; stderr where stdout is JSON), or
/// one warning line "owcomm COMMAND: warning: no report.html: …" on stderr when the report cannot
/// be made (e.g. gnuplot missing). Returns whether the report was written.
bool writeReportOrWarn(const char* command, const std::filesystem::path& dir,
                       std::ostream& log = std::cout);

void addRenderCommand(CLI::App& app);

}  // namespace ow::cli

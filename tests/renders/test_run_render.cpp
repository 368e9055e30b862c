// `owcomm run --render`, `owcomm render DIR` and the report of `owcomm sweep --out`, end to end
// through the owcomm binary: the video's frame count read back by ffprobe, decoded frames that are
// not blank and show the push arrow while the push acts, report.html linking the video, and a
// machine without OSMesa getting a clear error, exit code 5 and every other file.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include "captured_command.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "render_test_util.hpp"

namespace {

namespace fs = std::filesystem;
using ow::renders::test::runCommand;
using ow::renders::test::ScratchDir;

using ow::test::readTextFile;

using Result = ow::test::CommandResult;

/// Exit code, stdout and stderr of `owcomm ARGS` (with ENV prepended, e.g. "VAR=value").
Result owcomm(const fs::path& scratch, const std::string& args, const std::string& env = "") {
  return ow::test::runCaptured(
      (env.empty() ? "" : "env " + env + " ") + "'" OWCOMM_BINARY "' " + args, scratch);
}

bool haveFfmpeg() {
  return runCommand("ffprobe -version 2>/dev/null").find("ffprobe") != std::string::npos &&
         runCommand("ffmpeg -version 2>/dev/null").find("ffmpeg") != std::string::npos;
}

/// Frames ffprobe counts by decoding the whole stream.
int countFrames(const fs::path& video) {
  const std::string n = runCommand(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames "
      "-of csv=p=0 '" +
      video.string() + "'");
  return n.empty() ? -1 : std::atoi(n.c_str());
}

/// Frame k decoded to RGB24 (rows top to bottom); empty when ffmpeg fails.
std::vector<std::uint8_t> decodeFrame(const fs::path& video, int k) {
  const std::string raw = runCommand(
      "ffmpeg -v error -i '" + video.string() + "' -vf 'select=eq(n\\," + std::to_string(k) +
      ")' -vsync 0 -frames:v 1 -f rawvideo -pix_fmt rgb24 - 2>/dev/null");
  return {raw.begin(), raw.end()};
}

/// Standard deviation of the luminance (0 … 255).
double luminanceStdDev(const std::vector<std::uint8_t>& rgb) {
  const std::size_t n = rgb.size() / 3;
  double sum = 0.0, sum2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double y = 0.299 * rgb[3 * i] + 0.587 * rgb[3 * i + 1] + 0.114 * rgb[3 * i + 2];
    sum += y;
    sum2 += y * y;
  }
  const double mean = sum / static_cast<double>(n);
  return std::sqrt(std::max(0.0, sum2 / static_cast<double>(n) - mean * mean));
}

/// Orange (the push arrow's colour, 1, 0.45, 0, lit and H.264-coded) pixels outside the legend
/// (top-right corner, which has an orange "push force" box of its own).
int orangePixels(const std::vector<std::uint8_t>& rgb, int width, int height) {
  int count = 0;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      if (x >= width - 300 && y < 200) continue;  // legend: ~260 x 170 px at any resolution
      const std::uint8_t* p = rgb.data() + 3 * (static_cast<std::size_t>(y) * width + x);
      if (p[0] > 180 && p[1] >= 60 && p[1] <= 160 && p[2] < 70) ++count;
    }
  }
  return count;
}

/// The run completed: 0, or 1 when one of the scenario's expectations fails. These tests are about
/// the files, not about the estimator's accuracy (the shortened scenario is near its thresholds:
/// lipm_dcm_jump_error_rel 0.150 vs 0.15), so both count.
bool ranToEnd(int code) {
  return code == 0 || code == 1;
}

const std::string kScenario = "'" OWCOMM_SOURCE_DIR "/scenarios/push_forward_small.yaml'";
// 1 s with the push (15 N s over 0.1 s) at 0.4 s, so it shows in the short clip
const std::string kShort = " --set duration_s=1 --set pushes[0].start_s=0.4";

TEST(RunRender, PushScenarioWritesVideoOfDurationTimesFpsFramesAndReport) {
  if (!haveFfmpeg()) GTEST_SKIP() << "ffmpeg/ffprobe not on PATH (Debian package ffmpeg)";
  ScratchDir s("push");
  const fs::path dir = s.path() / "run";
  constexpr int kWidth = 640, kHeight = 480;
  constexpr double kFps = 10.0, kDuration = 1.0;
  const Result r = owcomm(s.path(), "run " + kScenario + " --out '" + dir.string() + "'" + kShort +
                                        " --render --width 640 --height 480 --fps 10");
  ASSERT_TRUE(ranToEnd(r.code)) << r.code << ": " << r.err;
  ASSERT_TRUE(fs::is_regular_file(dir / "video.mp4")) << r.out << r.err;
  EXPECT_FALSE(fs::exists(dir / "video.mp4.partial"));

  // frame count = round(duration · fps), counted by decoding
  EXPECT_EQ(countFrames(dir / "video.mp4"), static_cast<int>(std::lround(kDuration * kFps)));

  // frames are not blank: the humanoid on the checker floor has a luminance spread of ~65 at
  // this size (measured); a blank or single-colour frame has ~0, so 20 separates them widely
  const std::vector<std::uint8_t> before = decodeFrame(dir / "video.mp4", 0);
  const std::vector<std::uint8_t> during = decodeFrame(dir / "video.mp4", 4);  // t = 0.4 s: pushed
  ASSERT_EQ(before.size(), static_cast<std::size_t>(kWidth * kHeight * 3));
  ASSERT_EQ(during.size(), before.size());
  EXPECT_GT(luminanceStdDev(before), 20.0);
  EXPECT_GT(luminanceStdDev(during), 20.0);

  // the recorded push reaches the video: the orange arrow (0.6 m at 4 mm/N for 150 N, partly
  // behind the robot from this camera; 166 px measured) appears while the push acts and not
  // before (0 px measured); 40 px leaves room for colour bleeding at marker edges, 100 px for
  // the arrow's codec noise
  const int orange_before = orangePixels(before, kWidth, kHeight);
  const int orange_during = orangePixels(during, kWidth, kHeight);
  EXPECT_LT(orange_before, 40) << "orange pixels without a push";
  EXPECT_GT(orange_during, 100) << "orange pixels while the push acts";
  std::printf("orange pixels before / during the push: %d / %d\n", orange_before, orange_during);

  // report.html beside the outputs, linking the video; the run's other files
  const std::string html = readTextFile(dir / "report.html");
  EXPECT_NE(html.find("src=\"video.mp4\""), std::string::npos);
  for (const char* f : {"summary.json", "timeseries.csv", "trajectory.bin", "support_polygon.csv"})
    EXPECT_TRUE(fs::is_regular_file(dir / f)) << f;
}

TEST(RunRender, WithoutOsmesaClearErrorExitCode5AndEverythingElseWritten) {
  ScratchDir s("noosmesa");
  const fs::path dir = s.path() / "run";
  const Result r = owcomm(s.path(),
                          "run " + kScenario + " --out '" + dir.string() + "'" + kShort +
                              " --render --width 320 --height 240 --fps 10",
                          "OWCOMM_OSMESA_LIBRARY=/nonexistent/libOSMesa.so.8");
  EXPECT_EQ(r.code, 5) << r.err;  // documented: 5 = no video, the rest written
  // one line naming what is missing, the Debian package and the override
  EXPECT_NE(r.err.find("owcomm run: --render: no video: rendering needs OSMesa (Debian package "
                       "libosmesa6)"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("/nonexistent/libOSMesa.so.8"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("OWCOMM_OSMESA_LIBRARY"), std::string::npos) << r.err;
  // the metrics table still printed, every other file still written, no video
  EXPECT_NE(r.out.find("dcm_est_rmse_m"), std::string::npos);
  for (const char* f : {"summary.json", "timeseries.csv", "trajectory.bin", "report.html"})
    EXPECT_TRUE(fs::is_regular_file(dir / f)) << f;
  EXPECT_FALSE(fs::exists(dir / "video.mp4"));
  EXPECT_FALSE(fs::exists(dir / "video.mp4.partial"));
  EXPECT_EQ(readTextFile(dir / "report.html").find("video.mp4"), std::string::npos);
}

TEST(RunRender, RenderDirRendersAFinishedRunAndRefreshesItsReport) {
  if (!haveFfmpeg()) GTEST_SKIP() << "ffmpeg/ffprobe not on PATH (Debian package ffmpeg)";
  ScratchDir s("later");
  const fs::path dir = s.path() / "run";
  Result r = owcomm(s.path(), "run " + kScenario + " --out '" + dir.string() + "'" + kShort);
  ASSERT_TRUE(ranToEnd(r.code)) << r.code << ": " << r.err;
  EXPECT_FALSE(fs::exists(dir / "video.mp4"));  // no --render: no video
  EXPECT_EQ(readTextFile(dir / "report.html").find("video.mp4"), std::string::npos);

  r = owcomm(s.path(), "render '" + dir.string() + "' --width 160 --height 120 --fps 8");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(countFrames(dir / "video.mp4"), 8);  // round(1 s · 8 fps)
  EXPECT_NE(readTextFile(dir / "report.html").find("src=\"video.mp4\""), std::string::npos);

  // a folder without trajectory.bin: input error 3 naming the file; odd width: usage error 2
  r = owcomm(s.path(), "render '" + (s.path() / "nothing").string() + "'");
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("trajectory.bin: cannot open"), std::string::npos) << r.err;
  r = owcomm(s.path(), "render '" + dir.string() + "' --width 161");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("even"), std::string::npos) << r.err;
}

// A robot whose simulated model is not its file as is (the G1: a MuJoCo 2.2 copy plus soles and
// sensors; JVRC-1: a URDF through MuJoCo's importer) renders from the model.xml its run wrote;
// before model.xml, rendering loaded the model file itself and failed on both (exit 5).
TEST(RunRender, RobotsWhoseModelTheHarnessBuildsRenderFromTheRunsModel) {
  if (!haveFfmpeg()) GTEST_SKIP() << "ffmpeg/ffprobe not on PATH (Debian package ffmpeg)";
  ScratchDir s("robots");
  for (const char* scenario : {"g1_standing", "jvrc1_standing"}) {
    const fs::path dir = s.path() / scenario;
    const Result r = owcomm(s.path(), "run '" OWCOMM_SOURCE_DIR "/scenarios/" +
                                          std::string(scenario) + ".yaml' --out '" + dir.string() +
                                          "' --set duration_s=1 --render --width 160 "
                                          "--height 120 --fps 8 --quality draft");
    EXPECT_EQ(r.code, 0) << scenario << ": " << r.err;
    EXPECT_TRUE(fs::is_regular_file(dir / "model.xml")) << scenario;
    EXPECT_EQ(countFrames(dir / "video.mp4"), 8) << scenario;  // round(1 s · 8 fps)
    // not blank (as PushScenarioWritesVideoOfDurationTimesFpsFramesAndReport)
    EXPECT_GT(luminanceStdDev(decodeFrame(dir / "video.mp4", 2)), 20.0) << scenario;
  }
}

// --quality takes draft or report; anything else is usage error 2 naming both, before a run or
// a render starts (nothing written); both levels render.
TEST(RunRender, QualityFlagValidatedAndBothLevelsRender) {
  if (!haveFfmpeg()) GTEST_SKIP() << "ffmpeg/ffprobe not on PATH (Debian package ffmpeg)";
  ScratchDir s("quality");
  const fs::path dir = s.path() / "run";
  Result r = owcomm(s.path(), "run " + kScenario + " --out '" + dir.string() + "'" + kShort +
                                  " --render --quality best");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--quality: expected draft or report, got 'best'"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir)) << "a usage error writes nothing";

  r = owcomm(s.path(), "run " + kScenario + " --out '" + dir.string() + "'" + kShort);
  ASSERT_TRUE(ranToEnd(r.code)) << r.code << ": " << r.err;
  r = owcomm(s.path(), "render '" + dir.string() + "' --quality Report");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("expected draft or report, got 'Report'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "video.mp4"));
  for (const char* quality : {"draft", "report"}) {
    r = owcomm(s.path(), "render '" + dir.string() + "' --width 160 --height 120 --fps 8 " +
                             "--quality " + quality);
    EXPECT_EQ(r.code, 0) << quality << ": " << r.err;
    EXPECT_NE(r.out.find(std::string(quality) + " quality"), std::string::npos) << r.out;
    EXPECT_EQ(countFrames(dir / "video.mp4"), 8) << quality;
  }
}

// A render killed half-way (SIGKILL: no handler, no clean-up) leaves no video.mp4, neither a new
// one nor the one an earlier render made: at most video.mp4.partial, which nothing takes for a
// video of the run.
TEST(RunRender, KilledRenderLeavesNoCompleteLookingVideo) {
  if (!haveFfmpeg()) GTEST_SKIP() << "ffmpeg/ffprobe not on PATH (Debian package ffmpeg)";
  ScratchDir s("killed");
  const fs::path dir = s.path() / "run";
  Result r = owcomm(s.path(), "run " + kScenario + " --out '" + dir.string() + "'" + kShort +
                                  " --render --width 160 --height 120 --fps 8");
  ASSERT_TRUE(ranToEnd(r.code)) << r.code << ": " << r.err;
  ASSERT_TRUE(fs::is_regular_file(dir / "video.mp4"));  // the earlier render's video

  // a long render (1 s at 240 fps, 1280x720: tens of seconds), killed once it has started
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::execl(OWCOMM_BINARY, OWCOMM_BINARY, "render", dir.c_str(), "--fps", "240",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  for (int i = 0; i < 200 && !fs::exists(dir / "video.mp4.partial"); ++i) ::usleep(50'000);
  ::usleep(500'000);  // some frames into the encoder
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status)) << "the render ended before it was killed: make it longer";
  // the orphaned ffmpeg sees the end of its input and exits; give it time to write
  ::usleep(2'000'000);
  EXPECT_FALSE(fs::exists(dir / "video.mp4")) << "a killed render left a complete-looking video";
}

TEST(RunRender, SweepOutGetsReport) {
  ScratchDir s("sweep");
  const fs::path jsonl = s.path() / "points.jsonl";
  const Result r =
      owcomm(s.path(), "sweep " + kScenario + kShort + " --grid seed=[1,2] --jobs 2 --out '" +
                           jsonl.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string html = readTextFile(s.path() / "points" / "report.html");
  EXPECT_NE(html.find("points.jsonl"), std::string::npos) << r.err;
}

}  // namespace

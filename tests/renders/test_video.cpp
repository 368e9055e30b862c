// Encoded videos: H.264 with exactly round(duration·fps) frames (counted by ffprobe), decoded
// frames not blank, and no video.mp4 left behind when encoding fails or ffmpeg is missing.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "ow/renders/render_error.hpp"
#include "ow/renders/video.hpp"
#include "render_test_util.hpp"

namespace ow::renders {
namespace {

namespace fs = std::filesystem;

/// A 1 kHz trajectory of the humanoid standing, its pelvis swaying ±5 cm sideways at 1 Hz, with
/// CoM/CoP markers and a push in the middle third.
Trajectory swayingHumanoid(const mjModel* m, double duration) {
  test::DataPtr d(mj_makeData(m));
  mj_resetDataKeyframe(m, d.get(), 0);
  Trajectory traj;
  const int samples = static_cast<int>(std::lround(duration * 1000.0));
  for (int i = 0; i <= samples; ++i) {
    const double t = i * 1e-3;
    std::vector<double> q(d->qpos, d->qpos + m->nq);
    q[1] += 0.05 * std::sin(2.0 * 3.141592653589793 * t);
    FrameOverlay o;
    o.time = t;
    o.com_W = Vec3{q[0], q[1], 0.9};
    o.cop_W = Vec3{q[0], 0.5 * q[1], 0.0};
    o.push.active = t > duration / 3 && t < 2 * duration / 3;
    o.push.point_W = {q[0], q[1] - 0.15, 1.1};
    o.push.force_W = {0.0, 150.0, 0.0};
    o.dcm_error = 0.004;
    traj.time.push_back(t);
    traj.qpos.push_back(std::move(q));
    traj.overlay.push_back(o);
  }
  return traj;
}

RenderSettings smallSettings(double fps) {
  RenderSettings s;
  s.width = 320;
  s.height = 240;
  s.fps = fps;
  return s;
}

std::string probe(const fs::path& video) {
  return test::runCommand(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,width,height,pix_fmt,nb_read_frames -of default=nw=1 '" +
      video.string() + "'");
}

TEST(Video, FrameCountEqualsDurationTimesFps) {
  auto model = test::loadHumanoid();
  ASSERT_TRUE(model);
  test::ScratchDir dir("count");
  const fs::path out = dir.path() / "video.mp4";

  // 1 s at 30 fps: 30 frames
  const RenderStats stats =
      renderTrajectory(model.get(), swayingHumanoid(model.get(), 1.0), smallSettings(30.0), out);
  EXPECT_EQ(stats.frames, 30);
  ASSERT_TRUE(fs::exists(out));
  EXPECT_FALSE(fs::exists(dir.path() / "video.mp4.partial"));
  EXPECT_FALSE(fs::exists(dir.path() / "video.mp4.ffmpeg.log"));
  const std::string info = probe(out);
  EXPECT_EQ(test::probeValue(info, "codec_name"), "h264") << info;
  EXPECT_EQ(test::probeValue(info, "nb_read_frames"), "30") << info;
  EXPECT_EQ(test::probeValue(info, "width"), "320") << info;
  EXPECT_EQ(test::probeValue(info, "height"), "240") << info;
  EXPECT_EQ(test::probeValue(info, "pix_fmt"), "yuv420p") << info;

  // the decoded middle frame is a picture, not a flat colour
  const std::string raw = test::runCommand("ffmpeg -v error -i '" + out.string() +
                                           "' -vf 'select=eq(n\\,15)' -frames:v 1 -f rawvideo "
                                           "-pix_fmt gray -");
  ASSERT_EQ(raw.size(), 320U * 240U);
  double sum = 0.0;
  double sum2 = 0.0;
  for (unsigned char c : raw) {
    sum += c;
    sum2 += static_cast<double>(c) * c;
  }
  const double mean = sum / raw.size();
  // a blank frame has std dev ~0; the floor, sky and robot give tens
  EXPECT_GT(std::sqrt(sum2 / raw.size() - mean * mean), 20.0);
}

/// The swaying humanoid with DCM markers (true, estimated 3 mm off, LIPM point) and a DCM error,
/// so the inset, its error trail and the time plot have something to draw.
Trajectory swayingHumanoidWithDcm(const mjModel* m, double duration) {
  Trajectory traj = swayingHumanoid(m, duration);
  for (std::size_t i = 0; i < traj.time.size(); ++i) {
    FrameOverlay& o = traj.overlay[i];
    const double t = traj.time[i];
    o.dcm_true_W = Vec3{(*o.com_W)[0] + 0.03, (*o.com_W)[1], 0.0};
    o.dcm_est_W = Vec3{(*o.dcm_true_W)[0] + 0.003 * std::cos(5.0 * t), (*o.dcm_true_W)[1], 0.0};
    o.dcm_est_cov_xy = std::array<double, 4>{4e-6, 0.0, 0.0, 2e-6};
    o.capture_point_W = Vec3{(*o.dcm_true_W)[0] - 0.01, (*o.dcm_true_W)[1] + 0.005, 0.0};
    o.dcm_error = 0.003 * std::abs(std::cos(5.0 * t));
  }
  return traj;
}

/// An "ffmpeg" that stores the raw frames it is given as its output file (the last argument).
fs::path rawFrameSink(const fs::path& dir) {
  const fs::path script = dir / "raw-sink";
  std::ofstream(script) << "#!/bin/sh\nfor last; do :; done\nexec cat > \"$last\"\n";
  fs::permissions(script, fs::perms::owner_all);
  return script;
}

std::string readBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Frames rendered by 2 or 3 renderers on their own threads and OSMesa contexts are the frames
// one renderer draws, byte for byte (llvmpipe is deterministic across contexts; the camera path
// is computed ahead, so no frame depends on which renderer drew the one before).
TEST(Video, ParallelFramesEqualSerialFrames) {
  auto model = test::loadHumanoid();
  ASSERT_TRUE(model);
  test::ScratchDir dir("parallel");
  EncoderSettings raw;
  raw.ffmpeg = rawFrameSink(dir.path()).string();
  const Trajectory traj = swayingHumanoidWithDcm(model.get(), 1.0);
  RenderSettings settings = smallSettings(15.0);
  std::string frames[3];
  for (int workers = 1; workers <= 3; ++workers) {
    settings.workers = workers;
    const fs::path out = dir.path() / ("frames-" + std::to_string(workers) + ".rgb");
    const RenderStats stats = renderTrajectory(model.get(), traj, settings, out, raw);
    EXPECT_EQ(stats.frames, 15);
    frames[workers - 1] = readBytes(out);
  }
  ASSERT_EQ(frames[0].size(), 15U * 320U * 240U * 3U);
  for (int w = 1; w < 3; ++w) {
    SCOPED_TRACE(std::to_string(w + 1) + " renderers");
    ASSERT_EQ(frames[w].size(), frames[0].size());
    std::size_t differing = 0;
    int largest = 0;
    for (std::size_t i = 0; i < frames[0].size(); ++i) {
      const int d = std::abs(static_cast<unsigned char>(frames[w][i]) -
                             static_cast<unsigned char>(frames[0][i]));
      differing += d != 0 ? 1 : 0;
      largest = std::max(largest, d);
    }
    EXPECT_EQ(differing, 0U) << "largest channel difference " << largest;
  }
  // and the frames differ from each other: the robot sways, the plot cursor moves
  const std::size_t frame_bytes = 320U * 240U * 3U;
  EXPECT_NE(frames[0].substr(0, frame_bytes), frames[0].substr(7 * frame_bytes, frame_bytes));
}

// A parallel render's MP4: ffprobe counts round(duration·fps) frames and reads a duration of
// frames/fps.
TEST(Video, ParallelRenderFrameCountAndDuration) {
  auto model = test::loadHumanoid();
  ASSERT_TRUE(model);
  test::ScratchDir dir("duration");
  const fs::path out = dir.path() / "video.mp4";
  RenderSettings settings = smallSettings(20.0);
  settings.workers = 2;
  renderTrajectory(model.get(), swayingHumanoidWithDcm(model.get(), 1.5), settings, out);
  const std::string info = test::runCommand(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames,duration -of default=nw=1 '" +
      out.string() + "'");
  EXPECT_EQ(test::probeValue(info, "nb_read_frames"), "30") << info;
  EXPECT_NEAR(std::atof(test::probeValue(info, "duration").c_str()), 1.5, 1e-6) << info;
}

TEST(Video, FrameCountAtAnotherRate) {
  auto model = test::loadHumanoid();
  ASSERT_TRUE(model);
  test::ScratchDir dir("rate");
  const fs::path out = dir.path() / "video.mp4";
  // 0.5 s at 24 fps: 12 frames
  renderTrajectory(model.get(), swayingHumanoid(model.get(), 0.5), smallSettings(24.0), out);
  const std::string info = probe(out);
  EXPECT_EQ(test::probeValue(info, "nb_read_frames"), "12") << info;
}

// The marker also lands in the encoded video: a yellow CoM disc at a known world point, decoded
// from the MP4, is yellow at the pixel where the camera projects that point.
TEST(Video, MarkerLandsInDecodedVideo) {
  auto model = test::loadXmlString(test::kFloorXml);
  ASSERT_TRUE(model);
  test::DataPtr data(mj_makeData(model.get()));
  mj_forward(model.get(), data.get());
  RenderSettings settings = smallSettings(30.0);
  settings.camera.mode = CameraSettings::Mode::kFixed;
  settings.camera.lookat = {0.3, -0.3, 0.0};
  settings.camera.distance = 1.5;
  settings.camera.elevation_deg = -60.0;
  settings.inset = false;
  settings.legend = false;
  const Vec3 point = {0.3, -0.3, 0.0};  // at the look-at point: the image centre

  test::ScratchDir dir("marker");
  const fs::path out = dir.path() / "video.mp4";
  const FrameSource source = [&](int, double, FrameOverlay& overlay) {
    overlay.com_W = point;
    return data.get();
  };
  renderVideo(model.get(), 0.2, source, settings, out);

  // where the point projects: the camera's look-at is the image centre (160, 120)
  const std::string raw = test::runCommand("ffmpeg -v error -i '" + out.string() +
                                           "' -vf 'select=eq(n\\,3)' -frames:v 1 -f rawvideo "
                                           "-pix_fmt rgb24 -");
  ASSERT_EQ(raw.size(), 3U * 320U * 240U);
  // the disc's top face is 3 mm above the point: < 1 px here; the disc is ~20 px across
  const auto* px = reinterpret_cast<const unsigned char*>(raw.data()) + 3 * (120 * 320 + 160);
  // yellow (255, 255, 0) after yuv420p at crf 23 (measured (253, 251, 13)): 2x2 chroma
  // subsampling and quantization smear blue in from the grey floor (~200, 200, 200), so 30; a
  // disc drawn 5 cm off (its edge at this pixel) gives (243, 253, 52) and fails
  EXPECT_GT(px[0], 225) << "R";
  EXPECT_GT(px[1], 225) << "G";
  EXPECT_LT(px[2], 30) << "B";
}

/// An "ffmpeg" that writes a few bytes to its output (last argument) and fails, like an encoder
/// dying half-way.
fs::path failingEncoder(const fs::path& dir) {
  const fs::path script = dir / "fake-ffmpeg";
  std::ofstream(script) << "#!/bin/sh\nfor last; do :; done\necho half > \"$last\"\n"
                           "echo 'fake encoder failure' >&2\nexit 1\n";
  fs::permissions(script, fs::perms::owner_all);
  return script;
}

TEST(Video, FailedEncoderLeavesNoVideo) {
  auto model = test::loadHumanoid();
  ASSERT_TRUE(model);
  test::ScratchDir dir("fail");
  const fs::path out = dir.path() / "video.mp4";
  std::ofstream(out) << "stale video from an earlier run";

  EncoderSettings encoder;
  encoder.ffmpeg = failingEncoder(dir.path()).string();
  try {
    renderTrajectory(model.get(), swayingHumanoid(model.get(), 0.5), smallSettings(30.0), out,
                     encoder);
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("fake encoder failure"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(out)) << "a failed run must not leave video.mp4 (stale or half)";
  EXPECT_FALSE(fs::exists(dir.path() / "video.mp4.partial"));
  EXPECT_TRUE(fs::exists(dir.path() / "video.mp4.ffmpeg.log")) << "the log stays for diagnosis";
}

TEST(Video, RunStoppedHalfWayLeavesNoVideo) {
  test::ScratchDir dir("abort");
  const fs::path out = dir.path() / "video.mp4";
  {
    VideoEncoder video(out, 64, 48, 30.0);
    const std::vector<std::uint8_t> grey(64 * 48 * 3, 128);
    for (int i = 0; i < 10; ++i) video.writeFrame(grey.data());
    EXPECT_FALSE(fs::exists(out)) << "the final name appears only at finish()";
  }  // destroyed without finish(): an exception or a stop half-way
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(dir.path() / "video.mp4.partial"));
}

TEST(Video, MissingFfmpegGivesClearError) {
  test::ScratchDir dir("noffmpeg");
  EncoderSettings encoder;
  encoder.ffmpeg = "/nonexistent/ffmpeg";
  try {
    VideoEncoder video(dir.path() / "video.mp4", 64, 48, 30.0, encoder);
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("Debian package ffmpeg"), std::string::npos) << what;
    EXPECT_NE(what.find("/nonexistent/ffmpeg"), std::string::npos) << what;
  }
  EXPECT_FALSE(fs::exists(dir.path() / "video.mp4"));
}

TEST(Video, MissingOsmesaFailsBeforeWritingAnything) {
  auto model = test::loadHumanoid();
  ASSERT_TRUE(model);
  test::ScratchDir dir("noosmesa");
  const fs::path out = dir.path() / "video.mp4";
  ::setenv(kOsMesaLibraryEnv, "/nonexistent/libOSMesa.so.8", 1);
  EXPECT_THROW(
      renderTrajectory(model.get(), swayingHumanoid(model.get(), 0.2), smallSettings(30.0), out),
      RenderError);
  ::unsetenv(kOsMesaLibraryEnv);
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

TEST(Video, RejectsInconsistentTrajectory) {
  auto model = test::loadHumanoid();
  ASSERT_TRUE(model);
  test::ScratchDir dir("bad");
  Trajectory traj = swayingHumanoid(model.get(), 0.1);
  traj.qpos[3].pop_back();
  try {
    renderTrajectory(model.get(), traj, smallSettings(30.0), dir.path() / "video.mp4");
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("sample 3"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ow::renders

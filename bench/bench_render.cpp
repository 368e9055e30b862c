// Rendering speed at 1280x720 on OSMesa (llvmpipe), ours against MuJoCo's `record` sample, same
// model, same resolution, same settings, same run. The argument is the quality:
//   0: the model's (MSAA 4, 4096 shadow map, shadows and floor reflection): what the sample
//      renders unchanged; 1: `--quality report`; 2: `--quality draft` (applyRenderQuality).
//   BM_RecordSampleFrame/q: what sample/record.cc does per frame: mjv_updateScene, mjr_render into
//     the off-screen buffer, a "Time = …" overlay, mjr_readPixels of RGB and depth, the depth
//     image sub-sampled into the lower-left corner, fwrite of the raw RGB (here to /dev/null).
//     Its settings: free camera at the model's centre, distance 1.5·extent, font scale 200, the
//     model's off-screen size; the quality q set on its model copy and scene flags.
//   BM_RenderFrame/q: OffscreenRenderer::render with RenderSettings at quality q (CoM-following
//     camera, all overlay markers, push arrow, text, legend, the DCM inset with a 1 s error trail,
//     the time plot of 10 s) + the row flip, then the same fwrite to /dev/null (videos pipe it to
//     ffmpeg instead).
// Physics is not stepped in either (the "stand" keyframe is drawn); both are wall-clock timed,
// because llvmpipe renders on worker threads. One renderer, one thread: the parallel renderers of
// renderTrajectory are measured end to end (docs/rendering.md). BM_RenderFrame reports
// ratio_vs_record = its fps over the sample's at the same quality, measured just before it.
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "ow/renders/offscreen_renderer.hpp"
#include "ow/renders/osmesa_context.hpp"
#include "ow/renders/render_error.hpp"

namespace {

double g_record_fps[3] = {0.0, 0.0, 0.0};  // BM_RecordSampleFrame/q, q = 0, 1, 2

/// Quality q of the benchmarks: 0 the model's, 1 report, 2 draft.
ow::renders::RenderSettings qualitySettings(int q) {
  ow::renders::RenderSettings s;  // 1280x720
  if (q == 0) {
    s.msaa_samples = -1;
    s.shadow_size = -1;
    s.shadows = s.reflections = s.skybox = true;
  } else {
    applyRenderQuality(
        q == 1 ? ow::renders::RenderQuality::kReport : ow::renders::RenderQuality::kDraft, s);
  }
  return s;
}

/// Runs frame() for every benchmark iteration; returns frames per wall-clock second.
template <class Frame>
double timedLoop(benchmark::State& state, Frame&& frame) {
  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state) frame();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return seconds > 0.0 ? static_cast<double>(state.iterations()) / seconds : 0.0;
}

struct Humanoid {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  char error[512] = "";
  Humanoid() {
    m = mj_loadXML(OWCOMM_HUMANOID_MJCF, nullptr, error, sizeof(error));
    if (m == nullptr) return;
    d = mj_makeData(m);
    mj_resetDataKeyframe(m, d, mj_name2id(m, mjOBJ_KEY, "stand"));
    mj_forward(m, d);
  }
  ~Humanoid() {
    mj_deleteData(d);
    mj_deleteModel(m);
  }
};

void BM_RecordSampleFrame(benchmark::State& state) {
  Humanoid h;
  if (h.m == nullptr) {
    state.SkipWithError(h.error);
    return;
  }
  std::unique_ptr<ow::renders::OsMesaContext> gl;
  try {
    gl = std::make_unique<ow::renders::OsMesaContext>();
  } catch (const ow::renders::RenderError& e) {
    state.SkipWithError(e.what());
    return;
  }

  // the sample's setup
  mjvScene scn;
  mjvCamera cam;
  mjvOption opt;
  mjrContext con;
  mjv_defaultCamera(&cam);
  mjv_defaultOption(&opt);
  mjv_defaultScene(&scn);
  mjr_defaultContext(&con);
  // the quality under test, on the model the sample renders and on its scene
  const int q = static_cast<int>(state.range(0));
  const ow::renders::RenderSettings quality = qualitySettings(q);
  if (quality.msaa_samples >= 0) h.m->vis.quality.offsamples = quality.msaa_samples;
  if (quality.shadow_size > 0) h.m->vis.quality.shadowsize = quality.shadow_size;
  mjv_makeScene(h.m, &scn, 2000);
  scn.flags[mjRND_SHADOW] = quality.shadows ? 1 : 0;
  scn.flags[mjRND_REFLECTION] = quality.reflections ? 1 : 0;
  scn.flags[mjRND_SKYBOX] = quality.skybox ? 1 : 0;
  mjr_makeContext(h.m, &con, mjFONTSCALE_200);
  for (int i = 0; i < 3; ++i) cam.lookat[i] = h.m->stat.center[i];
  cam.distance = 1.5 * h.m->stat.extent;
  mjr_setBuffer(mjFB_OFFSCREEN, &con);
  const mjrRect viewport = mjr_maxViewport(&con);
  const int W = viewport.width;
  const int H = viewport.height;
  std::vector<unsigned char> rgb(3 * static_cast<std::size_t>(W) * H);
  std::vector<float> depth(static_cast<std::size_t>(W) * H);
  std::FILE* sink = std::fopen("/dev/null", "wb");

  auto frame = [&] {
    mjv_updateScene(h.m, h.d, &opt, nullptr, &cam, mjCAT_ALL, &scn);
    mjr_render(viewport, &scn, &con);
    char stamp[50];
    std::snprintf(stamp, sizeof(stamp), "Time = %.3f", h.d->time);
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, stamp, nullptr, &con);
    mjr_readPixels(rgb.data(), depth.data(), viewport, &con);
    constexpr int NS = 3;  // the sample's depth sub-sampling
    for (int r = 0; r < H; r += NS) {
      for (int c = 0; c < W; c += NS) {
        const int adr = (r / NS) * W + c / NS;
        rgb[3 * adr] = rgb[3 * adr + 1] = rgb[3 * adr + 2] =
            static_cast<unsigned char>((1.0F - depth[r * W + c]) * 255.0F);
      }
    }
    std::fwrite(rgb.data(), 3, static_cast<std::size_t>(W) * H, sink);
  };
  frame();  // warm-up: shader compilation, shadow map allocation
  g_record_fps[q] = timedLoop(state, frame);

  std::fclose(sink);
  mjr_freeContext(&con);
  mjv_freeScene(&scn);
  state.counters["width"] = W;
  state.counters["height"] = H;
  state.counters["fps"] = g_record_fps[q];
}

void BM_RenderFrame(benchmark::State& state) {
  Humanoid h;
  if (h.m == nullptr) {
    state.SkipWithError(h.error);
    return;
  }
  const int q = static_cast<int>(state.range(0));
  const ow::renders::RenderSettings settings = qualitySettings(q);
  std::unique_ptr<ow::renders::OffscreenRenderer> renderer;
  try {
    renderer = std::make_unique<ow::renders::OffscreenRenderer>(h.m, settings);
  } catch (const ow::renders::RenderError& e) {
    state.SkipWithError(e.what());
    return;
  }

  // a full overlay: every marker, the covariance ellipse, support polygon, push arrow
  ow::renders::FrameOverlay overlay;
  const double x = h.d->subtree_com[0];
  const double y = h.d->subtree_com[1];
  overlay.com_W = ow::renders::Vec3{x, y, h.d->subtree_com[2]};
  overlay.dcm_true_W = ow::renders::Vec3{x + 0.03, y, 0.0};
  overlay.dcm_est_W = ow::renders::Vec3{x + 0.035, y + 0.005, 0.0};
  overlay.dcm_est_cov_xy = std::array<double, 4>{1e-4, 2e-5, 2e-5, 5e-5};
  overlay.capture_point_W = ow::renders::Vec3{x + 0.032, y, 0.0};
  overlay.cop_W = ow::renders::Vec3{x + 0.01, y, 0.0};
  overlay.support_polygon_W = {{-0.08, -0.17}, {0.16, -0.17}, {0.16, 0.17}, {-0.08, 0.17}};
  overlay.push = {true, {x - 0.15, y, 1.1}, {150.0, 0.0, 0.0}};
  overlay.dcm_error = 0.005;
  for (int i = 0; i < 100; ++i) {  // 1 s of trail every 10 ms
    overlay.dcm_error_trail_W.push_back({0.005 * std::cos(0.1 * i), 0.004 * std::sin(0.1 * i)});
  }
  ow::renders::TimePlot plot;  // 10 s at 1 kHz
  for (int i = 0; i <= 10000; ++i) {
    plot.time.push_back(1e-3 * i);
    plot.value.push_back(5.0 + 3.0 * std::sin(1e-3 * i));
  }
  plot.title = "DCM error (mm)";
  renderer->setTimePlot(plot);
  overlay.time = 4.0;

  std::vector<std::uint8_t> rgb(3 * static_cast<std::size_t>(settings.width) * settings.height);
  std::FILE* sink = std::fopen("/dev/null", "wb");
  auto frame = [&] {
    renderer->render(h.d, overlay, rgb.data());
    std::fwrite(rgb.data(), 1, rgb.size(), sink);
  };
  frame();  // warm-up
  const double fps = timedLoop(state, frame);
  std::fclose(sink);

  state.counters["width"] = settings.width;
  state.counters["height"] = settings.height;
  state.counters["fps"] = fps;
  state.counters["quality"] = q;
  if (g_record_fps[q] > 0.0) state.counters["ratio_vs_record"] = fps / g_record_fps[q];
}

}  // namespace

// sample then ours at each quality, so each ratio compares neighbouring measurements
BENCHMARK(BM_RecordSampleFrame)->Arg(0)->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(BM_RenderFrame)->Arg(0)->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(BM_RecordSampleFrame)->Arg(1)->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(BM_RenderFrame)->Arg(1)->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(BM_RecordSampleFrame)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(BM_RenderFrame)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(3.0);

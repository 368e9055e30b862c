#include "ow/renders/video.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <thread>

#include "frame_pipeline.hpp"
#include "ow/renders/render_error.hpp"

namespace ow::renders {
namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

/// One frame of a recorded clip: the sample it shows and the camera's look-at (x, y in W, m).
struct ClipFrame {
  std::size_t sample = 0;
  Vec2 lookat{};
};

/// Throws RenderError unless trajectory has one qpos of model->nq values per sample and one
/// overlay per sample or none.
void checkTrajectory(const mjModel* model, const Trajectory& trajectory) {
  const std::size_t n = trajectory.time.size();
  if (model == nullptr) throw RenderError("renderTrajectory: model is null");
  if (n == 0 || trajectory.qpos.size() != n ||
      (!trajectory.overlay.empty() && trajectory.overlay.size() != n)) {
    throw RenderError(
        "renderTrajectory: expected equal numbers of times, qpos and overlays "
        "(overlays may be empty), got " +
        std::to_string(n) + ", " + std::to_string(trajectory.qpos.size()) + ", " +
        std::to_string(trajectory.overlay.size()));
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (trajectory.qpos[i].size() != static_cast<std::size_t>(model->nq)) {
      throw RenderError("renderTrajectory: sample " + std::to_string(i) +
                        ": expected nq = " + std::to_string(model->nq) + " qpos values, got " +
                        std::to_string(trajectory.qpos[i].size()));
    }
  }
}

/// The frames of a clip from the first to the last sample time: frame k shows the sample nearest
/// to time[0] + k/fps, the camera following its CoM ground projection (followLookat), computed
/// ahead so that any renderer can draw any frame.
std::vector<ClipFrame> planClip(const mjModel* model, const Trajectory& trajectory,
                                const RenderSettings& settings) {
  const double t0 = trajectory.time.front();
  const int frames = videoFrameCount(trajectory.time.back() - t0, settings.fps);
  std::unique_ptr<mjData, DataDeleter> data(mj_makeData(model));
  std::vector<ClipFrame> clip(static_cast<std::size_t>(std::max(frames, 0)));
  for (int k = 0; k < frames; ++k) {
    ClipFrame& f = clip[static_cast<std::size_t>(k)];
    f.sample = nearestSample(trajectory.time, t0 + k / settings.fps);
    // the CoM of the whole model (subtree of the world body) needs only the kinematics
    const std::vector<double>& q = trajectory.qpos[f.sample];
    std::copy(q.begin(), q.end(), data->qpos);
    mj_kinematics(model, data.get());
    mj_comPos(model, data.get());
    const Vec2 target = {data->subtree_com[0], data->subtree_com[1]};
    const Vec2* previous = k > 0 ? &clip[static_cast<std::size_t>(k - 1)].lookat : nullptr;
    f.lookat = followLookat(settings.camera, settings.fps, previous, target);
  }
  return clip;
}

/// Sets LP_NUM_THREADS for llvmpipe unless it is set already or the count is negative (Mesa's
/// default then); Mesa reads it when the process's first context is created, later calls change
/// nothing.
void setLlvmpipeThreads(const RenderSettings& settings) {
  const int threads =
      settings.llvmpipe_threads >= 0 ? settings.llvmpipe_threads : kDefaultLlvmpipeThreads;
  if (threads >= 0) ::setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 0);
}

/// The clip's DCM error (mm) over time, for the plot under the video (empty without overlays).
TimePlot dcmErrorPlot(const Trajectory& trajectory) {
  TimePlot plot;
  plot.title = "DCM error (mm)";
  for (std::size_t i = 0; i < trajectory.overlay.size(); ++i) {
    const std::optional<double>& e = trajectory.overlay[i].dcm_error;
    plot.time.push_back(trajectory.time[i]);
    plot.value.push_back(e ? 1000.0 * *e : std::nan(""));
  }
  return plot;
}

/// Fills overlay's error trail: estimated − true DCM (x, y) every 10 ms over the second up to
/// sample, oldest first, from the samples that have both.
void fillErrorTrail(const Trajectory& trajectory, std::size_t sample, FrameOverlay& overlay) {
  constexpr double kWindow = 1.0;    // s
  constexpr double kSpacing = 0.01;  // s
  overlay.dcm_error_trail_W.clear();
  if (trajectory.overlay.empty()) return;
  const double t_end = trajectory.time[sample];
  double next = t_end;
  for (std::size_t i = sample + 1; i-- > 0 && trajectory.time[i] >= t_end - kWindow;) {
    if (trajectory.time[i] > next) continue;
    next -= kSpacing;
    const FrameOverlay& o = trajectory.overlay[i];
    if (!o.dcm_est_W || !o.dcm_true_W) continue;
    overlay.dcm_error_trail_W.push_back(
        {(*o.dcm_est_W)[0] - (*o.dcm_true_W)[0], (*o.dcm_est_W)[1] - (*o.dcm_true_W)[1]});
  }
  std::reverse(overlay.dcm_error_trail_W.begin(), overlay.dcm_error_trail_W.end());
}

/// What one worker renders: frames w, w + workers, … of clip, with its own renderer.
struct WorkerJob {
  const mjModel* model;
  const Trajectory* trajectory;
  const std::vector<ClipFrame>* clip;
  OffscreenRenderer* renderer;
  int worker;
  int workers;
};

/// Renders a worker's frames into the pipeline (its own mjData, mj_forward per frame); an error
/// stops the pipeline. Adds the wall time spent rendering to render_seconds.
void renderWorker(const WorkerJob& job, FramePipeline& pipeline, double& render_seconds) {
  try {
    std::unique_ptr<mjData, DataDeleter> data(mj_makeData(job.model));
    const Trajectory& traj = *job.trajectory;
    const int frames = static_cast<int>(job.clip->size());
    FrameOverlay overlay;
    for (int k = job.worker; k < frames; k += job.workers) {
      std::uint8_t* rgb = pipeline.acquire(k);
      if (rgb == nullptr) break;
      const ClipFrame& f = (*job.clip)[static_cast<std::size_t>(k)];
      const std::vector<double>& q = traj.qpos[f.sample];
      std::copy(q.begin(), q.end(), data->qpos);
      mj_forward(job.model, data.get());
      overlay = traj.overlay.empty() ? FrameOverlay{} : traj.overlay[f.sample];
      overlay.time = traj.time[f.sample];
      fillErrorTrail(traj, f.sample, overlay);
      const Clock::time_point t0 = Clock::now();
      job.renderer->renderAt(data.get(), overlay, f.lookat, rgb);
      render_seconds += seconds(Clock::now() - t0);
      pipeline.publish(k);
    }
  } catch (...) {
    pipeline.fail(std::current_exception());
  }
  job.renderer->releaseContext();
}

/// Sends frames 0 … frames−1 from the pipeline to video, in order.
void encodeInOrder(FramePipeline& pipeline, int frames, VideoEncoder& video) {
  for (int k = 0; k < frames; ++k) {
    video.writeFrame(pipeline.next(k));
    pipeline.done(k);
  }
}

}  // namespace

int videoFrameCount(double duration, double fps) {
  if (!(duration >= 0.0) || !(fps > 0.0)) return 0;
  return static_cast<int>(std::lround(duration * fps));
}

std::size_t nearestSample(std::span<const double> times, double t) {
  // first sample not before t, then compare with its predecessor
  const auto it = std::lower_bound(times.begin(), times.end(), t);
  if (it == times.begin()) return 0;
  if (it == times.end()) return times.size() - 1;
  const std::size_t hi = static_cast<std::size_t>(it - times.begin());
  return (t - times[hi - 1] <= times[hi] - t) ? hi - 1 : hi;
}

RenderStats renderVideo(const mjModel* model, double duration, const FrameSource& source,
                        const RenderSettings& settings, const std::filesystem::path& output,
                        const EncoderSettings& encoder) {
  const Clock::time_point start = Clock::now();
  const int frames = videoFrameCount(duration, settings.fps);
  if (frames <= 0) {
    throw RenderError("renderVideo: a clip of " + std::to_string(duration) + " s at " +
                      std::to_string(settings.fps) + " fps has no frame");
  }

  // renderer first: a missing OSMesa fails before ffmpeg starts
  OffscreenRenderer renderer(model, settings);
  VideoEncoder video(output, settings.width, settings.height, settings.fps, encoder);
  std::vector<std::uint8_t> rgb(3 * static_cast<std::size_t>(settings.width) *
                                static_cast<std::size_t>(settings.height));

  RenderStats stats;
  FrameOverlay overlay;
  for (int k = 0; k < frames; ++k) {
    const double t = k / settings.fps;
    overlay = FrameOverlay{};
    overlay.time = t;
    mjData* data = source(k, t, overlay);
    if (data == nullptr)
      throw RenderError("renderVideo: frame source gave no data at frame " + std::to_string(k));
    const Clock::time_point t0 = Clock::now();
    renderer.render(data, overlay, rgb.data());
    stats.render_seconds += seconds(Clock::now() - t0);
    video.writeFrame(rgb.data());
  }
  video.finish();
  stats.frames = video.frames();
  stats.total_seconds = seconds(Clock::now() - start);
  return stats;
}

RenderStats renderTrajectory(const mjModel* model, const Trajectory& trajectory,
                             const RenderSettings& settings, const std::filesystem::path& output,
                             const EncoderSettings& encoder) {
  const Clock::time_point start = Clock::now();
  checkTrajectory(model, trajectory);
  const std::vector<ClipFrame> clip = planClip(model, trajectory, settings);
  if (clip.empty()) {
    throw RenderError("renderTrajectory: a clip of " +
                      std::to_string(trajectory.time.back() - trajectory.time.front()) + " s at " +
                      std::to_string(settings.fps) + " fps has no frame");
  }

  // renderers first, on this thread one after the other (a missing OSMesa fails before ffmpeg
  // starts; MuJoCo's GL loader is process-global), then each released for its worker
  setLlvmpipeThreads(settings);
  const int workers = std::clamp(settings.workers > 0 ? settings.workers : kDefaultRenderWorkers, 1,
                                 static_cast<int>(clip.size()));
  const TimePlot plot = dcmErrorPlot(trajectory);
  std::vector<std::unique_ptr<OffscreenRenderer>> renderers;
  for (int w = 0; w < workers; ++w) {
    renderers.push_back(std::make_unique<OffscreenRenderer>(model, settings));
    renderers.back()->setTimePlot(plot);
    renderers.back()->releaseContext();
  }
  VideoEncoder video(output, settings.width, settings.height, settings.fps, encoder);

  // workers render frame k = w, w + workers, …; this thread encodes them in order
  FramePipeline pipeline(workers, 3 * static_cast<std::size_t>(settings.width) *
                                      static_cast<std::size_t>(settings.height));
  std::vector<double> render_seconds(static_cast<std::size_t>(workers), 0.0);
  {
    std::vector<std::jthread> threads;
    for (int w = 0; w < workers; ++w) {
      threads.emplace_back([&, w] {
        renderWorker(
            {model, &trajectory, &clip, renderers[static_cast<std::size_t>(w)].get(), w, workers},
            pipeline, render_seconds[static_cast<std::size_t>(w)]);
      });
    }
    try {
      encodeInOrder(pipeline, static_cast<int>(clip.size()), video);
    } catch (...) {
      pipeline.stop();
      throw;  // the threads join first, then video aborts and removes its partial file
    }
  }
  video.finish();

  RenderStats stats;
  stats.frames = video.frames();
  for (double s : render_seconds) stats.render_seconds += s;
  stats.total_seconds = seconds(Clock::now() - start);
  return stats;
}

}  // namespace ow::renders

#pragma once
// MuJoCo scene -> RGB pixels, off-screen on an OSMesa context, with the overlay markers and text.

#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include <mujoco/mujoco.h>

#include "ow/renders/osmesa_context.hpp"
#include "ow/renders/overlay.hpp"

namespace ow::renders {

/// Where the camera looks from. Angles follow mjvCamera: azimuth about +z from +x, elevation
/// negative when looking down.
struct CameraSettings {
  enum class Mode {
    kFollowCom,  ///< look-at follows the true CoM ground projection (first-order smoothed)
    kFixed,      ///< look-at stays at `lookat`
  };
  Mode mode = Mode::kFollowCom;
  double distance = 2.6;         ///< camera distance from the look-at point (m)
  double azimuth_deg = 135.0;    ///< (deg)
  double elevation_deg = -20.0;  ///< (deg)
  Vec3 lookat{0.0, 0.0, 0.7};    ///< kFixed: look-at point in W (m); kFollowCom: only z is used
                                 ///< (height of the look-at point above the ground)
  double follow_time_constant = 0.4;  ///< kFollowCom smoothing time constant (s); 0: no smoothing
};

/// Renderers of renderTrajectory when RenderSettings::workers is 0, and LP_NUM_THREADS when
/// llvmpipe_threads is -1 (negative: not set, Mesa's own default of one rasterizer thread per
/// core): the fastest of the combinations measured on 2 idle cores (docs/rendering.md, "Parallel
/// frames").
inline constexpr int kDefaultRenderWorkers = 2;
inline constexpr int kDefaultLlvmpipeThreads = -1;

/// Named render quality levels (`--quality`); applyRenderQuality gives their settings, chosen by
/// measurement on llvmpipe (docs/rendering.md, "Quality levels").
enum class RenderQuality {
  kDraft,   ///< quickest: no MSAA, shadows or reflections
  kReport,  ///< the default: what reports and papers show
};

/// Resolution, frame rate, camera and rendering quality of a render.
struct RenderSettings {
  int width = 1280;   ///< frame width (px)
  int height = 720;   ///< frame height (px)
  double fps = 30.0;  ///< frames per second of video time (1/s)
  CameraSettings camera;
  OverlayStyle style;
  bool text = true;    ///< draw time and DCM error top-left
  bool legend = true;  ///< draw the marker legend top-right
  /// multisample anti-aliasing samples of the off-screen buffer; -1 keeps the model's
  /// visual/quality/offsamples (MuJoCo default 4). Off by default: on llvmpipe any MSAA (2 or 4)
  /// more than doubles the cost of a frame (docs/rendering.md has the numbers)
  int msaa_samples = 0;
  /// shadow map side (px); -1 keeps the model's visual/quality/shadowsize (MuJoCo default
  /// 4096). 2048 looks the same at 720p and saves ~15 % of a frame on llvmpipe
  int shadow_size = 2048;
  bool shadows = true;      ///< shadow-casting lights (mjRND_SHADOW): two more passes a frame
  bool reflections = true;  ///< reflective materials, e.g. the floor (mjRND_REFLECTION)
  bool skybox = true;       ///< the model's skybox texture, if it has one (mjRND_SKYBOX)
  /// renderTrajectory: renderers working at once, each on its own thread with its own OSMesa
  /// context, frame k on renderer k mod workers; 0 chooses (kDefaultRenderWorkers)
  int workers = 0;
  /// LP_NUM_THREADS (llvmpipe's rasterizer threads per context) that renderTrajectory sets
  /// when the variable is unset, before the process's first OSMesa context (Mesa reads it once
  /// per process); -1 chooses (kDefaultLlvmpipeThreads), a set LP_NUM_THREADS always wins
  int llvmpipe_threads = -1;
  /// 2-D top view zoomed on the DCMs in the lower-left corner, centred on the true DCM (x right,
  /// y up, a world-fixed grid): the estimate (blue square), the true DCM (red cross), the LIPM
  /// point (magenta ring), the estimate's 2σ ellipse and recent error trail, a scale bar.
  /// Markers are sized in pixels, so a few millimetres apart they stay separate
  bool inset = true;
  double inset_fraction = 0.42;  ///< inset side as a fraction of the frame height
  double inset_span = 0.05;      ///< ground distance (m) across the inset's height
  /// time plot (setTimePlot) in the lower right, beside the inset, with a cursor at the frame's
  /// time
  bool plot = true;
  double plot_fraction = 0.2;  ///< plot height as a fraction of the frame height
  /// robot geoms whose centre is lower than this above the ground (the feet) are drawn with
  /// foot_alpha, so markers under the soles (CoP, support polygon) stay visible; 0 disables
  double translucent_height = 0.12;
  float foot_alpha = 0.45F;
};

/// Sets the quality fields of settings (msaa_samples, shadow_size, shadows, reflections, skybox)
/// to those of quality; the other fields are left alone.
void applyRenderQuality(RenderQuality quality, RenderSettings& settings);

/// "draft" or "report".
const char* renderQualityName(RenderQuality quality);

/// The quality named name ("draft", "report"); false (quality unchanged) for any other name.
bool parseRenderQuality(std::string_view name, RenderQuality& quality);

/// Look-at (x, y in W, m) of camera c at the next frame of a clip at fps: c.lookat for kFixed;
/// for kFollowCom target (the CoM ground projection) at the first frame (previous null), else
/// the previous look-at moved towards target by a first-order filter (follow_time_constant).
Vec2 followLookat(const CameraSettings& c, double fps, const Vec2* previous, const Vec2& target);

/// Renders frames of one model. Owns a copy of the model whose visual/global offwidth and
/// offheight are raised to the resolution (the caller's model is not changed), the OSMesa
/// context, the MuJoCo scene and render context. Not thread-safe; one per thread.
class OffscreenRenderer {
 public:
  /// Copies model, creates the OSMesa context and MuJoCo contexts for settings; throws
  /// RenderError when OSMesa is missing or the resolution is not positive.
  OffscreenRenderer(const mjModel* model, const RenderSettings& settings);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// Renders data (mj_forward already run, for a model with the same sizes as the one given to
  /// the constructor) with overlay into rgb: width*height*3 bytes, rows top to bottom.
  void render(mjData* data, const FrameOverlay& overlay, std::uint8_t* rgb);

  /// Renders as render() does, but with the camera's look-at at lookat_xy (x, y in W, m; the
  /// height from settings().camera), e.g. a point of a path from followLookat computed ahead,
  /// so frames rendered out of order or by several renderers match a serial render.
  void renderAt(mjData* data, const FrameOverlay& overlay, const Vec2& lookat_xy,
                std::uint8_t* rgb);

  /// Leaves the calling thread without a current OpenGL context, so that another thread may
  /// render with this renderer next (render and renderAt make its context current).
  void releaseContext() noexcept { context_.release(); }

  /// Snaps a following camera onto the CoM at the next frame (call before a new clip).
  void resetCamera() { camera_initialized_ = false; }

  /// The OpenGL camera of the last rendered frame (pose in W, frustum), for projecting points:
  /// the average of the scene's two eye cameras, which is what mono rendering uses (each eye is
  /// offset by half the model's inter-pupillary distance, visual/global/ipd).
  mjvGLCamera glCamera() const { return main_camera_; }
  /// Viewport of the DCM inset in the frame (OpenGL pixels, origin bottom-left; zero size when
  /// the inset is off).
  mjrRect insetViewport() const;
  /// Where the inset draws the ground point p_W (x, y in W, m) of a frame whose true DCM is
  /// centre_W: OpenGL pixel coordinates (x from the left, y from the bottom of the frame).
  Vec2 insetPixel(const Vec2& centre_W, const Vec2& p_W) const;
  /// Viewport of the time plot (zero size when it is off or has no data).
  mjrRect plotViewport() const;
  /// The series the time plot draws for every later frame (its cursor at the frame's time).
  void setTimePlot(const TimePlot& plot);
  /// The abstract scene of the last rendered frame (robot and overlay geoms).
  const mjvScene& scene() const { return scene_; }
  const RenderSettings& settings() const { return settings_; }
  /// GL_RENDERER of the OSMesa context.
  std::string glRenderer() const { return context_.renderer(); }

 private:
  void updateCamera(const mjData* data);
  void setCamera(const Vec2& lookat_xy);
  void renderFrame(mjData* data, const FrameOverlay& overlay, std::uint8_t* rgb);
  void drawText(const FrameOverlay& overlay);
  void drawInset(const FrameOverlay& overlay);
  void drawPlot(const FrameOverlay& overlay);

  RenderSettings settings_;
  OsMesaContext context_;
  mjModel* model_ = nullptr;  // owned copy with the off-screen size raised
  mjvScene scene_{};
  mjvCamera camera_{};
  mjvOption option_{};
  mjrContext gl_{};
  bool camera_initialized_ = false;
  mjvGLCamera main_camera_{};          // mono camera of the main view (average of the two eyes)
  std::unique_ptr<mjvFigure> figure_;  // the time plot (~800 kB: on the heap)
  std::size_t plot_points_ = 0;        // points of the time plot's series
  std::unique_ptr<std::uint8_t[]> bottom_up_;  // mjr_readPixels output, rows bottom to top
};

}  // namespace ow::renders

#include "ow/renders/offscreen_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "ow/renders/render_error.hpp"

namespace ow::renders {
namespace {

constexpr int kMaxGeom = 4000;  // robot geoms (tens) + overlay (tens); generous headroom

}  // namespace

void applyRenderQuality(RenderQuality quality, RenderSettings& settings) {
  // measured on llvmpipe at 1280x720 (docs/rendering.md, "Quality levels")
  switch (quality) {
    case RenderQuality::kDraft:
      settings.msaa_samples = 0;
      settings.shadow_size = 1024;
      settings.shadows = false;
      settings.reflections = false;
      settings.skybox = false;
      return;
    case RenderQuality::kReport:
      // shadows show contact and height; the 0.1 floor reflection costs ~20 % and barely shows
      settings.msaa_samples = 0;
      settings.shadow_size = 2048;
      settings.shadows = true;
      settings.reflections = false;
      settings.skybox = true;
      return;
  }
}

const char* renderQualityName(RenderQuality quality) {
  return quality == RenderQuality::kDraft ? "draft" : "report";
}

bool parseRenderQuality(std::string_view name, RenderQuality& quality) {
  for (RenderQuality q : {RenderQuality::kDraft, RenderQuality::kReport}) {
    if (name == renderQualityName(q)) {
      quality = q;
      return true;
    }
  }
  return false;
}

Vec2 followLookat(const CameraSettings& c, double fps, const Vec2* previous, const Vec2& target) {
  if (c.mode == CameraSettings::Mode::kFixed) return {c.lookat[0], c.lookat[1]};
  if (previous == nullptr || c.follow_time_constant <= 0.0) return target;
  // first-order filter, time constant follow_time_constant, one step per frame
  const double alpha = 1.0 - std::exp(-1.0 / (fps * c.follow_time_constant));
  return {(*previous)[0] + alpha * (target[0] - (*previous)[0]),
          (*previous)[1] + alpha * (target[1] - (*previous)[1])};
}

OffscreenRenderer::OffscreenRenderer(const mjModel* model, const RenderSettings& settings)
    : settings_(settings) {
  if (model == nullptr) throw RenderError("OffscreenRenderer: model is null");
  if (settings.width <= 0 || settings.height <= 0 || !(settings.fps > 0.0)) {
    throw RenderError("OffscreenRenderer: expected positive width, height and fps, got " +
                      std::to_string(settings.width) + "x" + std::to_string(settings.height) +
                      " at " + std::to_string(settings.fps) + " fps");
  }

  // own copy: the off-screen buffer is sized from visual/global at mjr_makeContext time
  model_ = mj_copyModel(nullptr, model);
  model_->vis.global.offwidth = std::max(model_->vis.global.offwidth, settings.width);
  model_->vis.global.offheight = std::max(model_->vis.global.offheight, settings.height);
  if (settings.msaa_samples >= 0) model_->vis.quality.offsamples = settings.msaa_samples;
  if (settings.shadow_size > 0) model_->vis.quality.shadowsize = settings.shadow_size;

  // abstract scene and GPU-side context (the OSMesa context is current since its constructor)
  mjv_defaultScene(&scene_);
  mjv_defaultCamera(&camera_);
  mjv_defaultOption(&option_);
  mjr_defaultContext(&gl_);
  mjv_makeScene(model_, &scene_, kMaxGeom);
  scene_.flags[mjRND_SHADOW] = settings.shadows ? 1 : 0;
  scene_.flags[mjRND_REFLECTION] = settings.reflections ? 1 : 0;
  scene_.flags[mjRND_SKYBOX] = settings.skybox ? 1 : 0;
  mjr_makeContext(model_, &gl_, settings.height >= 600 ? mjFONTSCALE_150 : mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &gl_);
  if (gl_.currentBuffer != mjFB_OFFSCREEN) {
    mjr_freeContext(&gl_);
    mjv_freeScene(&scene_);
    mj_deleteModel(model_);
    throw RenderError("MuJoCo could not create an off-screen framebuffer on OSMesa (" +
                      context_.renderer() + ")");
  }

  camera_.type = mjCAMERA_FREE;
  bottom_up_ = std::make_unique<std::uint8_t[]>(3 * static_cast<std::size_t>(settings.width) *
                                                static_cast<std::size_t>(settings.height));
}

OffscreenRenderer::~OffscreenRenderer() {
  context_.makeCurrent();
  mjr_freeContext(&gl_);
  mjv_freeScene(&scene_);
  mj_deleteModel(model_);
}

void OffscreenRenderer::updateCamera(const mjData* data) {
  // follow the true CoM ground projection (subtree of the world body = whole model)
  const Vec2 target = {data->subtree_com[0], data->subtree_com[1]};
  const Vec2 previous = {camera_.lookat[0], camera_.lookat[1]};
  setCamera(followLookat(settings_.camera, settings_.fps, camera_initialized_ ? &previous : nullptr,
                         target));
}

void OffscreenRenderer::setCamera(const Vec2& lookat_xy) {
  const CameraSettings& c = settings_.camera;
  camera_.distance = c.distance;
  camera_.azimuth = c.azimuth_deg;
  camera_.elevation = c.elevation_deg;
  camera_.lookat[0] = lookat_xy[0];
  camera_.lookat[1] = lookat_xy[1];
  camera_.lookat[2] = c.mode == CameraSettings::Mode::kFixed
                          ? c.lookat[2]
                          : settings_.style.ground_height + c.lookat[2];
  camera_initialized_ = true;
}

void OffscreenRenderer::drawText(const FrameOverlay& overlay) {
  const mjrRect viewport = {0, 0, settings_.width, settings_.height};

  // time and DCM error, top-left
  if (settings_.text) {
    char values[128];
    if (overlay.dcm_error) {
      std::snprintf(values, sizeof(values), "%.3f s\n%.1f mm", overlay.time,
                    1000.0 * *overlay.dcm_error);
    } else {
      std::snprintf(values, sizeof(values), "%.3f s\n-", overlay.time);
    }
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, "time\nDCM error", values, &gl_);
  }

  // legend, top-right: one label per marker on its colour (dark text on light colours)
  if (settings_.legend) {
    const int line = gl_.charHeight + 4;
    const int width = 9 * gl_.charHeight;
    const int margin = gl_.charHeight / 3;
    int top = settings_.height - margin;
    for (const LegendEntry& e : legendEntries(settings_.style)) {
      const mjrRect box = {settings_.width - width - margin, top - line, width, line - 2};
      const float luminance = 0.3F * e.rgba[0] + 0.59F * e.rgba[1] + 0.11F * e.rgba[2];
      const float text = luminance > 0.4F ? 0.0F : 1.0F;
      mjr_label(box, mjFONT_NORMAL, e.label.c_str(), e.rgba[0], e.rgba[1], e.rgba[2], 1.0F, text,
                text, text, &gl_);
      top -= line;
    }
  }
}

void OffscreenRenderer::render(mjData* data, const FrameOverlay& overlay, std::uint8_t* rgb) {
  context_.makeCurrent();
  updateCamera(data);
  renderFrame(data, overlay, rgb);
}

void OffscreenRenderer::renderAt(mjData* data, const FrameOverlay& overlay, const Vec2& lookat_xy,
                                 std::uint8_t* rgb) {
  context_.makeCurrent();
  setCamera(lookat_xy);
  renderFrame(data, overlay, rgb);
}

void OffscreenRenderer::renderFrame(mjData* data, const FrameOverlay& overlay, std::uint8_t* rgb) {
  // robot scene, then the feet translucent so markers under the soles show
  mjv_updateScene(model_, data, &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  if (settings_.translucent_height > 0.0) {
    const double z_max = settings_.style.ground_height + settings_.translucent_height;
    for (int i = 0; i < scene_.ngeom; ++i) {
      mjvGeom& g = scene_.geoms[i];
      if (g.objtype != mjOBJ_GEOM || model_->geom_bodyid[g.objid] == 0 || g.pos[2] > z_max) {
        continue;
      }
      g.rgba[3] = std::min(g.rgba[3], settings_.foot_alpha);
      g.transparent = 1;
    }
  }
  addOverlayGeoms(overlay, settings_.style, &scene_);

  // render, text on top, read back
  const mjrRect viewport = {0, 0, settings_.width, settings_.height};
  mjr_render(viewport, &scene_, &gl_);
  main_camera_ = mjv_averageCamera(&scene_.camera[0], &scene_.camera[1]);
  drawInset(overlay);
  drawPlot(overlay);
  drawText(overlay);
  mjr_readPixels(bottom_up_.get(), nullptr, viewport, &gl_);

  // flip rows: OpenGL's origin is bottom-left, video frames start at the top
  const std::size_t row = 3 * static_cast<std::size_t>(settings_.width);
  for (int r = 0; r < settings_.height; ++r) {
    std::memcpy(rgb + row * static_cast<std::size_t>(r),
                bottom_up_.get() + row * static_cast<std::size_t>(settings_.height - 1 - r), row);
  }
}

}  // namespace ow::renders

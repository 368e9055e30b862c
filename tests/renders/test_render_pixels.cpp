// Pixels from the off-screen renderer: markers land where the camera model puts them, frames
// are not blank, a missing OSMesa gives a clear error.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "ow/renders/offscreen_renderer.hpp"
#include "ow/renders/render_error.hpp"
#include "render_test_util.hpp"

namespace ow::renders {
namespace {

constexpr int kWidth = 640;
constexpr int kHeight = 480;

struct Pixel {
  double x = 0;  // column from the left (px)
  double y = 0;  // row from the top (px)
};

/// Projects a world point with an OpenGL camera, written here from the pinhole/glFrustum model
/// (not with MuJoCo's code): eye frame from pos/forward/up, near-plane frustum with
/// left/right = center ± aspect·(top − bottom)/2 (mjvGLCamera's documented convention).
/// viewport is in OpenGL pixels (origin bottom-left) of a frame height px tall.
Pixel project(const mjvGLCamera& cam, const Vec3& p_W, const mjrRect& viewport, int height) {
  const int width = viewport.width;
  const double f[3] = {cam.forward[0], cam.forward[1], cam.forward[2]};
  const double u[3] = {cam.up[0], cam.up[1], cam.up[2]};
  const double r[3] = {f[1] * u[2] - f[2] * u[1], f[2] * u[0] - f[0] * u[2],
                       f[0] * u[1] - f[1] * u[0]};  // right = forward × up
  const double d[3] = {p_W[0] - cam.pos[0], p_W[1] - cam.pos[1], p_W[2] - cam.pos[2]};
  const double x_eye = r[0] * d[0] + r[1] * d[1] + r[2] * d[2];
  const double y_eye = u[0] * d[0] + u[1] * d[1] + u[2] * d[2];
  const double depth = f[0] * d[0] + f[1] * d[1] + f[2] * d[2];
  // on the near plane
  const double xn = cam.frustum_near * x_eye / depth;
  const double yn = cam.frustum_near * y_eye / depth;
  const double half_width =
      0.5 * static_cast<double>(width) / viewport.height * (cam.frustum_top - cam.frustum_bottom);
  const double left = cam.frustum_center - half_width;
  const double u_ndc = (xn - left) / (2.0 * half_width);                                    // 0..1
  const double v_ndc = (yn - cam.frustum_bottom) / (cam.frustum_top - cam.frustum_bottom);  // 0..1
  return {viewport.left + u_ndc * width, height - (viewport.bottom + v_ndc * viewport.height)};
}

Pixel project(const mjvGLCamera& cam, const Vec3& p_W, int width, int height) {
  return project(cam, p_W, mjrRect{0, 0, width, height}, height);
}

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;
  const std::uint8_t* at(int x, int y) const {
    return rgb.data() + 3 * (static_cast<std::size_t>(y) * width + x);
  }
};

/// Largest channel difference from rgba (0..1) at the pixel nearest to p.
int colourDistance(const Image& img, Pixel p, const Rgba& rgba) {
  const int x = static_cast<int>(std::floor(p.x));
  const int y = static_cast<int>(std::floor(p.y));
  if (x < 0 || y < 0 || x >= img.width || y >= img.height) return 255;
  int worst = 0;
  for (int c = 0; c < 3; ++c) {
    worst =
        std::max(worst, std::abs(img.at(x, y)[c] - static_cast<int>(std::lround(255 * rgba[c]))));
  }
  return worst;
}

/// Centre (px) and count of the pixels within tolerance of rgba, within ±window px of near.
struct Blob {
  Pixel centre;
  int count = 0;
};
Blob findColour(const Image& img, const Rgba& rgba, int tolerance, Pixel near, int window) {
  Blob blob;
  double sx = 0.0;
  double sy = 0.0;
  const int x0 = std::max(0, static_cast<int>(near.x) - window);
  const int x1 = std::min(img.width, static_cast<int>(near.x) + window);
  const int y0 = std::max(0, static_cast<int>(near.y) - window);
  const int y1 = std::min(img.height, static_cast<int>(near.y) + window);
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      if (colourDistance(img, {x + 0.5, y + 0.5}, rgba) > tolerance) continue;
      sx += x + 0.5;
      sy += y + 0.5;
      ++blob.count;
    }
  }
  if (blob.count > 0) blob.centre = {sx / blob.count, sy / blob.count};
  return blob;
}

RenderSettings fixedCameraSettings() {
  RenderSettings s;
  s.width = kWidth;
  s.height = kHeight;
  s.camera.mode = CameraSettings::Mode::kFixed;
  s.camera.lookat = {0.0, -0.3, 0.0};
  s.camera.distance = 2.0;
  s.camera.azimuth_deg = 120.0;
  s.camera.elevation_deg = -50.0;
  s.text = false;
  s.legend = false;
  return s;
}

// A marker at a known world point shows its exact colour at the pixel where an independent
// pinhole projection of that point lands, and only there.
TEST(RenderPixels, MarkerColourAtProjectedPixel) {
  auto model = test::loadXmlString(test::kFloorXml);
  ASSERT_TRUE(model);
  test::DataPtr data(mj_makeData(model.get()));
  mj_forward(model.get(), data.get());
  OffscreenRenderer renderer(model.get(), fixedCameraSettings());
  const OverlayStyle& style = renderer.settings().style;

  // three markers off the image centre (so aspect and frustum centre matter), none under the box
  FrameOverlay overlay;
  overlay.com_W = Vec3{0.45, -0.35, 0.9};  // drawn at its ground projection
  overlay.cop_W = Vec3{-0.4, 0.3, 0.0};
  overlay.dcm_true_W = Vec3{0.3, 0.45, 0.9};
  overlay.capture_point_W = Vec3{0.0, -0.3, 0.0};
  Image img{kWidth, kHeight, std::vector<std::uint8_t>(3 * kWidth * kHeight)};
  renderer.render(data.get(), overlay, img.rgb.data());
  test::dumpImage("markers", img.rgb.data(), kWidth, kHeight);
  const mjvGLCamera cam = renderer.glCamera();

  // exact marker colours: emissive pure channels saturate, so a pixel inside a disc is the
  // colour itself; 3/255 allows for the 8-bit rounding of blended multisample edges
  constexpr int kTolerance = 3;
  struct Probe {
    Vec3 point;
    Rgba rgba;
    const char* name;
  };
  const Probe probes[] = {{{0.45, -0.35, 0.0}, style.com, "CoM"},
                          {{-0.4, 0.3, 0.0}, style.cop, "CoP"},
                          {{0.3, 0.45, 0.0}, style.dcm_true, "true DCM"},
                          {{0.0, -0.3, 0.0}, style.capture_point, "capture point"}};
  for (const Probe& probe : probes) {
    const Pixel p = project(cam, probe.point, kWidth, kHeight);
    SCOPED_TRACE(std::string(probe.name) + " at pixel (" + std::to_string(p.x) + ", " +
                 std::to_string(p.y) + ")");
    ASSERT_GT(p.x, 20);
    ASSERT_LT(p.x, kWidth - 20);
    ASSERT_GT(p.y, 20);
    ASSERT_LT(p.y, kHeight - 20);
    // (±40 px: the largest disc is ~30 px across here; the inset's copy is farther away)
    const Blob blob = findColour(img, probe.rgba, kTolerance, p, 40);
    SCOPED_TRACE("colour found at (" + std::to_string(blob.centre.x) + ", " +
                 std::to_string(blob.centre.y) + "), " + std::to_string(blob.count) + " px");
    EXPECT_LE(colourDistance(img, p, probe.rgba), kTolerance);
    // the disc's pixels are centred on the projection. Horizontally within 1.5 px (measured
    // ≤ 1.3); vertically the disc's top face sits 3..11 mm above the projected ground point,
    // which at a 580 px focal length, 2 m and 50° elevation moves it up by up to ~3 px
    // (measured 2.3..4.2 px with the visible side wall); a marker drawn 2 cm off fails both
    EXPECT_GT(blob.count, 20);
    EXPECT_NEAR(blob.centre.x, p.x, 1.5);
    EXPECT_NEAR(blob.centre.y, p.y - 2.5, 2.5);
    // negative control: 15 cm beside the marker (discs are ≤ 4.5 cm) the colour is absent
    const Pixel beside =
        project(cam, {probe.point[0] + 0.15, probe.point[1], 0.0}, kWidth, kHeight);
    EXPECT_GT(colourDistance(img, beside, probe.rgba), 60);
  }

  // negative control: the same view without markers has none of their colours there
  Image empty{kWidth, kHeight, std::vector<std::uint8_t>(3 * kWidth * kHeight)};
  renderer.render(data.get(), FrameOverlay{}, empty.rgb.data());
  for (const Probe& probe : probes) {
    EXPECT_GT(colourDistance(empty, project(cam, probe.point, kWidth, kHeight), probe.rgba), 60)
        << probe.name;
  }
}

// The DCM inset draws the true DCM (red cross) at its centre, the estimate (blue square) and the
// LIPM point (magenta ring) at their offsets at inset_span (5 cm) across its height, each in its
// exact colour, whatever the 3-D view shows; none of them where the others are.
TEST(RenderPixels, DcmInsetMarkersAtTheirOffsets) {
  auto model = test::loadXmlString(test::kFloorXml);
  ASSERT_TRUE(model);
  test::DataPtr data(mj_makeData(model.get()));
  mj_forward(model.get(), data.get());
  OffscreenRenderer renderer(model.get(), fixedCameraSettings());
  const OverlayStyle& style = renderer.settings().style;

  // true DCM, an estimate 1 cm / 0.5 cm off, the LIPM point 1 cm behind: apart in a 5 cm inset
  const Vec2 truth{0.2, 0.1};
  const Vec2 estimate{0.21, 0.105};
  const Vec2 lipm{0.19, 0.1};
  FrameOverlay overlay;
  overlay.dcm_true_W = Vec3{truth[0], truth[1], 0.0};
  overlay.dcm_est_W = Vec3{estimate[0], estimate[1], 0.0};
  overlay.capture_point_W = Vec3{lipm[0], lipm[1], 0.0};
  Image img{kWidth, kHeight, std::vector<std::uint8_t>(3 * kWidth * kHeight)};
  renderer.render(data.get(), overlay, img.rgb.data());
  test::dumpImage("dcm-inset", img.rgb.data(), kWidth, kHeight);

  // insetPixel gives OpenGL pixels (y from the bottom); the image's rows run from the top
  auto pixel = [&](const Vec2& p, double dy_gl) {
    const Vec2 gl = renderer.insetPixel(truth, p);
    return Pixel{gl[0], kHeight - (gl[1] + dy_gl)};
  };
  const mjrRect inset = renderer.insetViewport();
  const double px_per_m = inset.height / renderer.settings().inset_span;
  EXPECT_NEAR(renderer.insetPixel(truth, estimate)[0] - renderer.insetPixel(truth, truth)[0],
              0.01 * px_per_m, 1e-9);
  constexpr int kExact = 1;  // 2-D rectangles: no lighting, no blending
  EXPECT_LE(colourDistance(img, pixel(truth, 0.0), style.dcm_true), kExact);
  EXPECT_LE(colourDistance(img, pixel(estimate, 0.0), style.dcm_est), kExact);
  // the ring's top edge: 18 px side, 3 px line at 480 px height (k = 1)
  EXPECT_LE(colourDistance(img, pixel(lipm, 7.5), style.capture_point), kExact);
  EXPECT_GT(colourDistance(img, pixel(lipm, 0.0), style.capture_point), 60) << "a ring, not a disc";
  // negative controls: no marker colour where another marker is
  EXPECT_GT(colourDistance(img, pixel(estimate, 0.0), style.dcm_true), 60);
  EXPECT_GT(colourDistance(img, pixel(truth, 0.0), style.dcm_est), 60);
}

double luminanceStdDev(const Image& img) {
  double sum = 0.0;
  double sum2 = 0.0;
  const std::size_t n = static_cast<std::size_t>(img.width) * img.height;
  for (std::size_t i = 0; i < n; ++i) {
    const double l = 0.3 * img.rgb[3 * i] + 0.59 * img.rgb[3 * i + 1] + 0.11 * img.rgb[3 * i + 2];
    sum += l;
    sum2 += l * l;
  }
  const double mean = sum / n;
  return std::sqrt(std::max(sum2 / n - mean * mean, 0.0));
}

// The humanoid frame is a picture: varied pixels, mostly not the clear colour, and the robot is
// visible (its pixels change when it is moved out of view).
TEST(RenderPixels, HumanoidFrameIsNotBlank) {
  auto model = test::loadHumanoid();
  ASSERT_TRUE(model);
  test::DataPtr data(mj_makeData(model.get()));
  mj_resetDataKeyframe(model.get(), data.get(), 0);
  mj_forward(model.get(), data.get());

  RenderSettings settings;
  settings.width = 320;
  settings.height = 240;
  OffscreenRenderer renderer(model.get(), settings);
  Image img{320, 240, std::vector<std::uint8_t>(3 * 320 * 240)};
  renderer.render(data.get(), FrameOverlay{}, img.rgb.data());

  // a uniform image has std dev 0; floor checker + robot + sky gives tens (measured ~50)
  EXPECT_GT(luminanceStdDev(img), 20.0);
  std::size_t background = 0;
  for (std::size_t i = 0; i < img.rgb.size(); i += 3) {
    if (img.rgb[i] == 0 && img.rgb[i + 1] == 0 && img.rgb[i + 2] == 0) ++background;
  }
  EXPECT_LT(background, img.rgb.size() / 3 / 2) << "more than half the frame is clear colour";

  // the robot is in the picture: moving it 20 m away (fixed camera) changes many pixels
  RenderSettings fixed = settings;
  fixed.camera.mode = CameraSettings::Mode::kFixed;
  fixed.camera.lookat = {data->subtree_com[0], data->subtree_com[1], 0.7};
  OffscreenRenderer fixed_renderer(model.get(), fixed);
  Image with{320, 240, std::vector<std::uint8_t>(3 * 320 * 240)};
  fixed_renderer.render(data.get(), FrameOverlay{}, with.rgb.data());
  data->qpos[0] += 20.0;
  mj_forward(model.get(), data.get());
  Image without{320, 240, std::vector<std::uint8_t>(3 * 320 * 240)};
  fixed_renderer.render(data.get(), FrameOverlay{}, without.rgb.data());
  std::size_t changed = 0;
  for (std::size_t i = 0; i < with.rgb.size(); i += 3) {
    if (std::abs(with.rgb[i] - without.rgb[i]) > 30) ++changed;
  }
  // the robot covers roughly a tenth of this view; 3 % is well clear of noise (0 if absent)
  EXPECT_GT(changed, with.rgb.size() / 3 / 33);
}

// With the library absent (simulated by the documented override), the error says what to install.
TEST(RenderPixels, MissingOsmesaGivesClearError) {
  auto model = test::loadXmlString(test::kFloorXml);
  ASSERT_TRUE(model);
  ::setenv(kOsMesaLibraryEnv, "/nonexistent/libOSMesa.so.8", 1);
  try {
    OffscreenRenderer renderer(model.get(), fixedCameraSettings());
    ::unsetenv(kOsMesaLibraryEnv);
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    ::unsetenv(kOsMesaLibraryEnv);
    const std::string what = e.what();
    EXPECT_NE(what.find("OSMesa"), std::string::npos) << what;
    EXPECT_NE(what.find("libosmesa6"), std::string::npos) << what;
    EXPECT_NE(what.find("/nonexistent/libOSMesa.so.8"), std::string::npos) << what;
  }
  // and rendering works again without the override
  EXPECT_NO_THROW(OffscreenRenderer(model.get(), fixedCameraSettings()));
}

}  // namespace
}  // namespace ow::renders

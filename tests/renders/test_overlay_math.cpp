// Frame selection, covariance ellipses and the overlay geom list: the parts without pixels.
#include <gtest/gtest.h>

#include <memory>

#include <cmath>
#include <numbers>
#include <vector>

#include "ow/renders/overlay.hpp"
#include "ow/renders/video.hpp"
#include "render_test_util.hpp"

namespace ow::renders {
namespace {

// the DCM plot's axes: 11 ticks over 3 s step by 0.3 s (one decimal; "%.0f" had printed
// 0 0 1 1 1 1 2 …), over 30 s by 3 s, over 0.05 s by 0.005 s (capped at 3 decimals)
TEST(PlotTicks, LabelsHaveTheDecimalsTheirStepNeeds) {
  EXPECT_EQ(ow::renders::tickLabelFormat(3.0, 11), "%.1f");
  EXPECT_EQ(ow::renders::tickLabelFormat(30.0, 11), "%.0f");
  EXPECT_EQ(ow::renders::tickLabelFormat(10.0, 11), "%.0f");
  EXPECT_EQ(ow::renders::tickLabelFormat(0.05, 11), "%.3f");
  EXPECT_EQ(ow::renders::tickLabelFormat(28.0, 3), "%.0f");
  EXPECT_EQ(ow::renders::tickLabelFormat(1.0, 1), "%.0f");
}

TEST(FrameSelection, FrameCountIsRoundedDurationTimesFps) {
  EXPECT_EQ(videoFrameCount(10.0, 30.0), 300);
  EXPECT_EQ(videoFrameCount(1.0, 30.0), 30);
  EXPECT_EQ(videoFrameCount(0.5, 24.0), 12);
  // a run logged up to its last step before 10 s still gives 300 frames
  EXPECT_EQ(videoFrameCount(9.999, 30.0), 300);
  EXPECT_EQ(videoFrameCount(1.01, 30.0), 30);  // 30.3 rounds down
  EXPECT_EQ(videoFrameCount(1.02, 30.0), 31);  // 30.6 rounds up
  EXPECT_EQ(videoFrameCount(0.0, 30.0), 0);
  EXPECT_EQ(videoFrameCount(1.0, 0.0), 0);
  EXPECT_EQ(videoFrameCount(std::nan(""), 30.0), 0);
}

TEST(FrameSelection, NearestSampleAtPhysicsRate) {
  // 1 kHz samples over 1 s
  std::vector<double> times;
  for (int i = 0; i <= 1000; ++i) times.push_back(i * 1e-3);
  EXPECT_EQ(nearestSample(times, 0.0), 0U);
  EXPECT_EQ(nearestSample(times, -1.0), 0U);
  EXPECT_EQ(nearestSample(times, 2.0), 1000U);
  EXPECT_EQ(nearestSample(times, 1.0 / 30.0), 33U);  // 33.33 ms
  EXPECT_EQ(nearestSample(times, 2.0 / 30.0), 67U);  // 66.67 ms
  EXPECT_EQ(nearestSample(times, 0.0104), 10U);
  EXPECT_EQ(nearestSample(times, 0.0106), 11U);
  // uneven samples, tie goes to the earlier one
  // (binary-exact values, so the tie is a real tie)
  const std::vector<double> uneven = {0.0, 0.25, 0.75};
  EXPECT_EQ(nearestSample(uneven, 0.5), 1U);
  EXPECT_EQ(nearestSample(uneven, 0.51), 2U);
}

TEST(CovarianceEllipse, AxesAndAngleOfRotatedCovariance) {
  // covariance R diag(σ1², σ2²) Rᵀ with σ1 = 3 cm, σ2 = 1 cm, major axis at 30°
  const double s1 = 0.03;
  const double s2 = 0.01;
  const double a = std::numbers::pi / 6.0;
  const double c = std::cos(a);
  const double s = std::sin(a);
  const std::array<double, 4> cov = {c * c * s1 * s1 + s * s * s2 * s2, c * s * (s1 * s1 - s2 * s2),
                                     c * s * (s1 * s1 - s2 * s2),
                                     s * s * s1 * s1 + c * c * s2 * s2};
  const Ellipse2 e = covarianceEllipse(cov, 2.0);
  // round-off of a 2x2 closed form on cm-sized numbers: far below 1e-12 m
  EXPECT_NEAR(e.major, 2.0 * s1, 1e-12);
  EXPECT_NEAR(e.minor, 2.0 * s2, 1e-12);
  EXPECT_NEAR(e.angle, a, 1e-12);
}

TEST(CovarianceEllipse, DegenerateAndSlightlyIndefinite) {
  // isotropic: both axes equal (angle arbitrary)
  const Ellipse2 iso = covarianceEllipse({4e-4, 0, 0, 4e-4}, 1.0);
  EXPECT_NEAR(iso.major, 0.02, 1e-12);
  EXPECT_NEAR(iso.minor, 0.02, 1e-12);
  // a round-off negative eigenvalue is clamped to a zero axis, not NaN
  const Ellipse2 flat = covarianceEllipse({1e-4, 0, 0, -1e-18}, 2.0);
  EXPECT_NEAR(flat.major, 0.02, 1e-12);
  EXPECT_EQ(flat.minor, 0.0);
  EXPECT_NEAR(flat.angle, 0.0, 1e-12);
}

/// A scene of the floor model holding up to `max_geom` geoms, freed with it.
struct Scene {
  explicit Scene(int max_geom) : model(test::loadXmlString(test::kFloorXml)) {
    mjv_defaultScene(&scn);
    if (model) mjv_makeScene(model.get(), &scn, max_geom);
  }
  ~Scene() { mjv_freeScene(&scn); }
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;
  decltype(test::loadXmlString(test::kFloorXml)) model;
  mjvScene scn;
};

FrameOverlay fullOverlay() {
  FrameOverlay o;
  o.com_W = Vec3{0.0, 0.0, 0.9};
  o.dcm_true_W = Vec3{0.1, 0.0, 0.9};
  o.dcm_est_W = Vec3{0.12, 0.01, 0.9};
  o.dcm_est_cov_xy = std::array<double, 4>{1e-4, 0, 0, 1e-4};
  o.capture_point_W = Vec3{0.11, 0.0, 0.0};
  o.cop_W = Vec3{0.02, 0.0, 0.0};
  o.support_polygon_W = {{-0.1, -0.2}, {0.15, -0.2}, {0.15, 0.2}, {-0.1, 0.2}};
  o.push.active = true;
  o.push.point_W = {-0.15, 0.0, 1.1};
  o.push.force_W = {200.0, 0.0, 0.0};
  return o;
}

TEST(OverlayGeoms, OneGeomPerItemAtGroundProjection) {
  Scene scene(100);
  ASSERT_TRUE(scene.model);
  mjvScene& scn = scene.scn;
  const OverlayStyle style;
  const int added = addOverlayGeoms(fullOverlay(), style, &scn);
  // 4 polygon edges + ellipse + 5 discs + arrow
  EXPECT_EQ(added, 11);
  EXPECT_EQ(scn.ngeom, 11);

  // the CoM disc (first cylinder) lies on the ground under the CoM, not at CoM height
  int cylinders = 0;
  for (int i = 0; i < scn.ngeom; ++i) {
    const mjvGeom& g = scn.geoms[i];
    if (g.type != mjGEOM_CYLINDER) continue;
    EXPECT_LT(g.pos[2], 0.02F) << "disc " << cylinders << " must be on the ground";
    EXPECT_EQ(g.specular, 0.0F);
    if (cylinders++ == 0) {
      EXPECT_FLOAT_EQ(g.pos[0], 0.0F);
      EXPECT_FLOAT_EQ(g.size[0], static_cast<float>(style.marker_radius));
      EXPECT_LT(g.size[2], 0.002F) << "a disc, not a column";
      EXPECT_FLOAT_EQ(g.rgba[0], style.com[0]);
      EXPECT_FLOAT_EQ(g.rgba[2], style.com[2]);
    }
  }
  EXPECT_EQ(cylinders, 5);

  // the arrow's head touches the push point: tail + length·z_axis = head
  const mjvGeom& arrow = scn.geoms[scn.ngeom - 1];
  ASSERT_EQ(arrow.type, mjGEOM_ARROW);
  const float length = arrow.size[2];
  EXPECT_NEAR(arrow.pos[0] + length * arrow.mat[2], -0.15F, 1e-5F);  // float geoms: 1e-5 m
  EXPECT_NEAR(arrow.pos[2] + length * arrow.mat[8], 1.1F, 1e-5F);
  EXPECT_NEAR(length, style.push_scale * 200.0, 1e-5);
}

TEST(OverlayGeoms, StopsAtMaxGeomAndSkipsAbsentItems) {
  Scene scene(5);
  ASSERT_TRUE(scene.model);
  mjvScene& scn = scene.scn;
  EXPECT_EQ(addOverlayGeoms(fullOverlay(), OverlayStyle{}, &scn), 5);
  EXPECT_EQ(scn.ngeom, 5);
  scn.ngeom = 0;
  // no push, no points: nothing
  EXPECT_EQ(addOverlayGeoms(FrameOverlay{}, OverlayStyle{}, &scn), 0);
}

TEST(OverlayGeoms, PlannedFootstepsAreSoleOutlinesOnTheGround) {
  Scene scene(100);
  ASSERT_TRUE(scene.model);
  mjvScene& scn = scene.scn;
  Footprint stance;  // where a foot stood: the foot itself shows it, no outline
  stance.kind = "stance";
  stance.half_length = 0.1;
  stance.half_width = 0.05;
  Footprint step = stance;
  step.kind = "walk";
  step.plan = {1.0, 2.0};
  step.plan_yaw = 0.5 * 3.14159265358979323846;  // turned 90°: the length along y
  FrameOverlay o;
  o.footsteps =
      std::make_shared<const std::vector<Footprint>>(std::vector<Footprint>{stance, step});
  const OverlayStyle style;
  ASSERT_EQ(addOverlayGeoms(o, style, &scn), 4);  // one capsule per edge of the one planned sole
  // the capsules' midpoints: the edge centres of a 0.1 x 0.2 (x, y) rectangle around (1, 2)
  std::vector<std::pair<float, float>> mids;
  for (int i = 0; i < scn.ngeom; ++i) {
    EXPECT_EQ(scn.geoms[i].type, mjGEOM_CAPSULE);
    EXPECT_LT(scn.geoms[i].pos[2], 0.01F);
    EXPECT_FLOAT_EQ(scn.geoms[i].rgba[0], style.footstep[0]);
    mids.emplace_back(scn.geoms[i].pos[0], scn.geoms[i].pos[1]);
  }
  const std::vector<std::pair<float, float>> want = {
      {0.95F, 2.0F}, {1.0F, 1.9F}, {1.05F, 2.0F}, {1.0F, 2.1F}};
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(mids[k].first, want[k].first, 1e-5F) << k;
    EXPECT_NEAR(mids[k].second, want[k].second, 1e-5F) << k;
  }
}

}  // namespace
}  // namespace ow::renders

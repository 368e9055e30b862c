// Push recovery by stepping (step_recovery.hpp) against hand arithmetic: the soles and their
// support polygon, the trigger, the swing side, the touchdown ICP and its capture region, and the
// recovery reference's DCM and CoM checked against the LIPM equations by finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ow/scenarios/step_recovery.hpp"

namespace {

using Eigen::Vector2d;
using ow::walking::FootPose;
using ow::walking::RecoveryStep;
using ow::walking::RecoveryWalk;
using ow::walking::Side;
using ow::walking::SoleHalfSize;
using ow::walking::Stance;
using ow::walking::SteppingSpec;

// 0.22 × 0.10 m soles centred 0.2 m apart, toes along +x
const std::array<SoleHalfSize, 2> kSoles{SoleHalfSize(0.11, 0.05), SoleHalfSize(0.11, 0.05)};
constexpr double kOmega = 3.0;

Stance sideBySide() {
  Stance s;
  s.left = FootPose{Vector2d(0.0, 0.1), 0.0};
  s.right = FootPose{Vector2d(0.0, -0.1), 0.0};
  return s;
}

TEST(StepRecovery, SoleCornersTurnWithTheFoot) {
  const std::vector<Vector2d> c =
      ow::walking::soleCorners(FootPose{Vector2d(1.0, 2.0), M_PI / 2}, SoleHalfSize(0.2, 0.1));
  // heading +y: the toe is at y = 2.2, the foot's left (−x in W) at x = 0.9; CCW from the
  // heel's right corner
  ASSERT_EQ(c.size(), 4u);
  EXPECT_NEAR(c[0].x(), 1.1, 1e-15);
  EXPECT_NEAR(c[0].y(), 1.8, 1e-15);
  EXPECT_NEAR(c[1].x(), 1.1, 1e-15);
  EXPECT_NEAR(c[1].y(), 2.2, 1e-15);
  EXPECT_NEAR(c[2].x(), 0.9, 1e-15);
  EXPECT_NEAR(c[2].y(), 2.2, 1e-15);
}

TEST(StepRecovery, SupportPolygonIsTheRectangleAroundBothSoles) {
  const ow::lipm::ConvexPolygon p = ow::walking::supportPolygon(sideBySide(), kSoles);
  EXPECT_EQ(p.vertices().size(), 4u);  // the inner corners are interior or collinear
  EXPECT_NEAR(p.margin(Vector2d(0.0, 0.0)), 0.11, 1e-12);   // to the toe and heel edges
  EXPECT_NEAR(p.margin(Vector2d(0.0, 0.14)), 0.01, 1e-12);  // 1 cm inside the left edge
  EXPECT_NEAR(p.margin(Vector2d(0.13, 0.0)), -0.02, 1e-12);
}

TEST(StepRecovery, NeedsStepOnlyBeyondTheMargin) {
  const ow::lipm::ConvexPolygon p = ow::walking::supportPolygon(sideBySide(), kSoles);
  SteppingSpec spec;
  spec.trigger_margin = 0.01;
  EXPECT_FALSE(ow::walking::needsStep(p, Vector2d(0.115, 0.0), spec));  // 5 mm out
  EXPECT_TRUE(ow::walking::needsStep(p, Vector2d(0.125, 0.0), spec));   // 15 mm out
  EXPECT_FALSE(ow::walking::needsStep(p, Vector2d(NAN, 0.0), spec));
}

TEST(StepRecovery, NearestPointOfAPolygon) {
  const std::vector<Vector2d> square{Vector2d(0, 0), Vector2d(1, 0), Vector2d(1, 1),
                                     Vector2d(0, 1)};
  const Vector2d inside(0.3, 0.4);
  EXPECT_EQ(ow::walking::nearestPoint(square, inside), inside);
  EXPECT_NEAR((ow::walking::nearestPoint(square, Vector2d(2.0, 0.5)) - Vector2d(1.0, 0.5)).norm(),
              0.0, 1e-15);
  EXPECT_NEAR((ow::walking::nearestPoint(square, Vector2d(-1.0, -2.0)) - Vector2d(0, 0)).norm(),
              0.0, 1e-15);
  EXPECT_EQ(ow::walking::nearestPoint({}, inside), inside);
}

TEST(StepRecovery, SwingsTheFootOnTheSideTheIcpLeftToward) {
  SteppingSpec spec;
  const Stance s = sideBySide();
  const RecoveryStep left =
      ow::walking::chooseRecoveryStep(s, kSoles, Vector2d(0.0, 0.17), kOmega, {300, 300}, spec);
  EXPECT_EQ(left.footstep.foot, Side::kLeft);
  const RecoveryStep right =
      ow::walking::chooseRecoveryStep(s, kSoles, Vector2d(0.02, -0.17), kOmega, {300, 300}, spec);
  EXPECT_EQ(right.footstep.foot, Side::kRight);
  // straight ahead: the foot carrying less
  const RecoveryStep ahead =
      ow::walking::chooseRecoveryStep(s, kSoles, Vector2d(0.15, 0.0), kOmega, {400, 200}, spec);
  EXPECT_EQ(ahead.footstep.foot, Side::kRight);
}

TEST(StepRecovery, LandsOnTheTouchdownIcpWithTheCopHeldAtTheSoleEdge) {
  // ICP 2 cm ahead of the toes, 1 cm left of the mid-feet line (within a tenth of its offset:
  // ahead), so the right foot (less weight) swings. The CoP held at the left sole's point
  // nearest to the ICP, cop_margin inside:
  //   c = (0.11 − 0.015, 0.1 − 0.05 + 0.015) = (0.095, 0.065),
  //   ξ_T = c + (ξ − c) e^{ωT}, T = 0.02 + 0.5 s, ωT = 1.56, e^{1.56} = 4.758821244...
  //       = (0.095 + 0.035 e, 0.065 − 0.055 e) = (0.2616, −0.1967)
  SteppingSpec spec;
  const Vector2d icp(0.13, 0.01);
  const RecoveryStep r =
      ow::walking::chooseRecoveryStep(sideBySide(), kSoles, icp, kOmega, {400, 200}, spec);
  const double e = std::exp(1.56);
  const Vector2d c(0.095, 0.065);
  const Vector2d expected = c + (icp - c) * e;
  EXPECT_NEAR((r.cop - c).norm(), 0.0, 1e-15);
  EXPECT_NEAR((r.icp_at_touchdown - expected).norm(), 0.0, 1e-12);
  // 0.297 from the left foot's line and 0.396 from its centre: within reach
  EXPECT_FALSE(r.region.empty());
  EXPECT_TRUE(r.in_region);
  EXPECT_NEAR((r.footstep.position - expected).norm(), 0.0, 1e-6);
  EXPECT_EQ(r.footstep.foot, Side::kRight);
  EXPECT_DOUBLE_EQ(r.footstep.step_time, spec.swing_time);
  EXPECT_DOUBLE_EQ(r.footstep.double_support_time, spec.weight_shift_time);
}

TEST(StepRecovery, OutOfReachLandsAtTheNearestReachablePoint) {
  SteppingSpec spec;
  spec.reach = 0.3;
  const Vector2d icp(0.14, 0.0);
  const RecoveryStep r =
      ow::walking::chooseRecoveryStep(sideBySide(), kSoles, icp, kOmega, {400, 200}, spec);
  EXPECT_TRUE(r.region.empty());
  EXPECT_FALSE(r.in_region);
  // on the reach polygon (inscribed in the 0.3 m circle about the left sole centre)
  const double d = (r.footstep.position - Vector2d(0.0, 0.1)).norm();
  EXPECT_LE(d, 0.3 + 1e-9);
  EXPECT_GT(d, 0.3 * std::cos(M_PI / 32) - 1e-9);  // the inscribed 32-gon's sides
}

// the reference: ξ̇ = ω (ξ − c) until touchdown, the CoM obeys ẋ = −ω (x − ξ), continuous at the
// touchdown, then ξ → the mid-feet point; the feet swing between lift-off and touchdown
TEST(StepRecovery, ReferenceFollowsTheLipm) {
  ow::walking::Footstep step;
  step.foot = Side::kRight;
  step.position = Vector2d(0.3, -0.2);
  step.double_support_time = 0.02;
  step.step_time = 0.5;
  const Vector2d icp(0.14, 0.0), cop(0.095, 0.065);
  const Eigen::Vector3d com(0.02, 0.0, 0.87);
  const RecoveryWalk walk(sideBySide(), step, icp, com, cop, kOmega, 0.8, 1.0);
  EXPECT_DOUBLE_EQ(walk.landingTime(), 1.52);
  ow::sim::WalkReference a, b;
  const double h = 1e-6;
  for (const double t : {1.0, 1.01, 1.3, 1.519, 1.6, 2.5}) {
    walk.sample(t, a);
    walk.sample(t + h, b);
    const Eigen::Vector2d xi_dot_fd = (b.dcm - a.dcm).head<2>() / h;
    const Eigen::Vector2d x_dot_fd = (b.com - a.com).head<2>() / h;
    EXPECT_NEAR((xi_dot_fd - a.dcm_velocity.head<2>()).norm(), 0.0, 1e-4) << t;
    EXPECT_NEAR((x_dot_fd + kOmega * (a.com - a.dcm).head<2>()).norm(), 0.0, 1e-4) << t;
    if (t < 1.52) {
      EXPECT_NEAR((a.dcm_velocity.head<2>() - kOmega * (a.dcm.head<2>() - cop)).norm(), 0.0, 1e-12);
    }
  }
  walk.sample(1.0, a);
  EXPECT_NEAR((a.dcm.head<2>() - icp).norm(), 0.0, 1e-15);
  EXPECT_NEAR((a.com.head<2>() - com.head<2>()).norm(), 0.0, 1e-15);
  // continuous at the touchdown
  walk.sample(1.52 - 1e-9, a);
  walk.sample(1.52 + 1e-9, b);
  EXPECT_NEAR((a.dcm - b.dcm).norm(), 0.0, 1e-6);
  EXPECT_NEAR((a.com - b.com).norm(), 0.0, 1e-6);
  // long after: at rest over the mid-feet point (0.15, −0.05)
  walk.sample(20.0, a);
  EXPECT_NEAR((a.dcm.head<2>() - Vector2d(0.15, -0.05)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((a.com.head<2>() - Vector2d(0.15, -0.05)).norm(), 0.0, 1e-9);
  // the feet
  walk.sample(1.01, a);
  EXPECT_FALSE(a.feet[1].swinging);
  EXPECT_EQ(a.feet[1].land_position, Vector2d(0.0, -0.1));
  walk.sample(1.27, a);
  EXPECT_TRUE(a.feet[1].swinging);
  EXPECT_FALSE(a.feet[0].swinging);
  EXPECT_NEAR(a.feet[1].progress, 0.5, 1e-12);
  EXPECT_EQ(a.feet[1].lift_position, Vector2d(0.0, -0.1));
  EXPECT_EQ(a.feet[1].land_position, Vector2d(0.3, -0.2));
  EXPECT_EQ(a.steps_landed, 0);
  walk.sample(1.6, a);
  EXPECT_FALSE(a.feet[1].swinging);
  EXPECT_EQ(a.feet[1].land_position, Vector2d(0.3, -0.2));
  EXPECT_EQ(a.steps_landed, 1);
}

}  // namespace

// One-step capture region (L13, L14) against hand arithmetic, its t = 0 and empty limits, its
// invariance under moving and turning the whole scene, and a brute-force membership test and
// time-varying CoP histories over random scenes.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "ow/scenarios/capture_region.hpp"

namespace {

using Eigen::Vector2d;
using ow::lipm::CaptureRegion;
using ow::lipm::CaptureRegionStatus;
using ow::lipm::ConvexPolygon;
using ow::lipm::StepReach;
using ow::lipm::SwingSide;

// projected corners: hand numbers are written to 16 digits and the code rounds a few operations
// on coordinates of order 1 (ulp 2e-16), so 1e-12 m is rounding; a mistake is mm
constexpr double kTol = 1e-12;
// clipped vertices: Boost 1.74 places them on a grid of 1e-7 of the inputs' extent (3 m in the
// diamond case: 3e-7 m, measured 2e-7), so 1e-6 m (and 1e-6 m² for areas: perimeter × that)
constexpr double kClipTol = 1e-6;

// the hand case: unit square, ξ = (0.6, 0.5), ω = 3 1/s, t = 0.2 s, so ωt = 0.6 and
//   e^{0.6} = 1.8221188003905089,  k = e^{0.6} − 1 = 0.8221188003905089
// (L13) ξ_c = c + (ξ − c) e^{ωt} = ξ + k (ξ − c):
//   c = (0, 0): (0.6 + 0.6k, 0.5 + 0.5k) = (1.0932712802343052, 0.9110594001952544)
//   c = (1, 0): (0.6 − 0.4k, 0.5 + 0.5k) = (0.2711524798437964, 0.9110594001952544)
//   c = (1, 1): (0.6 − 0.4k, 0.5 − 0.5k) = (0.2711524798437964, 0.0889405998047456)
//   c = (0, 1): (0.6 + 0.6k, 0.5 − 0.5k) = (1.0932712802343052, 0.0889405998047456)
// a square of side k, the support turned by π about ξ and scaled by k
const ConvexPolygon kUnitSquare = ConvexPolygon::rectangle(0.0, 1.0, 0.0, 1.0);
const Vector2d kIcp(0.6, 0.5);
constexpr double kOmega = 3.0;
constexpr double kSwingTime = 0.2;
constexpr double kXLo = 0.2711524798437964, kXHi = 1.0932712802343052;
constexpr double kYLo = 0.0889405998047456, kYHi = 0.9110594001952544;
constexpr double kSide = 0.8221188003905089;

// a reach square (4 sides) of r = 1.5 about the origin, heading +x: the diamond |x| + |y| ≤ 1.5,
// vertices at angles 0, π/2, π, 3π/2; left swing, w = 0: y ≥ 0
StepReach diamondReach() {
  StepReach reach;
  reach.stance_centre = Vector2d::Zero();
  reach.stance_yaw = 0.0;
  reach.max_distance = 1.5;
  reach.swing_side = SwingSide::kLeft;
  reach.min_width = 0.0;
  reach.polygon_sides = 4;
  return reach;
}

// a reach so large (r = 2, 32 sides, about (0.5, 0.3)) that only the side line cuts: left swing,
// w = 0.2, so the line is y = 0.3 + 0.2 = 0.5; the farthest projected corner is 0.85 m from the
// centre, inside the 32-gon's inner radius 2 cos(π/32) = 1.99
StepReach sideOnlyReach() {
  StepReach reach;
  reach.stance_centre = Vector2d(0.5, 0.3);
  reach.max_distance = 2.0;
  reach.swing_side = SwingSide::kLeft;
  reach.min_width = 0.2;
  return reach;
}

bool near(const Vector2d& a, const Vector2d& b, double tol) {
  return (a - b).norm() <= tol;
}

// true if `vertices` holds exactly the points of `expected`, each once, in CCW order from any start
::testing::AssertionResult sameCcwVertices(const std::vector<Vector2d>& vertices,
                                           const std::vector<Vector2d>& expected, double tol) {
  const std::size_t n = expected.size();
  if (vertices.size() != n) {
    return ::testing::AssertionFailure()
           << "expected " << n << " vertices, got " << vertices.size();
  }
  if (n == 0) return ::testing::AssertionSuccess();
  for (std::size_t start = 0; start < n; ++start) {
    bool all = true;
    for (std::size_t i = 0; i < n && all; ++i) {
      all = near(vertices[(start + i) % n], expected[i], tol);
    }
    if (all) return ::testing::AssertionSuccess();
  }
  auto failure = ::testing::AssertionFailure() << "vertices differ; got";
  for (const Vector2d& v : vertices) failure << " (" << v.x() << ", " << v.y() << ")";
  return failure;
}

TEST(OneStepCaptureRegion, ProjectedCornersAreTheHandComputedOnes) {
  const std::vector<Vector2d> p =
      ow::lipm::projectSupportPolygon(kUnitSquare, kIcp, kOmega, kSwingTime);
  ASSERT_EQ(p.size(), 4u);
  // in the support's order: (0,0), (1,0), (1,1), (0,1)
  EXPECT_TRUE(near(p[0], Vector2d(kXHi, kYHi), kTol)) << p[0].transpose();
  EXPECT_TRUE(near(p[1], Vector2d(kXLo, kYHi), kTol)) << p[1].transpose();
  EXPECT_TRUE(near(p[2], Vector2d(kXLo, kYLo), kTol)) << p[2].transpose();
  EXPECT_TRUE(near(p[3], Vector2d(kXHi, kYLo), kTol)) << p[3].transpose();
  // still counter-clockwise: the polygon accepts it
  EXPECT_NO_THROW(ConvexPolygon{p});
}

// only the side line y ≥ 0.5 cuts the projected square: the region is
// [0.27115, 1.09327] × [0.5, 0.91106], area k (0.9110594001952544 − 0.5) = 0.33793966...
TEST(OneStepCaptureRegion, TheSideLineCutsTheProjectionWhereTheHandSays) {
  const CaptureRegion r =
      ow::lipm::oneStepCaptureRegion(kUnitSquare, kIcp, kOmega, kSwingTime, sideOnlyReach());
  EXPECT_EQ(r.status, CaptureRegionStatus::kNonEmpty);
  EXPECT_FALSE(r.empty());
  EXPECT_TRUE(
      sameCcwVertices(r.region, {{kXLo, 0.5}, {kXHi, 0.5}, {kXHi, kYHi}, {kXLo, kYHi}}, kClipTol));
  EXPECT_NEAR(r.area, kSide * (kYHi - 0.5), kClipTol);
}

// the diamond's edge x + y = 1.5 cuts the top-right corner (1.09327 + 0.91106 > 1.5):
//   on y = kYHi at x = 1.5 − 0.9110594001952544 = 0.5889405998047456
//   on x = kXHi at y = 1.5 − 1.0932712802343052 = 0.4067287197656948
// the cut-off triangle has legs 1.0932712802343052 − 0.5889405998047456 = 0.5043306804295596,
// area k² − ½ · 0.5043306804295596² = 0.6758793219555294 − 0.1271747176112714 = 0.548704604344258;
// the other edges and y ≥ 0 do not reach the square (x − y ≤ 1.01, y ≥ 0.089)
TEST(OneStepCaptureRegion, TheReachPolygonCutsTheProjectionWhereTheHandSays) {
  const CaptureRegion r =
      ow::lipm::oneStepCaptureRegion(kUnitSquare, kIcp, kOmega, kSwingTime, diamondReach());
  EXPECT_EQ(r.status, CaptureRegionStatus::kNonEmpty);
  EXPECT_TRUE(sameCcwVertices(r.region,
                              {{kXLo, kYLo},
                               {kXHi, kYLo},
                               {kXHi, 0.4067287197656948},
                               {0.5889405998047456, kYHi},
                               {kXLo, kYHi}},
                              kClipTol));
  EXPECT_NEAR(r.area, 0.548704604344258, kClipTol);
  // the reachable polygon is the diamond's upper half, a triangle
  EXPECT_TRUE(sameCcwVertices(r.reachable, {{1.5, 0.0}, {0.0, 1.5}, {-1.5, 0.0}}, kClipTol));
}

// t = 0: every corner lands on ξ (the step happens now, the ICP has no time to move), so the
// region is the single point ξ when ξ is reachable on the swing side
TEST(OneStepCaptureRegion, AtZeroSwingTimeTheRegionIsTheIcpItself) {
  const Vector2d inside(0.3, 0.7);  // in the unit square, in the diamond, y ≥ 0
  ASSERT_TRUE(kUnitSquare.contains(inside));
  const CaptureRegion r =
      ow::lipm::oneStepCaptureRegion(kUnitSquare, inside, kOmega, 0.0, diamondReach());
  for (const Vector2d& p : r.projected) EXPECT_EQ(p, inside);  // k = expm1(0) = 0 exactly
  EXPECT_EQ(r.status, CaptureRegionStatus::kNonEmpty);
  ASSERT_EQ(r.region.size(), 1u);
  EXPECT_TRUE(near(r.region[0], inside, kTol));
  EXPECT_EQ(r.area, 0.0);
  // the same ICP beyond the diamond: nothing
  const CaptureRegion far =
      ow::lipm::oneStepCaptureRegion(kUnitSquare, Vector2d(1.2, 0.7), kOmega, 0.0, diamondReach());
  EXPECT_EQ(far.status, CaptureRegionStatus::kOutOfReach);
  EXPECT_TRUE(far.region.empty());
}

// an ICP inside the support: the projection is the support turned by π about ξ and scaled by
// e^{ωt} − 1, so it contains ξ at every t, and the region does when ξ is reachable
TEST(OneStepCaptureRegion, AnIcpInsideTheSupportStaysInsideItsProjection) {
  const Vector2d icp(0.3, 0.7);
  for (double t : {0.0, 1e-3, 0.05, 0.2, 0.5}) {
    const CaptureRegion r =
        ow::lipm::oneStepCaptureRegion(kUnitSquare, icp, kOmega, t, diamondReach());
    ASSERT_FALSE(r.empty()) << t;
    if (t > 0.0) {
      EXPECT_TRUE(ConvexPolygon(r.projected).contains(icp, kTol)) << t;
      EXPECT_TRUE(ConvexPolygon(r.region).contains(icp, kClipTol)) << t;
    }
  }
}

// ξ 3 m ahead: the projection 3 + k (3 − [0, 1]) = [4.64, 5.47] × [0.09, 0.91] is beyond 1.5 m
TEST(OneStepCaptureRegion, AFarIcpIsOutOfReach) {
  const CaptureRegion r = ow::lipm::oneStepCaptureRegion(kUnitSquare, Vector2d(3.0, 0.5), kOmega,
                                                         kSwingTime, diamondReach());
  EXPECT_EQ(r.status, CaptureRegionStatus::kOutOfReach);
  EXPECT_TRUE(r.empty());
  EXPECT_TRUE(r.region.empty());
  EXPECT_EQ(r.area, 0.0);
  EXPECT_EQ(r.projected.size(), 4u);  // still reported
  EXPECT_EQ(r.reachable.size(), 3u);  // still reported
  EXPECT_EQ(std::string(ow::lipm::statusName(r.status)), "out_of_reach");
}

// ξ to the right of a stance foot whose left foot swings: the projection is within reach but
// only where the legs would cross
TEST(OneStepCaptureRegion, AnIcpOnTheStanceSideIsTheWrongSide) {
  const ConvexPolygon foot = ConvexPolygon::rectangle(-0.1, 0.12, -0.05, 0.05);
  StepReach reach;  // stance at the origin, heading +x, r = 0.5
  reach.swing_side = SwingSide::kLeft;
  reach.min_width = 0.1;
  // ξ 8 cm right of the foot centre, 0.3 s to go (k = e^{0.99} − 1 = 1.69): the projection is
  // [−0.20, 0.17] × [−0.30, −0.13], within 0.36 m of the stance centre but right of it
  const CaptureRegion r =
      ow::lipm::oneStepCaptureRegion(foot, Vector2d(0.0, -0.08), 3.3, 0.3, reach);
  EXPECT_EQ(r.status, CaptureRegionStatus::kWrongSide);
  EXPECT_TRUE(r.region.empty());
  EXPECT_EQ(std::string(ow::lipm::statusName(r.status)), "wrong_side");
  // the right foot swinging captures it
  reach.swing_side = SwingSide::kRight;
  const CaptureRegion right =
      ow::lipm::oneStepCaptureRegion(foot, Vector2d(0.0, -0.08), 3.3, 0.3, reach);
  EXPECT_EQ(right.status, CaptureRegionStatus::kNonEmpty);
  for (const Vector2d& v : right.region) EXPECT_LE(v.y(), -0.1 + kClipTol);
}

TEST(OneStepCaptureRegion, AWidthBeyondTheReachLeavesNoStep) {
  StepReach reach = diamondReach();
  reach.min_width = 1.5;
  const CaptureRegion r =
      ow::lipm::oneStepCaptureRegion(kUnitSquare, kIcp, kOmega, kSwingTime, reach);
  EXPECT_EQ(r.status, CaptureRegionStatus::kNoReachableStep);
  EXPECT_TRUE(r.reachable.empty());
  EXPECT_TRUE(r.region.empty());
}

// round coordinates put a reach-polygon vertex within 3e-16 m of a projected corner: Boost 1.74
// without its rescaling (BOOST_GEOMETRY_NO_ROBUSTNESS) returned the whole projection here, a
// corner 7 mm outside the reach polygon (found by a 20 000-scene stress run on a 5 cm grid)
TEST(OneStepCaptureRegion, AReachVertexOnAProjectedCornerLeavesNothingOutside) {
  const ConvexPolygon foot = ConvexPolygon::rectangle(-0.35, -0.15, 0.75, 0.85);
  StepReach reach;
  reach.stance_centre = Vector2d(-0.35, -0.75);
  reach.max_distance = 0.8;
  reach.polygon_sides = 12;
  reach.min_width = 0.25;
  reach.swing_side = SwingSide::kLeft;
  // e^{ωt} = 4: the projection is [−1.35, −0.75] × [−0.35, −0.05]
  const CaptureRegion r =
      ow::lipm::oneStepCaptureRegion(foot, Vector2d(-0.45, 0.55), std::log(2.0) / 0.1, 0.2, reach);
  ASSERT_EQ(r.status, CaptureRegionStatus::kNonEmpty);
  const ConvexPolygon projected(r.projected), reachable(r.reachable);
  for (const Vector2d& v : r.region) {
    EXPECT_TRUE(projected.contains(v, kClipTol)) << v.transpose();
    EXPECT_TRUE(reachable.contains(v, kClipTol)) << v.transpose();
  }
  // the reach polygon cuts the projection's 0.6 × 0.3 = 0.18 m² (the faulty answer: all of it)
  EXPECT_LT(r.area, 0.18 - 1e-4);
}

// a random scene: a hexagonal sole about a random point, an ICP near it, a random stance pose
struct Scene {
  ConvexPolygon support;
  Vector2d icp;
  double omega;
  double swing_time;
  StepReach reach;
};

Scene randomScene(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vector2d centre(u(rng), u(rng));
  // six points in increasing angle on a turned ellipse (a sole about 24 × 12 cm): convex, CCW
  const Eigen::Matrix2d turn = Eigen::Rotation2Dd(std::numbers::pi * u(rng)).toRotationMatrix();
  const Vector2d axes(0.12 + 0.02 * u(rng), 0.06 + 0.01 * u(rng));
  std::vector<Vector2d> hexagon;
  for (int k = 0; k < 6; ++k) {
    const double a = std::numbers::pi / 3.0 * k + 0.4 * u(rng);
    hexagon.push_back(centre + turn * axes.cwiseProduct(Vector2d(std::cos(a), std::sin(a))));
  }
  StepReach reach;
  reach.stance_centre = centre + 0.02 * Vector2d(u(rng), u(rng));
  reach.stance_yaw = std::numbers::pi * u(rng);
  reach.max_distance = 0.5 + 0.2 * u(rng);
  reach.swing_side = u(rng) > 0.0 ? SwingSide::kLeft : SwingSide::kRight;
  reach.min_width = 0.1 + 0.05 * u(rng);
  reach.polygon_sides = 5 + static_cast<int>(20 * (u(rng) + 1.0));
  return {ConvexPolygon(hexagon), centre + 0.25 * Vector2d(u(rng), u(rng)), 3.3 + u(rng),
          0.3 + 0.2 * u(rng), reach};
}

CaptureRegion regionOf(const Scene& s) {
  return ow::lipm::oneStepCaptureRegion(s.support, s.icp, s.omega, s.swing_time, s.reach);
}

// the scene moved by d, or turned by θ about the origin (the stance yaw turns with it)
Scene moved(const Scene& s, const Eigen::Matrix2d& rotation, const Vector2d& d, double yaw) {
  std::vector<Vector2d> v;
  for (const Vector2d& c : s.support.vertices()) v.push_back(rotation * c + d);
  Scene out{ConvexPolygon(v), rotation * s.icp + d, s.omega, s.swing_time, s.reach};
  out.reach.stance_centre = rotation * s.reach.stance_centre + d;
  out.reach.stance_yaw += yaw;
  return out;
}

// the scene carried along carries its region along: vertices to kClipTol (Boost's grid moves
// with the scene's extent; it may start the ring elsewhere)
// elsewhere and rounds each clip at 1e-16 of coordinates up to 100 m)
TEST(OneStepCaptureRegion, MovingOrTurningTheSceneMovesOrTurnsTheRegion) {
  std::mt19937 rng(15);
  int non_empty = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Scene s = randomScene(rng);
    const CaptureRegion base = regionOf(s);
    non_empty += base.empty() ? 0 : 1;
    const double theta = 0.7 * trial;
    const Eigen::Matrix2d turn = Eigen::Rotation2Dd(theta).toRotationMatrix();
    const Vector2d d(40.0 - trial, 3.0 * trial - 90.0);
    for (const auto& [rotation, shift, yaw] :
         {std::tuple{Eigen::Matrix2d::Identity().eval(), d, 0.0},
          std::tuple{turn, Vector2d::Zero().eval(), theta}}) {
      const CaptureRegion m = regionOf(moved(s, rotation, shift, yaw));
      ASSERT_EQ(m.status, base.status) << trial;
      std::vector<Vector2d> expected;
      for (const Vector2d& v : base.region) expected.push_back(rotation * v + shift);
      EXPECT_TRUE(sameCcwVertices(m.region, expected, kClipTol)) << trial;
      EXPECT_NEAR(m.area, base.area, kClipTol) << trial;
    }
  }
  // both kinds of scene were tried
  EXPECT_GT(non_empty, 10);
  EXPECT_LT(non_empty, 60);
}

// every vertex of the region is in the projection and in the reachable polygon (and on the
// swing side), and a point is in the region iff it is in both, away from the boundaries
TEST(OneStepCaptureRegion, TheRegionIsExactlyWhatBothPolygonsShare) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int non_empty = 0, inside = 0, outside = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Scene s = randomScene(rng);
    const CaptureRegion r = regionOf(s);
    if (r.empty()) continue;
    ++non_empty;
    const ConvexPolygon projected(r.projected), reachable(r.reachable), region(r.region);
    const double sign = s.reach.swing_side == SwingSide::kLeft ? 1.0 : -1.0;
    const Vector2d lateral =
        sign * Vector2d(-std::sin(s.reach.stance_yaw), std::cos(s.reach.stance_yaw));
    for (const Vector2d& v : r.region) {
      EXPECT_TRUE(projected.contains(v, kClipTol)) << trial;
      EXPECT_TRUE(reachable.contains(v, kClipTol)) << trial;
      EXPECT_LE((v - s.reach.stance_centre).norm(), s.reach.max_distance + kClipTol) << trial;
      EXPECT_GE(lateral.dot(v - s.reach.stance_centre), s.reach.min_width - kClipTol) << trial;
    }
    // brute force over points of the region's bounding box grown by half its size each way
    Vector2d lo = r.region.front(), hi = r.region.front();
    for (const Vector2d& v : r.region) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    for (int i = 0; i < 200; ++i) {
      const Vector2d q = (lo + hi) / 2.0 + (hi - lo).cwiseProduct(Vector2d(u(rng), u(rng)));
      const double in_both = std::min(projected.margin(q), reachable.margin(q));
      if (std::abs(in_both) < kClipTol) continue;  // on a boundary: either answer is right
      EXPECT_EQ(region.contains(q), in_both > 0.0) << trial << " " << q.transpose();
      inside += in_both > 0.0 ? 1 : 0;
      outside += in_both > 0.0 ? 0 : 1;
    }
  }
  EXPECT_GT(non_empty, 20);
  // both answers were tested often (2041 and 12959 with this seed)
  EXPECT_GT(inside, 1000);
  EXPECT_GT(outside, 1000);
}

// (L13) with any CoP history in the support, not only a held corner: the DCM ends inside the
// projection (the history's weighted mean is a point of the support)
TEST(OneStepCaptureRegion, AnyCopHistoryInTheSupportEndsInTheProjection) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    const Scene s = randomScene(rng);
    const ConvexPolygon projected(
        ow::lipm::projectSupportPolygon(s.support, s.icp, s.omega, s.swing_time));
    Vector2d dcm = s.icp;
    constexpr int kSteps = 50;
    for (int k = 0; k < kSteps; ++k) {
      // a random convex combination of the corners, held for one step
      Vector2d cop = Vector2d::Zero();
      double total = 0.0;
      for (const Vector2d& c : s.support.vertices()) {
        const double w = std::pow(u(rng), 4.0);
        cop += w * c;
        total += w;
      }
      dcm = ow::lipm::dcmAt(s.swing_time / kSteps, dcm, cop / total, s.omega);
    }
    EXPECT_TRUE(projected.contains(dcm, 1e-12)) << trial;
  }
}

TEST(OneStepCaptureRegion, BadInputsAreRejectedByName) {
  const auto expectThrowNaming = [](const std::function<void()>& call, const std::string& name) {
    try {
      call();
      ADD_FAILURE() << "no throw for " << name;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  };
  const double nan = std::nan("");
  const double inf = std::numeric_limits<double>::infinity();
  const auto region = [&](const Vector2d& icp, double omega, double t, const StepReach& reach) {
    return [=] { ow::lipm::oneStepCaptureRegion(kUnitSquare, icp, omega, t, reach); };
  };
  const StepReach ok = diamondReach();
  expectThrowNaming(region({nan, 0.5}, kOmega, kSwingTime, ok), "icp");
  expectThrowNaming(region({0.6, inf}, kOmega, kSwingTime, ok), "icp");
  expectThrowNaming(region(kIcp, 0.0, kSwingTime, ok), "omega");
  expectThrowNaming(region(kIcp, -3.0, kSwingTime, ok), "omega");
  expectThrowNaming(region(kIcp, nan, kSwingTime, ok), "omega");
  expectThrowNaming(region(kIcp, kOmega, -0.01, ok), "swing_time");
  expectThrowNaming(region(kIcp, kOmega, inf, ok), "swing_time");
  expectThrowNaming(region(kIcp, kOmega, 1000.0, ok), "omega * swing_time");
  StepReach bad = ok;
  bad.max_distance = 0.0;
  expectThrowNaming(region(kIcp, kOmega, kSwingTime, bad), "max_distance");
  bad = ok;
  bad.max_distance = -1.0;
  expectThrowNaming(region(kIcp, kOmega, kSwingTime, bad), "max_distance");
  bad = ok;
  bad.min_width = -0.1;
  expectThrowNaming(region(kIcp, kOmega, kSwingTime, bad), "min_width");
  bad = ok;
  bad.stance_centre = {0.0, nan};
  expectThrowNaming(region(kIcp, kOmega, kSwingTime, bad), "stance_centre");
  bad = ok;
  bad.stance_yaw = inf;
  expectThrowNaming(region(kIcp, kOmega, kSwingTime, bad), "stance_yaw");
  bad = ok;
  bad.polygon_sides = 2;
  expectThrowNaming(region(kIcp, kOmega, kSwingTime, bad), "polygon_sides");
}

}  // namespace

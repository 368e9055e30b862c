// DCM walking pattern generator (ow::walking, docs/walking.md): the backward recursion against
// hand-computed numbers, the VRP in single support, C1 continuity at every phase boundary, rest
// at the end, the CoM against its dynamics (finite differences), against ow::lipm::comAt under a
// constant VRP and against an independent RK4 integration; the walk generator's footstep poses
// and the validation's problem lists.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "ow/scenarios/dcm_plan.hpp"
#include "ow/scenarios/footsteps.hpp"
#include "ow/scenarios/lipm.hpp"
#include "ow/scenarios/planned_walk.hpp"

namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;
using ow::walking::DcmPlan;
using ow::walking::DcmPlanParams;
using ow::walking::DcmSample;
using ow::walking::DcmStart;
using ow::walking::Footstep;
using ow::walking::FootstepProblem;
using ow::walking::Phase;
using ow::walking::Side;
using ow::walking::Stance;
using ow::walking::WalkGenerator;

constexpr double kPi = std::numbers::pi;

// feet 0.2 m apart at the origin, CoM 0.9 m above the mid-feet point, at rest
const Stance kStance{};
const DcmStart kStart{};

WalkGenerator forwardWalk() {
  WalkGenerator g;
  g.steps = 4;
  g.stride = 0.2;
  return g;
}

WalkGenerator turnInPlace() {
  WalkGenerator g;
  g.steps = 4;
  g.stride = 0.0;
  g.turn = kPi / 8.0;
  return g;
}

WalkGenerator sideways() {
  WalkGenerator g;
  g.steps = 3;
  g.stride = 0.0;
  g.lateral = 0.05;
  return g;
}

DcmPlan planOf(const WalkGenerator& g, const DcmPlanParams& params = {}) {
  return ow::walking::plan(kStance, g.generate(kStance), kStart, params);
}

// the walks every plan property is checked on, with two double-support splits
std::vector<DcmPlan> somePlans() {
  std::vector<DcmPlan> plans;
  for (const double split : {0.5, 0.3}) {
    DcmPlanParams params;
    params.double_support_split = split;
    for (const WalkGenerator& g : {forwardWalk(), turnInPlace(), sideways()}) {
      plans.push_back(planOf(g, params));
    }
  }
  return plans;
}

// ---------------------------------------------------------------------------------------------
// DCM plan

TEST(DcmPlan, BackwardRecursionMatchesHandNumbers) {
  // ω = √(g/z₀) = 1 with g = z₀ = 1; every VRP holds for T_k = ln 2, so e^{−ωT} = 1/2 (W7)
  DcmPlanParams params;
  params.gravity = 1.0;
  params.com_height = 1.0;
  params.double_support_split = 0.5;
  params.final_double_support_time = 0.2;
  const double ln2 = std::log(2.0);
  // three steps, D = 0.2 s each: T_0 = D_0 + SS_0 + αD_1 = 0.3 + SS_0 (the start shift has
  // α_0 = 0), T_k = (1 − α)D + SS_k + αD = 0.2 + SS_k; SS chosen so that every T_k = ln 2
  const std::vector<Footstep> steps{{Side::kLeft, {0.2, 0.1}, 0.0, ln2 - 0.3, 0.2},
                                    {Side::kRight, {0.4, -0.1}, 0.0, ln2 - 0.2, 0.2},
                                    {Side::kLeft, {0.4, 0.1}, 0.0, ln2 - 0.2, 0.2}};
  const DcmStart start{{0.0, 0.0, 1.0}, Vector3d::Zero(), Vector3d::Zero()};
  const DcmPlan p = ow::walking::plan(kStance, steps, start, params);
  EXPECT_DOUBLE_EQ(p.omega(), 1.0);
  // VRPs (W4): r_0 = right stance foot (0, −0.1), r_1 = left landed (0.2, 0.1),
  // r_2 = right landed (0.4, −0.1), r_3 = final mid-feet (0.4, 0); all at z = z₀ = 1
  const std::vector<Vector3d> vrp{
      {0.0, -0.1, 1.0}, {0.2, 0.1, 1.0}, {0.4, -0.1, 1.0}, {0.4, 0.0, 1.0}};
  ASSERT_EQ(p.vrpWaypoints().size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_LT((p.vrpWaypoints()[k] - vrp[k]).norm(), 1e-15);
  // backwards from rest, ξ_ini,3 = r_3 = (0.4, 0):
  //   ξ_ini,2 = r_2 + ½(ξ_ini,3 − r_2) = (0.4, −0.1) + ½(0, 0.1)       = (0.4, −0.05)
  //   ξ_ini,1 = r_1 + ½(ξ_ini,2 − r_1) = (0.2, 0.1) + ½(0.2, −0.15)    = (0.3, 0.025)
  //   ξ_ini,0 = r_0 + ½(ξ_ini,1 − r_0) = (0, −0.1) + ½(0.3, 0.125)     = (0.15, −0.0375)
  // and ξ_eos,k = ξ_ini,k+1, ξ_eos,3 = r_3; z stays z₀ = 1 throughout
  const std::vector<Vector3d> ini{
      {0.15, -0.0375, 1.0}, {0.3, 0.025, 1.0}, {0.4, -0.05, 1.0}, {0.4, 0.0, 1.0}};
  const std::vector<Vector3d> eos{
      {0.3, 0.025, 1.0}, {0.4, -0.05, 1.0}, {0.4, 0.0, 1.0}, {0.4, 0.0, 1.0}};
  // 1e-12: four multiplications by exp(−ln 2) = 0.5 (rounded) on numbers below 1
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_LT((p.initialDcm()[k] - ini[k]).norm(), 1e-12) << "k = " << k;
    EXPECT_LT((p.endOfStepDcm()[k] - eos[k]).norm(), 1e-12) << "k = " << k;
  }
  // the switch times: t_0 = 0, t_1 = 0.2 + SS_0 + 0.1 = ln 2, t_2 = 2 ln 2, t_3 = 3 ln 2
  for (std::size_t k = 0; k < 4; ++k) EXPECT_NEAR(p.switchTimes()[k], k * ln2, 1e-12);
  // end of double support 1 (W8): ξ_eoDS,1 = r_1 + e^{0.1}(ξ_ini,1 − r_1)
  //   = (0.2, 0.1) + 1.105170918…·(0.1, −0.075) = (0.3105170918…, 0.0171121811…)
  const double t_eods1 = ln2 + 0.1;
  const DcmSample s = p.sample(t_eods1);
  EXPECT_NEAR(s.dcm.x(), 0.2 + std::exp(0.1) * 0.1, 1e-12);
  EXPECT_NEAR(s.dcm.y(), 0.1 - std::exp(0.1) * 0.075, 1e-12);
  EXPECT_NEAR(s.dcm.x(), 0.3105170918, 1e-10);
  EXPECT_NEAR(s.dcm.z(), 1.0, 1e-12);
}

TEST(DcmPlan, VrpIsTheSupportFootVrpInSingleSupport) {
  // in single support ξ = r + (ξ_b − r)e^{ωs} and ξ̇ = ω(ξ_b − r)e^{ωs} (W5), so ξ − ξ̇/ω = r
  // up to the rounding of |ξ_b − r|e^{ωs} < 1 m, ~1e-16 m: 1e-12 is generous
  for (const WalkGenerator& g : {forwardWalk(), turnInPlace(), sideways()}) {
    const std::vector<Footstep> steps = g.generate(kStance);
    const DcmPlan p = ow::walking::plan(kStance, steps, kStart);
    // the support foot of each step, independently: the latest pose of the other foot
    Vector2d left = kStance.left.position, right = kStance.right.position;
    int checked = 0;
    for (std::size_t k = 0; k < steps.size(); ++k) {
      const Vector2d support = steps[k].foot == Side::kLeft ? right : left;
      const std::vector<double> b = p.phaseBoundaries();  // DS0 end, SS0 end, DS1 end, …
      for (int j = 0; j <= 20; ++j) {
        const double t = b[2 * k] + (b[2 * k + 1] - b[2 * k]) * j / 20.0;
        const DcmSample s = p.sample(std::min(t, std::nextafter(b[2 * k + 1], 0.0)));
        ASSERT_EQ(s.phase, Phase::kSingleSupport);
        ASSERT_EQ(s.support_foot, ow::walking::opposite(steps[k].foot));
        ASSERT_EQ(s.step_index, static_cast<int>(k));
        EXPECT_LT((s.vrp - Vector3d(support.x(), support.y(), 0.9)).norm(), 1e-12);
        EXPECT_LT((s.ecmp - Vector3d(support.x(), support.y(), 0.0)).norm(), 1e-12);
        ++checked;
      }
      (steps[k].foot == Side::kLeft ? left : right) = steps[k].position;
    }
    EXPECT_EQ(checked, 21 * static_cast<int>(steps.size()));
  }
}

TEST(DcmPlan, DcmComAndVelocitiesAreContinuousAtEveryPhaseBoundary) {
  for (const DcmPlan& p : somePlans()) {
    for (const double tb : p.phaseBoundaries()) {
      // one-sided limits 1e-9 s either side: |ξ̇| < 2 m/s moves ξ by < 4e-9 m, |ξ̈| < 20 m/s²
      // moves ξ̇ by < 4e-8 m/s; a position or velocity mismatch shows above that
      const DcmSample before = p.sample(tb - 1e-9);
      const DcmSample after = p.sample(tb + 1e-9);
      EXPECT_LT((after.dcm - before.dcm).norm(), 1e-8) << "t = " << tb;
      EXPECT_LT((after.dcm_velocity - before.dcm_velocity).norm(), 1e-7) << "t = " << tb;
      // the CoM too (each piece's closed form starts from the previous piece's end, W10–W12)
      EXPECT_LT((after.com - before.com).norm(), 1e-8) << "t = " << tb;
      EXPECT_LT((after.com_velocity - before.com_velocity).norm(), 1e-7) << "t = " << tb;
      // ξ̇ is the derivative of ξ across the boundary: central difference with h = 1e-6 s is
      // off by ≤ h·|jump of ξ̈|/2 + h²|ξ'''| ≈ 1e-5 when ξ is C1 (not C2) there; a velocity
      // jump Δ would leave an error Δ/2
      const double h = 1e-6;
      const Vector3d fd = (p.sample(tb + h).dcm - p.sample(tb - h).dcm) / (2.0 * h);
      EXPECT_LT((fd - p.sample(tb).dcm_velocity).norm(), 1e-4) << "t = " << tb;
    }
  }
}

TEST(DcmPlan, DcmVelocityIsTheDerivativeOfTheDcmInsideEveryPhase) {
  std::mt19937 rng(7);
  for (const DcmPlan& p : somePlans()) {
    std::uniform_real_distribution<double> time(0.0, p.duration() + 0.5);
    const std::vector<double> b = p.phaseBoundaries();
    for (int i = 0; i < 200; ++i) {
      const double t = time(rng);
      // central difference, h = 1e-5 s, inside one piece (boundaries: the test above):
      // truncation h²|ξ'''|/6 < 1e-8 (|ξ'''| < 600 m/s³), rounding 1e-16/h = 1e-11
      const double h = 1e-5;
      const bool straddles =
          std::any_of(b.begin(), b.end(), [&](double tb) { return std::abs(tb - t) <= h; });
      if (straddles || t < h) continue;
      const Vector3d fd = (p.sample(t + h).dcm - p.sample(t - h).dcm) / (2.0 * h);
      EXPECT_LT((fd - p.sample(t).dcm_velocity).norm(), 1e-7) << "t = " << t;
    }
  }
}

TEST(DcmPlan, EndsAtRestOverTheFinalMidFeet) {
  for (const WalkGenerator& g : {forwardWalk(), turnInPlace(), sideways()}) {
    const std::vector<Footstep> steps = g.generate(kStance);
    const DcmPlan p = ow::walking::plan(kStance, steps, kStart);
    // the final mid-feet point, from the last two footsteps (the closing step and the one before)
    const Vector2d mid =
        0.5 * (steps[steps.size() - 1].position + steps[steps.size() - 2].position);
    const Vector3d rest(mid.x(), mid.y(), 0.9);
    EXPECT_LT((p.vrpWaypoints().back() - rest).norm(), 1e-15);
    // from duration() on, the DCM is at rest on the final VRP (exactly: the rest piece, W12)
    const DcmSample end = p.sample(p.duration());
    EXPECT_EQ(end.phase, Phase::kStanding);
    EXPECT_EQ(end.step_index, static_cast<int>(steps.size()));
    EXPECT_LT((end.dcm - rest).norm(), 1e-12);
    EXPECT_EQ(end.dcm_velocity.norm(), 0.0);
    // the velocity tends to 0 as the final double support ends (ξ̇_eoDS,N = ω(r_N − r_N) = 0)
    EXPECT_LT(p.sample(p.duration() - 1e-6).dcm_velocity.norm(), 1e-5);
    // the CoM converges as e^{−ωt}: after 10 s more, e^{−33} |x − r| < 1e-14 m
    const DcmSample later = p.sample(p.duration() + 10.0);
    EXPECT_LT((later.com - rest).norm(), 1e-12);
    EXPECT_LT(later.com_velocity.norm(), 1e-12);
    // and stays finite far out (no e^{ωs}·0 in the rest piece)
    EXPECT_TRUE(p.sample(1e6).com.allFinite());
  }
}

TEST(DcmPlan, StartsAtRestBetweenTheFeetAndShiftsToTheFirstSupportFoot) {
  const std::vector<Footstep> steps = forwardWalk().generate(kStance);
  const DcmPlan p = ow::walking::plan(kStance, steps, kStart);
  // t = 0: the start state, at rest (ξ₀ = x₀, ξ̇₀ = 0), double support before footstep 0
  const DcmSample s0 = p.sample(0.0);
  EXPECT_LT((s0.dcm - kStart.com).norm(), 1e-15);
  EXPECT_LT((s0.com - kStart.com).norm(), 1e-15);
  EXPECT_EQ(s0.dcm_velocity.norm(), 0.0);
  EXPECT_EQ(s0.phase, Phase::kDoubleSupport);
  EXPECT_FALSE(s0.support_foot.has_value());
  EXPECT_EQ(s0.step_index, 0);
  // negative and NaN times are sampled at 0
  EXPECT_EQ(p.sample(-1.0).dcm, s0.dcm);
  EXPECT_EQ(p.sample(std::nan("")).dcm, s0.dcm);
  // the left foot swings first, so the start shift (initial_double_support_time) moves the
  // DCM towards the right foot; at its end the VRP is over the right foot
  const double t1 = steps[0].double_support_time;
  EXPECT_DOUBLE_EQ(p.phaseBoundaries()[0], t1);
  const DcmSample s1 = p.sample(t1);
  EXPECT_EQ(s1.support_foot, Side::kRight);
  EXPECT_LT((s1.vrp - Vector3d(0.0, -0.1, 0.9)).norm(), 1e-12);
  EXPECT_LT(s1.dcm.y(), 0.0);
  EXPECT_GT(s1.dcm.y(), -0.1);
}

TEST(DcmPlan, EmptyFootstepListShiftsToTheMidFeet) {
  // a stance shifted off the CoM: the DCM moves 5 cm to the mid-feet point and rests there
  Stance stance;
  stance.left.position = {0.05, 0.1};
  stance.right.position = {0.05, -0.1};
  const DcmPlan p = ow::walking::plan(stance, {}, kStart);
  EXPECT_DOUBLE_EQ(p.duration(), DcmPlanParams{}.final_double_support_time);
  EXPECT_LT((p.sample(p.duration()).dcm - Vector3d(0.05, 0.0, 0.9)).norm(), 1e-12);
  EXPECT_LT((p.sample(p.duration() + 20.0).com - Vector3d(0.05, 0.0, 0.9)).norm(), 1e-12);
}

TEST(DcmPlan, ComSatisfiesTheComDynamicsByFiniteDifferences) {
  std::mt19937 rng(11);
  for (const DcmPlan& p : somePlans()) {
    std::uniform_real_distribution<double> time(0.0, p.duration() + 1.0);
    for (int i = 0; i < 200; ++i) {
      const double t = time(rng);
      // ẋ = −ω(x − ξ) (W2): central difference, h = 1e-5 s, truncation h²|x'''|/6 < 1e-9
      // (|x'''| < 10 m/s³), rounding 1e-16/h ≈ 1e-11
      const double h = 1e-5;
      const DcmSample s = p.sample(t);
      const Vector3d fd = (p.sample(t + h).com - p.sample(t - h).com) / (2.0 * h);
      EXPECT_LT((fd + p.omega() * (s.com - s.dcm)).norm(), 1e-8) << "t = " << t;
      EXPECT_LT((fd - s.com_velocity).norm(), 1e-8) << "t = " << t;
    }
  }
}

TEST(DcmPlan, ComUnderAConstantVrpMatchesTheLipmClosedForm) {
  // in single support and at rest the VRP is constant: the CoM must be ow::lipm::comAt's
  // cosh/sinh solution (L3) from the phase's start state, an independent computation
  for (const DcmPlan& p : somePlans()) {
    const std::vector<double> b = p.phaseBoundaries();
    for (std::size_t i = 0; i + 1 < b.size(); i += 2) {  // b[i] starts a single support
      const DcmSample s0 = p.sample(b[i]);
      ASSERT_EQ(s0.phase, Phase::kSingleSupport);
      const ow::lipm::LipmState x0{s0.com.head<2>(), s0.com_velocity.head<2>()};
      for (int j = 1; j <= 10; ++j) {
        const double tau = (b[i + 1] - b[i]) * j / 10.0 * 0.999;
        const DcmSample s = p.sample(b[i] + tau);
        const ow::lipm::LipmState x = ow::lipm::comAt(tau, x0, s0.vrp.head<2>(), p.omega());
        // 1e-12 m: cosh ωτ < 20 times values below 1 m, each rounded to 1e-16
        EXPECT_LT((s.com.head<2>() - x.position).norm(), 1e-12);
        EXPECT_LT((s.com_velocity.head<2>() - x.velocity).norm(), 1e-11);
      }
    }
    // at rest, from duration()
    const DcmSample r0 = p.sample(p.duration());
    const ow::lipm::LipmState x0{r0.com.head<2>(), r0.com_velocity.head<2>()};
    const ow::lipm::LipmState x = ow::lipm::comAt(1.5, x0, r0.vrp.head<2>(), p.omega());
    EXPECT_LT((p.sample(p.duration() + 1.5).com.head<2>() - x.position).norm(), 1e-12);
  }
}

TEST(DcmPlan, ComMatchesAnRk4IntegrationOfTheComDynamics) {
  // ẋ = −ω(x − ξ(t)) integrated by classic RK4 from the start CoM, ξ(t) from sample(), steps
  // of at most 1e-3 s that end on every phase boundary (so each step sees one smooth piece):
  // global error ~ h⁴ ω⁴ |ξ − x| T ≈ 1e-12·120·0.1·6 < 1e-10 m; bound 1e-9 m
  for (const DcmPlan& p : somePlans()) {
    const double w = p.omega();
    const auto f = [&](double t, const Vector3d& x) -> Vector3d {
      return -w * (x - p.sample(t).dcm);
    };
    std::vector<double> knots{0.0};
    for (const double tb : p.phaseBoundaries()) knots.push_back(tb);
    knots.push_back(p.duration() + 0.5);
    Vector3d x = kStart.com;
    double worst = 0.0;
    for (std::size_t piece = 0; piece + 1 < knots.size(); ++piece) {
      const double length = knots[piece + 1] - knots[piece];
      const int n = static_cast<int>(std::ceil(length / 1e-3));
      const double h = length / n;
      for (int i = 0; i < n; ++i) {
        // the last stage of a piece's last step reads ξ just inside the piece
        const double t = knots[piece] + i * h;
        const double t_end = i + 1 == n ? std::nextafter(knots[piece + 1], 0.0) : t + h;
        const Vector3d k1 = f(t, x), k2 = f(t + h / 2, x + h / 2 * k1),
                       k3 = f(t + h / 2, x + h / 2 * k2), k4 = f(t_end, x + h * k3);
        x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        worst = std::max(worst, (x - p.sample(t_end).com).norm());
      }
    }
    EXPECT_LT(worst, 1e-9);
  }
}

TEST(DcmPlan, RejectsBadInputsNamingThem) {
  const std::vector<Footstep> steps = forwardWalk().generate(kStance);
  const auto rejects = [&](const DcmPlanParams& params, std::vector<Footstep> s,
                           const std::string& word) {
    try {
      ow::walking::plan(kStance, s, kStart, params);
      ADD_FAILURE() << "no throw for " << word;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
  };
  DcmPlanParams bad;
  bad.com_height = 0.0;
  rejects(bad, steps, "com_height");
  bad = {};
  bad.double_support_split = 1.5;
  rejects(bad, steps, "double_support_split");
  std::vector<Footstep> s = steps;
  s[2].step_time = 0.0;
  rejects({}, s, "steps[2]");
  s = steps;
  s[3].position.x() = std::nan("");
  rejects({}, s, "steps[3]");
}

// ---------------------------------------------------------------------------------------------
// walk generator

void expectStep(const Footstep& s, Side foot, const Vector2d& position, double yaw) {
  EXPECT_EQ(s.foot, foot);
  EXPECT_LT((s.position - position).norm(), 1e-12) << s.position.transpose();
  EXPECT_NEAR(s.yaw, yaw, 1e-12);
}

TEST(WalkGenerator, ForwardWalkLandsEveryStepAStrideAhead) {
  const WalkGenerator g = forwardWalk();
  EXPECT_TRUE(g.validate().empty());
  const std::vector<Footstep> s = g.generate(kStance);
  ASSERT_EQ(s.size(), 5u);  // 4 steps and the closing one
  // the path frame advances 0.2 m per step; feet ±0.1 m across it; left first (no turn)
  expectStep(s[0], Side::kLeft, {0.2, 0.1}, 0.0);
  expectStep(s[1], Side::kRight, {0.4, -0.1}, 0.0);
  expectStep(s[2], Side::kLeft, {0.6, 0.1}, 0.0);
  expectStep(s[3], Side::kRight, {0.8, -0.1}, 0.0);
  expectStep(s[4], Side::kLeft, {0.8, 0.1}, 0.0);  // closing: beside the right foot
  // the first double support is the start shift
  EXPECT_EQ(s[0].double_support_time, g.initial_double_support_time);
  for (std::size_t k = 1; k < s.size(); ++k) EXPECT_EQ(s[k].double_support_time, 0.2);
  for (const Footstep& f : s) EXPECT_EQ(f.step_time, g.step_time);
  EXPECT_TRUE(ow::walking::validate(kStance, s).empty());
  EXPECT_TRUE(WalkGenerator{}.generate(kStance).size() == 5u);
  WalkGenerator none = g;
  none.steps = 0;
  EXPECT_TRUE(none.generate(kStance).empty());
}

// true if some point of sole `a` lies inside sole `b` (a grid of points on `a`, independent of
// the validation's separating-axis test)
bool solesTouchBrute(const Footstep& a, const Footstep& b, double length, double width) {
  const Eigen::Matrix2d ra = Eigen::Rotation2Dd(a.yaw).toRotationMatrix();
  const Eigen::Matrix2d rb = Eigen::Rotation2Dd(b.yaw).toRotationMatrix();
  for (int i = 0; i <= 40; ++i) {
    for (int j = 0; j <= 20; ++j) {
      const Vector2d local((i / 40.0 - 0.5) * length, (j / 20.0 - 0.5) * width);
      const Vector2d in_b = rb.transpose() * (a.position + ra * local - b.position);
      if (std::abs(in_b.x()) <= length / 2 && std::abs(in_b.y()) <= width / 2) return true;
    }
  }
  return false;
}

TEST(WalkGenerator, TurnsNinetyDegreesInPlaceWithoutOverlappingFeet) {
  const WalkGenerator g = turnInPlace();
  const std::vector<Footstep> s = g.generate(kStance);
  ASSERT_EQ(s.size(), 5u);
  // a left turn: the left foot opens first; step k at yaw k·π/8 about the origin
  EXPECT_EQ(g.firstSwingFoot(), Side::kLeft);
  for (std::size_t k = 0; k < 4; ++k) {
    const double yaw = (k + 1) * kPi / 8.0;
    const Side foot = k % 2 == 0 ? Side::kLeft : Side::kRight;
    const double side = foot == Side::kLeft ? 0.1 : -0.1;
    expectStep(s[k], foot, {-side * std::sin(yaw), side * std::cos(yaw)}, yaw);
  }
  expectStep(s[4], Side::kLeft, {-0.1, 0.0}, kPi / 2);  // closing: left beside the right
  // a right turn opens with the right foot
  WalkGenerator clockwise = g;
  clockwise.turn = -kPi / 8.0;
  EXPECT_EQ(clockwise.firstSwingFoot(), Side::kRight);
  const std::vector<Footstep> r = clockwise.generate(kStance);
  expectStep(r[0], Side::kRight, {-0.1 * std::sin(kPi / 8.0), -0.1 * std::cos(kPi / 8.0)},
             -kPi / 8.0);
  EXPECT_TRUE(ow::walking::validate(kStance, r).empty());
  // the turns add up to π/2 for each foot
  double left_turn = 0.0, right_turn = 0.0, left_yaw = 0.0, right_yaw = 0.0;
  for (const Footstep& f : s) {
    double& yaw = f.foot == Side::kLeft ? left_yaw : right_yaw;
    (f.foot == Side::kLeft ? left_turn : right_turn) += f.yaw - yaw;
    yaw = f.yaw;
  }
  EXPECT_NEAR(left_turn, kPi / 2, 1e-12);
  EXPECT_NEAR(right_turn, kPi / 2, 1e-12);
  // the feet never overlap: the validation, and an independent grid test on each step
  const ow::walking::FootstepLimits limits;
  EXPECT_TRUE(ow::walking::validate(kStance, s, limits).empty());
  Footstep left{Side::kLeft, kStance.left.position, 0.0},
      right{Side::kRight, kStance.right.position, 0.0};
  for (const Footstep& f : s) {
    (f.foot == Side::kLeft ? left : right) = f;
    EXPECT_FALSE(solesTouchBrute(left, right, limits.sole_length, limits.sole_width));
    EXPECT_FALSE(solesTouchBrute(right, left, limits.sole_length, limits.sole_width));
  }
}

TEST(WalkGenerator, SidestepsAlternateTheFootDistance) {
  const WalkGenerator g = sideways();
  const std::vector<Footstep> s = g.generate(kStance);
  ASSERT_EQ(s.size(), 4u);
  // path frame at y = 0.05, 0.10, 0.15; feet ±0.1 across it; left first (lateral > 0)
  expectStep(s[0], Side::kLeft, {0.0, 0.15}, 0.0);   // feet 0.25 apart
  expectStep(s[1], Side::kRight, {0.0, 0.0}, 0.0);   // 0.15 = width − lateral
  expectStep(s[2], Side::kLeft, {0.0, 0.25}, 0.0);   // 0.25 = width + lateral
  expectStep(s[3], Side::kRight, {0.0, 0.05}, 0.0);  // closing: 0.2 = width
  EXPECT_TRUE(ow::walking::validate(kStance, s).empty());
  // to the right the right foot leads
  WalkGenerator right = g;
  right.lateral = -0.05;
  EXPECT_EQ(right.firstSwingFoot(), Side::kRight);
  expectStep(right.generate(kStance)[0], Side::kRight, {0.0, -0.15}, 0.0);
  // a lateral step wider than width − min_lateral_distance is reported
  WalkGenerator wide = g;
  wide.lateral = 0.09;  // the right foot lands 0.11 m from the left; minimum 0.12 m
  const auto problems = ow::walking::validate(kStance, wide.generate(kStance));
  ASSERT_FALSE(problems.empty());
  EXPECT_EQ(problems[0].step, 1);
  EXPECT_EQ(problems[0].field, "steps[1].position");
  EXPECT_NE(problems[0].message.find("lateral distance"), std::string::npos);
}

TEST(WalkGenerator, ReportsEveryBadFieldAndRefusesToGenerate) {
  WalkGenerator g;
  g.steps = -1;
  g.width = 0.0;
  g.stride = std::nan("");
  const std::vector<FootstepProblem> problems = g.validate();
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_EQ(problems[0].field, "steps");
  EXPECT_EQ(problems[1].field, "stride");
  EXPECT_EQ(problems[2].field, "width");
  EXPECT_THROW(g.generate(kStance), std::invalid_argument);
  // the first swing foot: the turn's side wins over the lateral motion's
  WalkGenerator h;
  h.turn = -0.1;
  h.lateral = 0.05;
  EXPECT_EQ(h.firstSwingFoot(), Side::kRight);
}

// ---------------------------------------------------------------------------------------------
// validation

TEST(FootstepValidation, ReportsThreeFaultsAtOnce) {
  std::vector<Footstep> s = forwardWalk().generate(kStance);
  s[0].double_support_time = -0.1;       // fault 1: a negative time
  s[2].step_time = std::nan("");         // fault 2: a non-finite time
  s[4].position = Vector2d(0.8, -0.02);  // fault 3: closing foot onto the right sole
  const std::vector<FootstepProblem> p = ow::walking::validate(kStance, s);
  std::string all;
  for (const FootstepProblem& q : p) all += q.toString() + "\n";
  // all three, in step order; fault 3 is both an intersection and a too-small lateral distance
  ASSERT_EQ(p.size(), 4u) << all;
  EXPECT_EQ(p[0].step, 0);
  EXPECT_EQ(p[0].field, "steps[0].double_support_time");
  EXPECT_NE(p[0].message.find("expected > 0"), std::string::npos);
  EXPECT_EQ(p[1].step, 2);
  EXPECT_EQ(p[1].field, "steps[2].step_time");
  EXPECT_EQ(p[2].step, 4);
  EXPECT_EQ(p[2].field, "steps[4].position");
  EXPECT_NE(p[2].message.find("intersects"), std::string::npos);
  EXPECT_EQ(p[3].field, "steps[4].position");
  EXPECT_NE(p[3].message.find("lateral distance"), std::string::npos);
}

TEST(FootstepValidation, NamesEachKindOfFault) {
  const std::vector<Footstep> walk = forwardWalk().generate(kStance);
  const auto only = [](const std::vector<FootstepProblem>& p, int step, const std::string& field,
                       const std::string& word) {
    ASSERT_EQ(p.size(), 1u) << (p.empty() ? std::string("none") : p[1].toString());
    EXPECT_EQ(p[0].step, step);
    EXPECT_EQ(p[0].field, field);
    EXPECT_NE(p[0].message.find(word), std::string::npos) << p[0].message;
  };
  // out of reach: the closing step 0.5 m ahead of the right foot, still beside it
  std::vector<Footstep> s = walk;
  s[4].position = {1.3, 0.1};
  only(ow::walking::validate(kStance, s), 4, "steps[4].position", "max_step_length");
  // crossed feet without touching soles: the closing left foot 0.15 m right of the right foot
  s = walk;
  s[4].position = {0.8, -0.25};
  only(ow::walking::validate(kStance, s), 4, "steps[4].position", "lateral distance");
  // a non-finite yaw (the step is then not placed)
  s = walk;
  s[4].yaw = std::numeric_limits<double>::infinity();
  only(ow::walking::validate(kStance, s), 4, "steps[4].yaw", "finite");
  // too many steps
  ow::walking::FootstepLimits limits;
  limits.max_steps = 4;
  only(ow::walking::validate(kStance, walk, limits), -1, "steps", "at most 4");
  // a stance with the feet 5 cm apart: intersecting soles and too close
  Stance narrow;
  narrow.left.position = {0.0, 0.025};
  narrow.right.position = {0.0, -0.025};
  const auto p = ow::walking::validate(narrow, {});
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].field, "stance.left.position");
  EXPECT_NE(p[0].message.find("intersects"), std::string::npos);
}

// PlannedWalk, the harness's reference: each swing runs from its lift-off pose (progress 0) to
// its footstep (progress 1) in its single support, the other foot stands where it last landed, and
// the DCM is the plan's, shifted by the start time.
TEST(PlannedWalk, SwingsEachFootFromWhereItStandsToItsFootstepInItsSingleSupport) {
  using namespace ow::walking;
  Stance stance;
  WalkGenerator g;
  g.steps = 3;
  g.stride = 0.15;
  const std::vector<Footstep> steps = g.generate(stance);
  const double t0 = 0.5;
  const PlannedWalk walk(stance, steps, DcmStart{}, DcmPlanParams{}, t0);
  ow::sim::WalkReference r;
  // before the start: both feet standing at the stance, the plan's start DCM
  walk.sample(0.0, r);
  EXPECT_FALSE(r.feet[0].swinging || r.feet[1].swinging);
  EXPECT_EQ(r.feet[0].land_position, stance.left.position);
  EXPECT_EQ(r.dcm, walk.dcmPlan().sample(0.0).dcm);
  // footstep k swings over [t_ds,k + D_k, t_ds,k + D_k + S_k) of the plan's time
  double begin = 0.0;
  Stance now = stance;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    begin += steps[k].double_support_time;
    const std::size_t side = steps[k].foot == Side::kLeft ? 0 : 1;
    const FootPose& lift = side == 0 ? now.left : now.right;
    const FootPose& stand = side == 0 ? now.right : now.left;
    for (double s : {0.001, 0.5, 0.999}) {
      walk.sample(t0 + begin + s * steps[k].step_time, r);
      ASSERT_TRUE(r.feet[side].swinging) << "step " << k << " s " << s;
      EXPECT_FALSE(r.feet[1 - side].swinging);
      // progress is linear in time (1e-9: the plan's segment search rounds the time)
      EXPECT_NEAR(r.feet[side].progress, s, 1e-9);
      EXPECT_EQ(r.feet[side].lift_position, lift.position);
      EXPECT_EQ(r.feet[side].land_position, steps[k].position);
      EXPECT_EQ(r.feet[1 - side].land_position, stand.position);
      EXPECT_EQ(r.steps_landed, static_cast<int>(k));
    }
    begin += steps[k].step_time;
    (side == 0 ? now.left : now.right) = FootPose{steps[k].position, steps[k].yaw};
  }
  // after the last landing: both feet standing on the final footsteps
  walk.sample(walk.endTime() + 1.0, r);
  EXPECT_FALSE(r.feet[0].swinging || r.feet[1].swinging);
  EXPECT_EQ(r.feet[0].land_position, now.left.position);
  EXPECT_EQ(r.feet[1].land_position, now.right.position);
  EXPECT_EQ(r.steps_landed, static_cast<int>(steps.size()));
}

}  // namespace

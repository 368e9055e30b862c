// The harness end to end: 60 s standing, pushes forward/backward/sideways, determinism to the
// last bit, every DCM source, falls detected, the FKM against MuJoCo's CoM.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "ow/sim/harness.hpp"

namespace ow::sim {
namespace {

HarnessConfig config() {
  return defaultHarnessConfig(OWCOMM_HUMANOID_MJCF, OWCOMM_HUMANOID_URDF);
}

TEST(Harness, Stands60SecondsWithoutDriftOrWarnings) {
  HarnessConfig c = config();
  c.duration = 60.0;
  Harness h(c);
  const RunSummary s = h.run();  // a MuJoCo warning would throw
  EXPECT_FALSE(s.fell);
  EXPECT_EQ(s.steps, 60000);
  // the requirement: CoM drift < 1 cm over the run (after the ~4 mm contact settling of
  // the first second, reported separately and bounded too)
  EXPECT_LT(s.max_com_drift, 0.01);
  EXPECT_LT(s.settling_shift, 0.01);
}

/// Runs 4 s with one 0.1 s pelvis push of `impulse` (N s) at t = 1 s.
RunSummary pushed(const Eigen::Vector3d& impulse, DcmSource source = DcmSource::kEstimated,
                  std::vector<StepRecord>* records = nullptr) {
  HarnessConfig c = config();
  c.duration = 4.0;
  c.dcm_source = source;
  c.pushes = {Push::fromImpulse("pelvis", impulse, 1.0, 0.1)};
  Harness h(c);
  return h.run([&](const StepRecord& r) {
    if (records) records->push_back(r);
  });
}

// 15 N s is ~60 % of the measured limits (docs/harness.md): well inside, so a regression shows
TEST(Harness, RecoversFromForwardBackwardAndSidewaysPushes) {
  for (const Eigen::Vector3d& J : {Eigen::Vector3d(15, 0, 0), Eigen::Vector3d(-15, 0, 0),
                                   Eigen::Vector3d(0, 15, 0), Eigen::Vector3d(0, -15, 0)}) {
    std::vector<StepRecord> rec;
    const RunSummary s = pushed(J, DcmSource::kEstimated, &rec);
    EXPECT_FALSE(s.fell) << J.transpose();
    // the push moved the CoM (a push that does nothing would pass too easily) ...
    double peak = 0.0;
    for (const StepRecord& r : rec) peak = std::max(peak, (r.truth.com - rec[0].truth.com).norm());
    EXPECT_GT(peak, 0.005) << J.transpose();  // sideways ~9 mm, forward ~2 cm
    // ... and the robot came back to rest over its feet: DCM within 2 cm of the start, slow
    const StepRecord& last = rec.back();
    EXPECT_LT((last.truth.dcm - rec[999].truth.dcm).head<2>().norm(), 0.02) << J.transpose();
    EXPECT_LT(last.truth.com_velocity.norm(), 0.02) << J.transpose();
  }
}

TEST(Harness, FallIsDetectedAndStopsTheRun) {
  const RunSummary s = pushed({60.0, 0.0, 0.0});  // twice the forward limit
  EXPECT_TRUE(s.fell);
  EXPECT_LT(s.end_time, 4.0);
  EXPECT_GT(s.fall_time, 1.0);
}

TEST(Harness, EveryDcmSourceStands) {
  for (const DcmSource src : {DcmSource::kTrue, DcmSource::kEstimated, DcmSource::kRaw}) {
    const RunSummary s = pushed({8.0, 0.0, 0.0}, src);
    EXPECT_FALSE(s.fell) << toString(src);
  }
}

/// Every double of a record, in a fixed order, for bitwise comparison.
std::vector<double> flatten(const StepRecord& r) {
  std::vector<double> v;
  auto add = [&](const auto& m) {
    for (Eigen::Index i = 0; i < m.size(); ++i) v.push_back(m.data()[i]);
  };
  const GroundTruth& g = r.truth;
  v.push_back(r.t);
  add(g.com), add(g.com_velocity), add(g.com_acceleration), add(g.angular_momentum), add(g.dcm);
  add(g.cop), add(g.ground_force), add(g.pelvis_position), add(g.pelvis_quaternion);
  v.push_back(g.left_normal_force), v.push_back(g.right_normal_force);
  v.push_back(g.support_polygon.size);
  for (int i = 0; i < g.support_polygon.size; ++i)
    add(g.support_polygon.vertices[static_cast<std::size_t>(i)]);
  add(r.est_com), add(r.est_com_velocity), add(r.est_dcm), add(r.est_dcm_covariance);
  add(r.raw_com), add(r.raw_com_velocity), add(r.raw_dcm);
  add(r.cmd_com), add(r.cmd_dcm), add(r.cmd_dcm_covariance);
  add(r.controller_dcm), add(r.cop_desired), add(r.cop_clamped), add(r.push_force);
  v.push_back(r.real_status), v.push_back(r.commanded_status), v.push_back(r.fell);
  return v;
}

std::vector<std::vector<double>> recordedRun(std::uint64_t seed) {
  HarnessConfig c = config();
  c.duration = 2.0;
  c.seed = seed;
  c.pushes = {Push::fromImpulse("pelvis", {10.0, -5.0, 0.0}, 0.5, 0.1),
              Push::fromImpulse("torso", {0.0, 6.0, 0.0}, 1.2, 0.2, {0.0, 0.0, 0.3})};
  Harness h(c);
  std::vector<std::vector<double>> out;
  h.run([&](const StepRecord& r) { out.push_back(flatten(r)); });
  return out;
}

TEST(Harness, SameSeedIsBitIdenticalDifferentSeedDiffers) {
  const auto a = recordedRun(7), b = recordedRun(7), c = recordedRun(8);
  ASSERT_EQ(a.size(), 2000u);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].size(), b[k].size()) << "tick " << k;
    // memcmp: bitwise, so NaN == NaN and −0 ≠ +0 are caught as they are
    ASSERT_EQ(std::memcmp(a[k].data(), b[k].data(), a[k].size() * sizeof(double)), 0)
        << "tick " << k;
  }
  // another seed changes the sensor noise, hence the estimates and, through the controller, the
  // physics: the true CoM at the end differs
  std::size_t differing = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a[k].size() != c[k].size() ||
        std::memcmp(a[k].data(), c[k].data(), a[k].size() * sizeof(double)) != 0) {
      ++differing;
    }
  }
  EXPECT_GT(differing, a.size() / 2);
  EXPECT_NE(a.back()[1], c.back()[1]);  // true CoM x at the end
}

TEST(Harness, EstimatesTrackTheTruth) {
  std::vector<StepRecord> rec;
  pushed({15.0, 0.0, 0.0}, DcmSource::kEstimated, &rec);
  double est = 0.0, raw = 0.0, com = 0.0;
  int n = 0;
  for (const StepRecord& r : rec) {
    if (r.t < 0.5) continue;
    est += (r.est_dcm - r.truth.dcm).head<2>().squaredNorm();
    raw += (r.raw_dcm - r.truth.dcm).head<2>().squaredNorm();
    com += (r.cmd_com - r.truth.com).head<2>().squaredNorm();
    ++n;
  }
  est = std::sqrt(est / n), raw = std::sqrt(raw / n), com = std::sqrt(com / n);
  // the 0.5° attitude error of the BMI088 preset alone moves the anchored CoM by ~8 mm (0.87 m
  // lever): 2.5 cm bounds the estimate; the raw DCM (finite-difference 12-bit encoders) is worse
  EXPECT_LT(est, 0.025);
  EXPECT_LT(est, raw);
  // the commanded robot stands where the posture puts it: within 2 cm of the real CoM
  EXPECT_LT(com, 0.02);
}

/// Largest impulse (N s) along `direction` of a 0.1 s pelvis push at t = 1 s the robot survives
/// (4 s run), by bisection to 0.25 N s between a survived and a fallen impulse.
double impulseLimit(const Eigen::Vector3d& direction, DcmSource source) {
  double lo = 0.0, hi = 80.0;
  while (hi - lo > 0.25) {
    const double mid = 0.5 * (lo + hi);
    (pushed(mid * direction, source).fell ? hi : lo) = mid;
  }
  return lo;
}

// The measurement behind docs/harness.md's impulse table, not a check: it prints the limits of
// three DCM sources × four directions by bisection (≈ 100 runs, 12 s) and asserts nothing. What
// the suite checks instead: RecoversFromForwardBackwardAndSidewaysPushes and
// FallIsDetectedAndStopsTheRun above, and `owcomm check`'s scenarios/capturability.yaml (forward
// limit ≥ 34 N s). Run it with
//   owcomm-test-sim --gtest_also_run_disabled_tests --gtest_filter='*ImpulseLimits*'
TEST(Harness, DISABLED_ImpulseLimits) {
  const double m = 74.2, omega = std::sqrt(9.81 / 0.870);
  for (const DcmSource src : {DcmSource::kTrue, DcmSource::kEstimated, DcmSource::kRaw}) {
    const double fwd = impulseLimit({1, 0, 0}, src), back = impulseLimit({-1, 0, 0}, src);
    const double left = impulseLimit({0, 1, 0}, src), right = impulseLimit({0, -1, 0}, src);
    std::printf("dcm source %-9s  forward %5.2f  backward %5.2f  left %5.2f  right %5.2f  N s\n",
                toString(src), fwd, back, left, right);
  }
  // LIPM ankle-strategy bound J* = m ω (x_edge − ξ0), CoM at x = 0.016 (models/README.md)
  std::printf("LIPM J*: forward %.2f backward %.2f sideways %.2f N s\n", m * omega * (0.13 - 0.016),
              m * omega * (0.09 + 0.016), m * omega * 0.16);
}

TEST(LegOdometry, AnchoredCoMEqualsMujocoWithExactInputs) {
  HarnessConfig c = config();
  c.imu = imu_presets::ideal();
  c.encoders = encoder_presets::ideal();
  c.force_torque = ft_presets::ideal();
  c.robot.base_orientation = ow::BaseOrientationSource::kImu;  // the exact IMU attitude
  c.pushes = {Push::fromImpulse("pelvis", {15.0, 0.0, 0.0}, 0.2, 0.1)};
  Harness h(c);
  double worst_p = 0.0, worst_v = 0.0;
  for (int k = 0; k < 500; ++k) {
    const StepRecord& r = h.step();
    if (k < 10) continue;
    worst_p = std::max(worst_p, (r.raw_com - r.truth.com).norm());
    if (k > 200) worst_v = std::max(worst_v, (r.raw_com_velocity - r.truth.com_velocity).norm());
  }
  // exact joints and attitude: only the soles' contact penetration (0.5 mm standing) and their
  // creep under the push (measured 0.8 mm in all) separate the anchored CoM from MuJoCo's; the
  // velocity uses finite-difference joint rates (O(dt) lag at 1 kHz) and feet assumed at rest
  EXPECT_LT(worst_p, 1.5e-3);
  EXPECT_LT(worst_v, 0.02);
}

}  // namespace
}  // namespace ow::sim

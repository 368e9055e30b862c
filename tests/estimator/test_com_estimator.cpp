// CoM estimator: LIPM closed forms, accuracy on a synthetic push, and every bad input of the
// DESIGN.md table.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "ow/estimator/chi_squared.hpp"
#include "ow/estimator/com_estimator.hpp"
#include "ow/estimator/com_module.hpp"
#include "synthetic_lipm.hpp"

namespace {

using ow::ComEstimator;
using ow::ComEstimatorConfig;
using ow::ComEstimatorModel;
using ow::ComInput;
using ow::UpdateFlag;
using ow::UpdateStatus;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

ComEstimatorConfig configFor(const ow::synthetic::LipmScenario& s) {
  ComEstimatorConfig c;
  c.nominal_com_height = s.com_height;
  c.gravity = s.gravity;
  c.M_p_I = s.M_p_I;
  return c;
}

// A robot standing still at (0, 0, 0.85) with an IMU at rest, stamped t.
ComInput standing(double t) {
  ComInput in;
  in.stamp = t;
  in.W_T_M = ow::makeTransform(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.0, 0.0, 0.85));
  in.imu.linear_acceleration = Eigen::Vector3d(0.0, 0.0, 9.81);
  return in;
}

bool stateFinite(const ComEstimator& e) {
  const ow::ComEstimate& o = e.estimate();
  return o.pose.allFinite() && o.twist.allFinite() && o.dcm.allFinite() &&
         o.dcm_velocity.allFinite() && o.dcm_covariance.allFinite() &&
         o.pose_covariance.allFinite() && o.twist_covariance.allFinite() &&
         e.axisCovariance(0).allFinite() && e.axisCovariance(1).allFinite() &&
         e.axisCovariance(2).allFinite();
}

class WarmEstimator : public ::testing::Test {
 protected:
  void SetUp() override {
    for (int k = 0; k < 500; ++k) {
      const UpdateStatus st = est.update(standing(t()));
      ASSERT_TRUE(k == 0 ? st.has(UpdateFlag::kInitialized) : st.clean()) << k;
      ++tick;
    }
  }
  double t() const { return tick * 1e-3; }
  ComEstimatorModel model{ComEstimatorConfig{}};
  ComEstimator est{model};
  int tick = 0;
};

}  // namespace

// --- LIPM closed forms --------------------------------------------------------------------------

// A free LIPM with a known, constant CoP p and ideal sensors: the estimated DCM must follow
// ξ(t) = p + (ξ₀ − p) e^{ωt} and obey ζ̇ = ω(ζ − p).
TEST(ComEstimatorLipm, DcmFollowsClosedFormWithKnownCop) {
  ow::synthetic::LipmScenario s;
  s.pushes.clear();
  s.sway_amplitude = 0.0;
  s.use_fixed_cop = true;
  s.fixed_cop = {0.03, -0.01};
  s.initial_com = {0.035, -0.012};  // ξ₀ − p = (5, −2) mm, grows e^{ω·1 s} ≈ 30×
  s.duration = 1.0;
  s = s.ideal();
  const auto run = ow::synthetic::simulate(s);
  const double omega = std::sqrt(s.gravity / s.com_height);
  const Eigen::Vector2d xi0 = s.initial_com;  // at rest: ξ₀ = x₀
  auto worst = [&](double accel_input_cutoff_hz, double& worst_closed, double& worst_dynamics) {
    ComEstimatorConfig c = configFor(s);
    c.accel_input_cutoff_hz = accel_input_cutoff_hz;
    const ComEstimatorModel model(c);
    ComEstimator est(model);
    worst_closed = worst_dynamics = 0.0;
    for (const auto& smp : run) {
      est.update(smp.input);
      const Eigen::Vector2d xi_closed = s.fixed_cop + (xi0 - s.fixed_cop) * std::exp(omega * smp.t);
      const Eigen::Vector2d zeta = est.estimate().dcm.head<2>();
      const Eigen::Vector2d zeta_dot = est.estimate().dcm_velocity.head<2>();
      const double scale = (xi_closed - s.fixed_cop).norm();
      worst_closed = std::max(worst_closed, (zeta - xi_closed).norm() / scale);
      worst_dynamics = std::max(worst_dynamics,
                                (zeta_dot - omega * (zeta - s.fixed_cop)).norm() / (omega * scale));
    }
  };
  double closed = 0.0, dynamics = 0.0;
  // the filter's equations, without the input low-pass: what remains with ideal sensors is the
  // one-step hold of the IMU acceleration over 1 ms (relative O(ωT) ≈ 3e-3 per step, averaged
  // out by the exact kinematic position): 1e-3
  worst(0.0, closed, dynamics);
  EXPECT_LT(closed, 1e-3);
  EXPECT_LT(dynamics, 1e-3);
  // the default 30 Hz two-pole input low-pass delays the acceleration by 2/(2π·30 Hz) = 10.6 ms:
  // the DCM velocity's acceleration part is then off by up to ωτ ≈ 3.6e-2 relative, the DCM
  // itself (held by the exact kinematic position) by far less
  worst(ComEstimatorConfig{}.accel_input_cutoff_hz, closed, dynamics);
  std::printf("LIPM with the default input low-pass: DCM %.2e, DCM dynamics %.2e relative\n",
              closed, dynamics);
  EXPECT_LT(closed, 1e-2);
  EXPECT_LT(dynamics, 3.6e-2);
}

// The same check must fail when the DCM sign is the seed's misprint (x − bẋ): a negative control
// of the test itself, computed from the estimator's own position and velocity.
TEST(ComEstimatorLipm, ConvergentComponentDoesNotMatch) {
  ow::synthetic::LipmScenario s;
  s.pushes.clear();
  s.sway_amplitude = 0.0;
  s.use_fixed_cop = true;
  s.fixed_cop = {0.03, 0.0};
  s.initial_com = {0.035, 0.0};
  s.duration = 1.0;
  s = s.ideal();
  const auto run = ow::synthetic::simulate(s);
  const ComEstimatorModel model(configFor(s));
  ComEstimator est(model);
  const double omega = std::sqrt(s.gravity / s.com_height);
  for (const auto& smp : run) est.update(smp.input);
  const ow::ComEstimate& o = est.estimate();
  const double b = o.dcm_time_constant;
  const double convergent = o.pose.x() - b * o.twist.x();
  const double closed = s.fixed_cop.x() + 0.005 * std::exp(omega * run.back().t);
  EXPECT_NEAR(o.dcm.x(), closed, 1e-3 * 0.005 * std::exp(omega * run.back().t));
  EXPECT_GT(std::abs(convergent - closed), 0.1);
}

TEST(ComEstimatorLipm, TimeConstantIsSqrtHeightOverGravity) {
  ComEstimatorConfig c;
  c.dcm_height_mode = ow::DcmHeightMode::kNominal;
  c.nominal_com_height = 0.8;
  c.gravity = 9.81;
  const ComEstimatorModel model(c);
  ComEstimator est(model);
  est.update(standing(0.0));
  EXPECT_DOUBLE_EQ(est.estimate().dcm_time_constant, std::sqrt(0.8 / 9.81));
}

// --- accuracy on the synthetic push (the demo's figures) ----------------------------------------

// Datasheet-grade noise: the estimated DCM's RMS error must be at least 3× lower than the raw
// kinematic DCM with a lag of at most 5 ms (issue target). Three seeds, so one lucky draw
// cannot pass it.
TEST(ComEstimatorAccuracy, SyntheticPushBeatsRawKinematics) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    ow::synthetic::LipmScenario s;
    s.seed = seed;
    const auto run = ow::synthetic::simulate(s);
    const ComEstimatorModel model(configFor(s));
    ComEstimator est(model);
    const double b = std::sqrt(s.com_height / s.gravity);
    std::vector<Eigen::Vector2d> truth, estimated, raw;
    for (const auto& smp : run) {
      est.update(smp.input);
      truth.push_back((smp.com + b * smp.com_velocity).head<2>());
      estimated.push_back(est.estimate().dcm.head<2>());
      raw.push_back(
          (smp.input.W_T_M.topRightCorner<3, 1>() + b * smp.input.W_v_M.head<3>()).head<2>());
    }
    const auto e = ow::synthetic::dcmError(estimated, truth, s.period, 500);
    const auto r = ow::synthetic::dcmError(raw, truth, s.period, 500);
    EXPECT_GE(r.rmse / e.rmse, 3.0) << "seed " << seed;
    EXPECT_LE(std::abs(e.lag), 0.005) << "seed " << seed;
  }
}

// The accelerometer bias is observable through the kinematic position: after 20 s standing with
// a swaying pelvis, the estimate is within 0.02 m/s² (2 mg, a tenth of BMI088's ±20 mg offset)
// of the true bias.
TEST(ComEstimatorAccuracy, AccelerometerBiasIsEstimated) {
  ow::synthetic::LipmScenario s;
  s.pushes.clear();
  s.duration = 20.0;
  const auto run = ow::synthetic::simulate(s);
  const ComEstimatorModel model(configFor(s));
  ComEstimator est(model);
  for (const auto& smp : run) est.update(smp.input);
  EXPECT_LT((est.estimate().accel_bias - s.accel_bias).norm(), 0.02)
      << est.estimate().accel_bias.transpose();
}

// --- the reported covariance ---------------------------------------------------------------------

// unmodeled_accel_relative_density enters the reported covariances only: on the synthetic push
// the estimates are bit-identical with and without it; without it the reported covariance is the
// filter's own, with it larger, and larger where the robot accelerates than where it stands
TEST(ComEstimatorCovariance, ReportedCovarianceKeepsTheGainAndGrowsWithTheAcceleration) {
  ow::synthetic::LipmScenario s;
  const auto run = ow::synthetic::simulate(s);
  ComEstimatorConfig plain = configFor(s);
  plain.unmodeled_accel_relative_density = 0.0;
  ComEstimatorConfig fuller = plain;
  fuller.unmodeled_accel_relative_density = 0.1;
  const ComEstimatorModel plain_model(plain), fuller_model(fuller);
  ComEstimator a(plain_model), b(fuller_model);
  double excess_max = 0.0, excess_quiet = kInf;
  for (const auto& smp : run) {
    a.update(smp.input);
    b.update(smp.input);
    ASSERT_EQ(a.estimate().dcm, b.estimate().dcm);
    ASSERT_EQ(a.estimate().pose, b.estimate().pose);
    for (int i = 0; i < 3; ++i) {
      ASSERT_EQ(a.reportedAxisCovariance(i), a.axisCovariance(i));
      ASSERT_EQ(b.axisCovariance(i), a.axisCovariance(i));
      ASSERT_GE(b.reportedAxisCovariance(i)(1, 1), b.axisCovariance(i)(1, 1));
    }
    const double excess = b.estimate().dcm_covariance(0, 0) / a.estimate().dcm_covariance(0, 0);
    ASSERT_TRUE(std::isfinite(excess));
    excess_max = std::max(excess_max, excess);
    excess_quiet = std::min(excess_quiet, excess);
  }
  EXPECT_GT(excess_max, 1.5);
  EXPECT_LT(excess_quiet, 1.2);
}

// --- bad inputs (DESIGN.md table) ----------------------------------------------------------------

TEST_F(WarmEstimator, NanPositionComponentIsLeftOutOthersUsed) {
  // x is NaN while y reports a 0.2 mm step (2σ of the kinematic position, inside the gate): y
  // must move toward it, x must stay put
  for (int k = 0; k < 50; ++k) {
    ComInput in = standing(t());
    in.W_T_M(0, 3) = kNaN;
    in.W_T_M(1, 3) = 0.0002;
    const UpdateStatus st = est.update(in);
    ++tick;
    ASSERT_TRUE(st.has(UpdateFlag::kPositionNonFinite));
    ASSERT_TRUE(st.accepted());
  }
  EXPECT_TRUE(stateFinite(est));
  EXPECT_GT(est.estimate().pose.y(), 0.0001);
  EXPECT_LT(std::abs(est.estimate().pose.x()), 1e-4);
}

TEST_F(WarmEstimator, InfVelocityIsLeftOut) {
  ComInput in = standing(t());
  in.W_v_M(2) = kInf;
  const UpdateStatus st = est.update(in);
  EXPECT_TRUE(st.has(UpdateFlag::kVelocityNonFinite));
  EXPECT_FALSE(st.has(UpdateFlag::kPositionNonFinite));
  EXPECT_TRUE(stateFinite(est));
}

TEST_F(WarmEstimator, NanAccelerometerPredictsWithLastGoodSample) {
  ComInput in = standing(t());
  in.imu.linear_acceleration.y() = kNaN;
  const UpdateStatus st = est.update(in);
  EXPECT_TRUE(st.has(UpdateFlag::kImuAccelRejected));
  EXPECT_TRUE(stateFinite(est));
  EXPECT_LT(est.estimate().twist.head<3>().norm(), 1e-3);
}

TEST_F(WarmEstimator, NanGyroIsRejected) {
  ComInput in = standing(t());
  in.imu.angular_velocity.x() = kNaN;
  const UpdateStatus st = est.update(in);
  EXPECT_TRUE(st.has(UpdateFlag::kImuGyroRejected));
  EXPECT_TRUE(stateFinite(est));
}

TEST_F(WarmEstimator, QuaternionNearUnitIsNormalized) {
  ComInput in = standing(t());
  in.imu.orientation = ow::Quaternion(1.02, 0.0, 0.0, 0.0);
  const UpdateStatus st = est.update(in);
  EXPECT_TRUE(st.has(UpdateFlag::kImuOrientationNormalized));
  EXPECT_FALSE(st.has(UpdateFlag::kImuOrientationRejected));
  EXPECT_TRUE(stateFinite(est));
}

TEST_F(WarmEstimator, QuaternionFarFromUnitOrZeroIsRejected) {
  for (const ow::Quaternion q :
       {ow::Quaternion(0, 0, 0, 0), ow::Quaternion(2, 0, 0, 0), ow::Quaternion(kNaN, 0, 0, 0)}) {
    ComInput in = standing(t());
    in.imu.orientation = q;
    const UpdateStatus st = est.update(in);
    ++tick;
    EXPECT_TRUE(st.has(UpdateFlag::kImuOrientationRejected));
    EXPECT_TRUE(stateFinite(est));
  }
}

TEST_F(WarmEstimator, NonOrthonormalPoseRotationIsRejected) {
  ComInput in = standing(t());
  in.W_T_M(0, 0) = 1.5;
  const UpdateStatus st = est.update(in);
  EXPECT_TRUE(st.has(UpdateFlag::kPoseRotationRejected));
  EXPECT_TRUE(stateFinite(est));
}

TEST_F(WarmEstimator, RepeatedOrEarlierTimestampIsRejectedAndChangesNothing) {
  const ow::ComEstimate before = est.estimate();
  for (double stamp : {t() - 1e-3, t() - 0.5}) {
    ComInput in = standing(stamp);
    in.W_T_M(0, 3) = 0.3;  // would move the estimate if used
    const UpdateStatus st = est.update(in);
    EXPECT_TRUE(st.has(UpdateFlag::kTimestampNotIncreasing));
    EXPECT_FALSE(st.accepted());
    EXPECT_EQ(est.estimate().pose, before.pose);
    EXPECT_EQ(est.estimate().dcm, before.dcm);
  }
}

TEST_F(WarmEstimator, NanTimestampIsRejected) {
  const UpdateStatus st = est.update(standing(kNaN));
  EXPECT_TRUE(st.has(UpdateFlag::kTimestampInvalid));
  EXPECT_FALSE(st.accepted());
}

TEST_F(WarmEstimator, TimestampJumpIsPredictedOverAndFlagged) {
  tick += 50;  // 50 ms gap: above max_period (20 ms), below reset_timeout (200 ms)
  const UpdateStatus st = est.update(standing(t()));
  EXPECT_TRUE(st.has(UpdateFlag::kTimestampJump));
  EXPECT_FALSE(st.has(UpdateFlag::kReset));
  EXPECT_TRUE(stateFinite(est));
}

TEST_F(WarmEstimator, GapBeyondTimeoutResetsFromMeasurements) {
  tick += 1000;  // 1 s gap
  ComInput in = standing(t());
  in.W_T_M(0, 3) = 0.1;
  const UpdateStatus st = est.update(in);
  EXPECT_TRUE(st.has(UpdateFlag::kTimestampJump));
  EXPECT_TRUE(st.has(UpdateFlag::kReset));
  EXPECT_DOUBLE_EQ(est.estimate().pose.x(), 0.1);
}

TEST_F(WarmEstimator, OutlierIsGatedThenRepeatedOutliersReset) {
  const int limit = model.config().max_consecutive_rejections;
  for (int k = 0; k < limit; ++k) {
    ComInput in = standing(t());
    in.W_T_M(0, 3) = 0.2;  // 20 cm jump: far outside the gate
    const UpdateStatus st = est.update(in);
    ++tick;
    ASSERT_TRUE(st.has(UpdateFlag::kPositionGated)) << k;
    if (k + 1 < limit) {
      ASSERT_FALSE(st.has(UpdateFlag::kReset)) << k;
      ASSERT_LT(std::abs(est.estimate().pose.x()), 1e-3) << k;
    } else {
      EXPECT_TRUE(st.has(UpdateFlag::kReset));
      EXPECT_DOUBLE_EQ(est.estimate().pose.x(), 0.2);
    }
  }
  EXPECT_TRUE(stateFinite(est));
}

// A kinematics frame moved by a known amount (a re-anchored foot put on the floor): translate()
// moves the estimate with it, so the jumped kinematics are neither gated nor taken for motion,
// and the filter goes on as an untranslated one fed the unshifted kinematics, shifted.
TEST_F(WarmEstimator, TranslateMovesTheEstimateWithTheKinematicsFrame) {
  ComEstimator twin(model);
  for (int k = 0; k < 500; ++k) twin.update(standing(1e-3 * k));
  ASSERT_EQ(twin.estimate().pose, est.estimate().pose);
  const Eigen::Vector3d d(0.0, 0.0, -0.014);  // far outside the position gate
  const Eigen::Vector3d before = est.estimate().pose.head<3>();
  est.translate(d);
  EXPECT_LT((est.estimate().pose.head<3>() - before - d).norm(), 1e-15);
  for (int k = 0; k < 200; ++k) {
    ComInput shifted = standing(t()), plain = standing(t());
    shifted.W_T_M.topRightCorner<3, 1>() += d;
    const UpdateStatus st = est.update(shifted);
    ++tick;
    ASSERT_TRUE(st.clean()) << k;
    twin.update(plain);
    ASSERT_LT((est.estimate().pose.head<3>() - twin.estimate().pose.head<3>() - d).norm(), 1e-12);
    ASSERT_LT((est.estimate().dcm - twin.estimate().dcm - d).norm(), 1e-9) << k;
    ASSERT_LT((est.estimate().twist - twin.estimate().twist).norm(), 1e-12) << k;
  }
  // not finite: ignored
  const ow::ComEstimate kept = est.estimate();
  est.translate(Eigen::Vector3d(kNaN, 0.0, 0.0));
  EXPECT_EQ(est.estimate().pose, kept.pose);
  EXPECT_TRUE(stateFinite(est));
}

// Between the gate and gate × gate_downweight_factor a position is used with its noise inflated
// so that its NIS sits on the gate: the state moves toward it, by less than an ordinary update,
// and by exactly what the Kalman gain of the inflated noise gives.
TEST_F(WarmEstimator, ModerateOutlierIsDownweightedNotRejected) {
  const ComEstimatorConfig& c = model.config();
  const double gate1 = ow::chiSquaredQuantile(c.gate_probability, 1);
  // innovation covariance of x before the tick: P(0,0) predicted + R
  const double r = c.kinematic_position_stddev * c.kinematic_position_stddev;
  // an x offset that puts the x innovation at 10× the gate in NIS (the other axes near zero)
  const double s_guess = est.axisCovariance(0)(0, 0) + r;
  const double dx = std::sqrt(10.0 * gate1 * s_guess);
  ComInput in = standing(t());
  const double x_before = est.estimate().pose.x();
  in.W_T_M(0, 3) += dx;
  const UpdateStatus st = est.update(in);
  ++tick;
  EXPECT_TRUE(st.has(UpdateFlag::kPositionDownweighted));
  EXPECT_FALSE(st.has(UpdateFlag::kPositionGated));
  EXPECT_FALSE(st.has(UpdateFlag::kReset));
  const double moved = est.estimate().pose.x() - x_before;
  // used: it moved toward the measurement, but by well under the full-weight share (gain of an
  // inflated S ≈ 10 S is about a tenth of the ordinary one)
  EXPECT_GT(moved, 0.0);
  EXPECT_LT(moved, 0.5 * dx);
  // 1 = the old hard gate: the same offset is rejected
  ComEstimatorConfig hard = c;
  hard.gate_downweight_factor = 1.0;
  const ComEstimatorModel hard_model(hard);
  ComEstimator hard_est(hard_model);
  for (int k = 0; k < 500; ++k) hard_est.update(standing(k * 1e-3));
  ComInput in2 = standing(0.5);
  in2.W_T_M(0, 3) += dx;
  EXPECT_TRUE(hard_est.update(in2).has(UpdateFlag::kPositionGated));
  EXPECT_TRUE(stateFinite(est));
}

TEST(ComEstimatorBadInput, NotInitializedUntilAValidTick) {
  const ComEstimatorModel model{ComEstimatorConfig{}};
  ComEstimator est(model);
  ComInput in = standing(0.0);
  in.W_T_M(2, 3) = kNaN;
  UpdateStatus st = est.update(in);
  EXPECT_TRUE(st.has(UpdateFlag::kNotInitialized));
  EXPECT_FALSE(est.initialized());
  st = est.update(standing(1e-3));
  EXPECT_TRUE(st.has(UpdateFlag::kInitialized));
  EXPECT_TRUE(est.initialized());
}

TEST(ComEstimatorBadInput, DcmHeightFallsBackWhenCoMBelowSupport) {
  ComEstimatorConfig c;
  c.dcm_height_mode = ow::DcmHeightMode::kFilteredHeight;
  c.support_height = 1.0;  // above the CoM at 0.85
  const ComEstimatorModel model(c);
  ComEstimator est(model);
  const UpdateStatus st = est.update(standing(0.0));
  EXPECT_TRUE(st.has(UpdateFlag::kDcmHeightFallback));
  EXPECT_DOUBLE_EQ(est.estimate().dcm_time_constant, std::sqrt(c.nominal_com_height / c.gravity));
}

TEST(ComEstimatorBadInput, FilteredHeightModeUsesCoMHeight) {
  ComEstimatorConfig c;
  c.dcm_height_mode = ow::DcmHeightMode::kFilteredHeight;
  c.support_height = 0.05;
  const ComEstimatorModel model(c);
  ComEstimator est(model);
  est.update(standing(0.0));
  EXPECT_NEAR(est.estimate().dcm_time_constant, std::sqrt(0.80 / c.gravity), 1e-12);
}

// The default: the DCM's b from the filtered CoM height (not from the kinematic or the nominal
// one). A CoM moving at (0.4, −0.3, 0.2) m/s from 0.75 m (0.79 m at the end), nominal 0.87 m:
// ζ = c + √(c_z/g) ċ with c and ċ the estimator's own state, to rounding (1e-15 s on b, 1e-12 m
// on ζ); with the nominal b ζ would differ by (√(0.87/g) − √(0.79/g))·|ċ| ≈ 7.6 mm, which the
// test requires to be over 5 mm.
TEST(ComEstimatorDcmHeight, FilteredHeightIsTheDefaultAndUsesTheFilteredCoMZ) {
  ComEstimatorConfig c;
  c.nominal_com_height = 0.87;
  EXPECT_EQ(c.dcm_height_mode, ow::DcmHeightMode::kFilteredHeight);
  const ComEstimatorModel model(c);
  ComEstimator est(model);
  const Eigen::Vector3d v(0.4, -0.3, 0.2);
  UpdateStatus st;
  for (int k = 0; k < 200; ++k) {
    const double t = k * 1e-3;
    ComInput in = standing(t);
    in.W_T_M.topRightCorner<3, 1>() = Eigen::Vector3d(0.0, 0.0, 0.75) + v * t;
    in.W_v_M.head<3>() = v;
    st = est.update(in);
    ASSERT_FALSE(st.has(UpdateFlag::kDcmHeightFallback)) << k;
  }
  const ow::ComEstimate& o = est.estimate();
  const Eigen::Vector3d com = o.pose.head<3>(), vel = o.twist.head<3>();
  const double b = std::sqrt(com.z() / c.gravity);
  EXPECT_NEAR(o.dcm_time_constant, b, 1e-15);
  EXPECT_LT((o.dcm - (com + b * vel)).norm(), 1e-12);
  const double b_nominal = std::sqrt(c.nominal_com_height / c.gravity);
  EXPECT_GT((o.dcm - (com + b_nominal * vel)).norm(), 5e-3);
}

// Implausible heights fall back to the nominal b and say so (kDcmHeightFallback): the CoM at
// 0.85 m is beyond dcm_height_tolerance (0.5) of a nominal 0.5 m (at most 0.75 m) and of 1.8 m
// (at least 0.9 m), inside it for 0.6 m (0.3-0.9 m); a NaN support height cannot be configured
// (validate), a tolerance of 0.2 puts 0.85 m beyond a nominal 0.6 m.
TEST(ComEstimatorDcmHeight, ImplausibleHeightFallsBackToNominalFlagged) {
  struct Case {
    double nominal, tolerance;
    bool fallback;
  };
  for (const Case& k : {Case{0.5, 0.5, true}, Case{1.8, 0.5, true}, Case{0.6, 0.5, false},
                        Case{0.6, 0.2, true}, Case{0.85, 0.01, false}}) {
    ComEstimatorConfig c;
    c.nominal_com_height = k.nominal;
    c.dcm_height_tolerance = k.tolerance;
    const ComEstimatorModel model(c);
    ComEstimator est(model);
    UpdateStatus st;
    for (int i = 0; i < 10; ++i) st = est.update(standing(i * 1e-3));
    SCOPED_TRACE("nominal " + std::to_string(k.nominal) + ", tolerance " +
                 std::to_string(k.tolerance));
    EXPECT_EQ(st.has(UpdateFlag::kDcmHeightFallback), k.fallback);
    const double b = k.fallback ? std::sqrt(k.nominal / c.gravity)
                                : std::sqrt(est.estimate().pose.z() / c.gravity);
    EXPECT_NEAR(est.estimate().dcm_time_constant, b, 1e-15);
  }
  ComEstimatorConfig c;
  for (const double bad : {0.0, -0.1, 1.5, kNaN}) {
    c.dcm_height_tolerance = bad;
    EXPECT_NE(c.validate().find("dcm_height_tolerance"), std::string::npos) << bad;
  }
}

// The DCM covariance carries the height's share: ζ = c + b(c_z) ċ, so ∂ζ/∂c_z = ∂b/∂c_z · ċ
// beside ∂ζ_i/∂[c_i, ċ_i] = [1, b]. Against J P Jᵀ with J by central differences of that
// formula over the estimator's own state (step 1e-6: the formula is smooth, the difference errs
// by O(h²) ≈ 1e-13 relative) and P its three axes' covariances: 1e-7 relative. The coupling
// cov(ζ_x, ζ_z), zero with a nominal b, must be there; in kNominal it is not.
TEST(ComEstimatorDcmHeight, DcmCovarianceIncludesTheHeightJacobian) {
  for (const auto mode : {ow::DcmHeightMode::kFilteredHeight, ow::DcmHeightMode::kNominal}) {
    ComEstimatorConfig c;
    c.dcm_height_mode = mode;
    c.kinematic_position_stddev = 0.01;  // a height uncertainty large enough to see
    const ComEstimatorModel model(c);
    ComEstimator est(model);
    const Eigen::Vector3d v(0.6, -0.4, 0.1);
    for (int k = 0; k < 100; ++k) {
      ComInput in = standing(k * 1e-3);
      in.W_T_M.topRightCorner<3, 1>() = Eigen::Vector3d(0.0, 0.0, 0.85) + v * (k * 1e-3);
      in.W_v_M.head<3>() = v;
      est.update(in);
    }
    const ow::ComEstimate& o = est.estimate();
    // ζ(x) for the stacked state x = [c_x, ċ_x, bias_x, c_y, …]
    Eigen::Matrix<double, 9, 1> x;
    for (int i = 0; i < 3; ++i) x.segment<3>(3 * i) = Eigen::Vector3d(o.pose(i), o.twist(i), 0.0);
    const auto zeta = [&](const Eigen::Matrix<double, 9, 1>& s) {
      const double b = mode == ow::DcmHeightMode::kNominal
                           ? std::sqrt(c.nominal_com_height / c.gravity)
                           : std::sqrt((s(6) - c.support_height) / c.gravity);
      return Eigen::Vector3d(s(0) + b * s(1), s(3) + b * s(4), s(6) + b * s(7));
    };
    Eigen::Matrix<double, 3, 9> J;
    for (int j = 0; j < 9; ++j) {
      Eigen::Matrix<double, 9, 1> dx = Eigen::Matrix<double, 9, 1>::Zero();
      dx(j) = 1e-6;
      J.col(j) = (zeta(x + dx) - zeta(x - dx)) / 2e-6;
    }
    Eigen::Matrix<double, 9, 9> P = Eigen::Matrix<double, 9, 9>::Zero();
    for (int i = 0; i < 3; ++i) P.block<3, 3>(3 * i, 3 * i) = est.axisCovariance(i);
    const Eigen::Matrix3d expected = J * P * J.transpose();
    SCOPED_TRACE(mode == ow::DcmHeightMode::kNominal ? "nominal" : "filtered height");
    EXPECT_LT((o.dcm_covariance - expected).norm(), 1e-7 * expected.norm());
    if (mode == ow::DcmHeightMode::kFilteredHeight) {
      EXPECT_GT(std::abs(o.dcm_covariance(0, 2)),
                1e-3 * std::sqrt(expected(0, 0) * expected(2, 2)));
    } else {
      EXPECT_EQ(o.dcm_covariance(0, 2), 0.0);
    }
  }
}

TEST(ComEstimatorConfigTest, EveryBadSettingIsNamed) {
  struct Case {
    const char* field;
    void (*apply)(ComEstimatorConfig&);
  };
  const Case cases[] = {
      {"accel_noise_density", [](ComEstimatorConfig& c) { c.accel_noise_density = -1.0; }},
      {"gyro_noise_density", [](ComEstimatorConfig& c) { c.gyro_noise_density = 0.0; }},
      {"kinematic_position_stddev", [](ComEstimatorConfig& c) { c.kinematic_position_stddev = 0; }},
      {"kinematic_velocity_stddev",
       [](ComEstimatorConfig& c) { c.kinematic_velocity_stddev = kNaN; }},
      {"nominal_com_height", [](ComEstimatorConfig& c) { c.nominal_com_height = 0.0; }},
      {"nominal_com_height", [](ComEstimatorConfig& c) { c.nominal_com_height = -0.8; }},
      {"gravity", [](ComEstimatorConfig& c) { c.gravity = 0.0; }},
      {"gate_probability", [](ComEstimatorConfig& c) { c.gate_probability = 1.0; }},
      {"max_consecutive_rejections",
       [](ComEstimatorConfig& c) { c.max_consecutive_rejections = 0; }},
      {"M_q_I", [](ComEstimatorConfig& c) { c.M_q_I = ow::Quaternion(2, 0, 0, 0); }},
      {"max_period", [](ComEstimatorConfig& c) { c.max_period = 1e-4; }},
      {"accel_bias_random_walk", [](ComEstimatorConfig& c) { c.accel_bias_random_walk = -1; }},
  };
  for (const Case& k : cases) {
    ComEstimatorConfig c;
    k.apply(c);
    EXPECT_NE(c.validate().find(k.field), std::string::npos) << k.field << ": " << c.validate();
    EXPECT_THROW(ComEstimatorModel{c}, std::invalid_argument) << k.field;
  }
  EXPECT_EQ(ComEstimatorConfig{}.validate(), "");
}

// --- the module and the public types -------------------------------------------------------------

TEST(ComModuleTest, RealUsesImuCommandedDoesNot) {
  ow::ComModule module{ow::ComModuleConfig{}};
  EXPECT_TRUE(module.real().model().config().use_imu);
  EXPECT_FALSE(module.commanded().model().config().use_imu);
  // both robots' DCMs follow their own CoM height (com_estimator_config.hpp: the commanded
  // posture's height for the commanded robot)
  EXPECT_EQ(module.commanded().model().config().dcm_height_mode,
            ow::DcmHeightMode::kFilteredHeight);
  // the commanded CoM moves 1 cm while the IMU says the real robot is at rest
  for (int k = 0; k < 300; ++k) {
    const double t = k * 1e-3;
    ow::HomogeneousTransformation Tc = standing(t).W_T_M;
    Tc(0, 3) = 0.01;
    const auto out = module.update(t, standing(t).W_T_M, ow::CartesianVelocity::Zero(), Tc,
                                   ow::CartesianVelocity::Zero(), standing(t).imu);
    ASSERT_NE(out.real, nullptr);
    ASSERT_NE(out.commanded, nullptr);
  }
  EXPECT_NEAR(module.commanded().estimate().pose.x(), 0.01, 1e-4);
  EXPECT_NEAR(module.real().estimate().pose.x(), 0.0, 1e-4);
}

TEST(PublicTypes, QuaternionIsWxyzInConstructionAndStorage) {
  const ow::Quaternion q(0.1, 0.2, 0.3, 0.4);
  EXPECT_EQ(q.w, 0.1);
  EXPECT_EQ(q.x, 0.2);
  EXPECT_EQ(q.wxyz(), Eigen::Vector4d(0.1, 0.2, 0.3, 0.4));
  const Eigen::Quaterniond e = q.toEigen();
  EXPECT_EQ(e.w(), 0.1);
  EXPECT_EQ(e.z(), 0.4);
  ow::ImuSensor s;
  s.linear_acceleration = {1, 2, 3};
  s.orientation = q;
  s.angular_velocity = {8, 9, 10};
  Eigen::Matrix<double, 10, 1> v;
  v << 1, 2, 3, 0.1, 0.2, 0.3, 0.4, 8, 9, 10;
  EXPECT_EQ(s.asVector(), v);
  EXPECT_EQ(ow::ImuSensor::fromVector(v).orientation.wxyz(), q.wxyz());
}

TEST(PublicTypes, RollPitchYawRoundTrip) {
  const Eigen::Vector3d rpy(0.3, -0.4, 2.0);
  const Eigen::Matrix3d R = ow::rotationFromRollPitchYaw(rpy);
  EXPECT_LT((ow::rollPitchYaw(R) - rpy).norm(), 1e-12);
  // ZYX: R = Rz(yaw) Ry(pitch) Rx(roll)
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(2.0, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(-0.4, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  EXPECT_LT((R - expected).norm(), 1e-12);
}

TEST(PublicTypes, StatusDescribesItsFlags) {
  UpdateStatus st;
  char buf[128];
  EXPECT_STREQ(ow::describe(st, buf, sizeof buf), "ok");
  st.set(UpdateFlag::kPositionGated);
  st.set(UpdateFlag::kReset);
  EXPECT_STREQ(ow::describe(st, buf, sizeof buf), "reset,position_gated");
  EXPECT_TRUE(st.anyRejected());
  EXPECT_FALSE(st.clean());
  // round trip through bits(), as a record stores it
  EXPECT_EQ(UpdateStatus(st.bits()).bits(), st.bits());
}

// kinematicsDoubted(): exactly the four flags of a kinematic group gated or down-weighted
TEST(PublicTypes, StatusKinematicsDoubtedByTheFourGateFlags) {
  for (int bit = 0; bit < 20; ++bit) {
    UpdateStatus st(1u << bit);
    const auto f = static_cast<UpdateFlag>(1u << bit);
    const bool gate_flag = f == UpdateFlag::kPositionGated || f == UpdateFlag::kVelocityGated ||
                           f == UpdateFlag::kPositionDownweighted ||
                           f == UpdateFlag::kVelocityDownweighted;
    EXPECT_EQ(st.kinematicsDoubted(), gate_flag) << ow::toString(f);
  }
  EXPECT_FALSE(UpdateStatus().kinematicsDoubted());
}

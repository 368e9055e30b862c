// CoM estimator: samples that are finite but cannot be measurements, and the recovery from
// faults the gate alone does not undo (issue 17). Each case was measured on the estimator before
// these checks (noted per test): it broke the state for good or for seconds.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <string>

#include "ow/estimator/com_estimator.hpp"
#include "synthetic_lipm.hpp"

namespace {

using ow::ComEstimator;
using ow::ComEstimatorConfig;
using ow::ComEstimatorModel;
using ow::ComInput;
using ow::UpdateFlag;
using ow::UpdateStatus;

const Eigen::Vector3d kCom(0.0, 0.0, 0.85);

// A robot standing still at kCom with an IMU at rest, stamped t.
ComInput standing(double t) {
  ComInput in;
  in.stamp = t;
  in.W_T_M = ow::makeTransform(Eigen::Matrix3d::Identity(), kCom);
  in.imu.linear_acceleration = Eigen::Vector3d(0.0, 0.0, 9.81);
  return in;
}

bool outputsFinite(const ComEstimator& e) {
  const ow::ComEstimate& o = e.estimate();
  return o.pose.allFinite() && o.twist.allFinite() && o.dcm.allFinite() &&
         o.dcm_velocity.allFinite() && o.acceleration.allFinite() && o.dcm_covariance.allFinite() &&
         o.dcm_velocity_covariance.allFinite() && o.pose_covariance.allFinite() &&
         o.twist_covariance.allFinite() && e.axisCovariance(0).allFinite() &&
         e.axisCovariance(1).allFinite() && e.axisCovariance(2).allFinite();
}

// angle (rad) between the estimated CoM-frame orientation and the identity (the truth here)
double attitudeError(const ComEstimator& e) {
  return Eigen::Quaterniond::Identity().angularDistance(e.estimate().orientation.toEigen());
}

class Standing : public ::testing::Test {
 protected:
  void SetUp() override { warm(); }
  void warm() {
    for (int k = 0; k < 500; ++k) ASSERT_TRUE(step(standing(t())).accepted());
  }
  double t() const { return tick * 1e-3; }
  UpdateStatus step(const ComInput& in) {
    ++tick;
    return est.update(in);
  }
  // n nominal ticks; the statuses merged
  UpdateStatus nominal(int n) {
    UpdateStatus all;
    for (int k = 0; k < n; ++k) all.merge(step(standing(t())));
    return all;
  }
  double dcmError() const { return (est.estimate().dcm - kCom).norm(); }
  double speed() const { return est.estimate().twist.head<3>().norm(); }

  ComEstimatorModel model{ComEstimatorConfig{}};
  ComEstimator est{model};
  int tick = 0;
};

}  // namespace

// Before: a gyro exponent bit flip (0.01 → 1.4e306) made every later tick a numerical failure,
// the estimate frozen, dcm_velocity and acceleration NaN for 10 000 ticks.
TEST_F(Standing, GyroBitFlipIsRejectedAndLeavesNoTrace) {
  ComInput in = standing(t());
  in.imu.angular_velocity.x() = 1.4e306;
  const UpdateStatus st = step(in);
  EXPECT_TRUE(st.has(UpdateFlag::kImuGyroOutOfRange));
  EXPECT_TRUE(st.accepted());
  EXPECT_TRUE(outputsFinite(est));
  for (int k = 0; k < 2000; ++k) {
    const UpdateStatus s = step(standing(t()));
    ASSERT_TRUE(s.clean()) << k;
  }
  EXPECT_TRUE(outputsFinite(est));
  EXPECT_LT(dcmError(), 1e-4);
}

TEST_F(Standing, AccelerometerBitFlipIsRejected) {
  ComInput in = standing(t());
  in.imu.linear_acceleration.z() = 9.81 * std::pow(2.0, 1000.0);
  EXPECT_TRUE(step(in).has(UpdateFlag::kImuAccelOutOfRange));
  EXPECT_TRUE(nominal(100).clean());
  EXPECT_LT(dcmError(), 1e-4);
}

// Before: 50 rad/s for 1 ms left a 0.05 rad attitude error with orientation_gated set for ever;
// 1000 rad/s a 31 m DCM error.
TEST_F(Standing, GyroSpikesBeyondFullScaleAreNotIntegrated) {
  for (const double rate : {50.0, 1000.0}) {
    ComInput in = standing(t());
    in.imu.angular_velocity = Eigen::Vector3d(rate, 0.0, 0.0);
    EXPECT_TRUE(step(in).has(UpdateFlag::kImuGyroOutOfRange)) << rate;
    EXPECT_LT(attitudeError(est), 1e-4) << rate;
    EXPECT_TRUE(nominal(500).clean()) << rate;
    EXPECT_LT(dcmError(), 1e-4) << rate;
  }
}

// Before: 1e4 m/s² for 1 ms left 10 m/s of velocity error 9 s later.
TEST_F(Standing, AccelerometerSpikeBeyondFullScaleIsNotIntegrated) {
  ComInput in = standing(t());
  in.imu.linear_acceleration.x() = 1e4;
  EXPECT_TRUE(step(in).has(UpdateFlag::kImuAccelOutOfRange));
  EXPECT_TRUE(nominal(100).clean());
  EXPECT_LT(speed(), 1e-4);
}

// A saturated sample (exactly at full scale) is not a measurement of the acceleration either.
TEST_F(Standing, SampleAtFullScaleIsSaturated) {
  ComInput in = standing(t());
  in.imu.linear_acceleration.z() = model.config().accel_full_scale;
  EXPECT_TRUE(step(in).has(UpdateFlag::kImuAccelOutOfRange));
  in = standing(t());
  in.imu.linear_acceleration.z() = std::nextafter(model.config().accel_full_scale, 0.0);
  EXPECT_FALSE(step(in).has(UpdateFlag::kImuAccelOutOfRange));
}

// Before: a time step of 4.9e-324 s made every later tick a numerical failure.
TEST(ComEstimatorPlausibility, TimeStepBelowTheFloorIsRejected) {
  ComEstimatorModel model{ComEstimatorConfig{}};
  ComEstimator est{model};
  ASSERT_TRUE(est.update(standing(0.0)).has(UpdateFlag::kInitialized));
  for (const double stamp : {4.9e-324, 1e-300, 1e-9, 0.5 * model.config().min_period}) {
    const ow::ComEstimate before = est.estimate();
    const UpdateStatus st = est.update(standing(stamp));
    EXPECT_TRUE(st.has(UpdateFlag::kTimestampTooClose)) << stamp;
    EXPECT_FALSE(st.accepted()) << stamp;
    EXPECT_EQ(est.estimate().pose, before.pose) << stamp;
  }
  for (int k = 1; k <= 100; ++k) ASSERT_TRUE(est.update(standing(k * 1e-3)).clean()) << k;
  EXPECT_TRUE(outputsFinite(est));
}

// Before: a 1e300 first sample was taken as the initial state (DCM −inf).
TEST(ComEstimatorPlausibility, ImplausibleFirstSampleDoesNotInitialize) {
  ComEstimatorModel model{ComEstimatorConfig{}};
  ComEstimator est{model};
  ComInput far = standing(0.0);
  far.W_T_M(0, 3) = 1e300;
  UpdateStatus st = est.update(far);
  EXPECT_TRUE(st.has(UpdateFlag::kNotInitialized));
  EXPECT_TRUE(st.has(UpdateFlag::kPositionImplausible));
  ComInput fast = standing(1e-3);
  fast.W_v_M(1) = 1e300;
  st = est.update(fast);
  EXPECT_TRUE(st.has(UpdateFlag::kNotInitialized));
  EXPECT_TRUE(st.has(UpdateFlag::kVelocityImplausible));
  EXPECT_FALSE(est.initialized());
  EXPECT_TRUE(est.update(standing(2e-3)).has(UpdateFlag::kInitialized));
  EXPECT_TRUE(outputsFinite(est));
  EXPECT_LT((est.estimate().dcm - kCom).norm(), 1e-12);
}

TEST_F(Standing, ImplausibleKinematicComponentsAreLeftOut) {
  ComInput in = standing(t());
  in.W_T_M(2, 3) = 1e5;
  in.W_v_M(0) = 50.0;
  const UpdateStatus st = step(in);
  EXPECT_TRUE(st.has(UpdateFlag::kPositionImplausible));
  EXPECT_TRUE(st.has(UpdateFlag::kVelocityImplausible));
  EXPECT_FALSE(st.kinematicsDoubted());  // left out before the gate, not gated
  EXPECT_LT(dcmError(), 1e-4);
}

// Before: a caller's kinematic_covariance was never checked: negative gave the initial P back,
// zero −1e-43 variances.
TEST_F(Standing, CallerCovarianceMustBeSymmetricPositiveDefinite) {
  using Cov = Eigen::Matrix<double, 6, 6>;
  Cov asymmetric = 1e-6 * Cov::Identity();
  asymmetric(0, 3) = 1e-7;
  Cov indefinite = 1e-6 * Cov::Identity();
  indefinite(1, 4) = indefinite(4, 1) = 2e-6;
  Cov partly_nan = 1e-6 * Cov::Identity();
  partly_nan(5, 5) = std::numeric_limits<double>::quiet_NaN();
  // found by fuzz/com_tick (full): 1.8e308 · I passed (symmetric, PD) and the DCM covariance
  // of the state initialized from it overflowed to Inf; a variance beyond max_com_distance² or
  // max_com_speed² is no measurement's
  const Cov huge = std::numeric_limits<double>::max() * Cov::Identity();
  for (const Cov& bad :
       {Cov(-1e-6 * Cov::Identity()), Cov(Cov::Zero()), asymmetric, indefinite, partly_nan, huge}) {
    for (int k = 0; k < 200; ++k) {
      ComInput in = standing(t());
      in.kinematic_covariance = bad;
      ASSERT_TRUE(step(in).has(UpdateFlag::kCovarianceRejected)) << k;
    }
    for (int i = 0; i < 3; ++i) {
      const Eigen::Matrix3d P = est.axisCovariance(i);
      EXPECT_TRUE(P.allFinite());
      EXPECT_GT(P.diagonal().minCoeff(), 0.0);
    }
  }
  // a usable one is used, unflagged
  ComInput in = standing(t());
  in.kinematic_covariance = 1e-8 * Cov::Identity();
  in.kinematic_covariance(0, 3) = in.kinematic_covariance(3, 0) = 5e-9;
  EXPECT_TRUE(step(in).clean());
  EXPECT_LT(dcmError(), 1e-4);
}

// The fuzz input itself: a first sample (the state initialized from it) with that covariance.
TEST(ComEstimatorPlausibility, HugeCallerCovarianceIsNoInitialCovariance) {
  const ComEstimatorModel model{ComEstimatorConfig{}};
  ComEstimator est(model);
  ComInput in = standing(1e-3);
  in.kinematic_covariance =
      std::numeric_limits<double>::max() * Eigen::Matrix<double, 6, 6>::Identity();
  const UpdateStatus st = est.update(in);
  EXPECT_TRUE(st.has(UpdateFlag::kCovarianceRejected));
  EXPECT_TRUE(est.initialized());
  EXPECT_TRUE(outputsFinite(est));
}

// Before: at ±90° pitch the pose covariance was Inf.
TEST(ComEstimatorPlausibility, PoseCovarianceIsFiniteAtNinetyDegreesPitch) {
  ComEstimatorModel model{ComEstimatorConfig{}};
  ComEstimator est{model};
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  for (int k = 0; k < 10; ++k) {
    ComInput in = standing(k * 1e-3);
    in.W_T_M.topLeftCorner<3, 3>() = R;
    in.imu.orientation = ow::Quaternion::fromEigen(Eigen::Quaterniond(R));
    in.imu.linear_acceleration = R.transpose() * Eigen::Vector3d(0.0, 0.0, 9.81);
    ASSERT_TRUE(est.update(in).accepted());
  }
  EXPECT_TRUE(est.estimate().pose_covariance.allFinite());
  EXPECT_GT(est.estimate().pose_covariance(5, 5), 0.0);
}

// Found by the long com_tick run (fuzz/corpus/com_tick/seed-first-samples-pitched-90deg-*):
// started from samples of the robot pitched by about 90°, then by other angles for a few ticks
// each (IMU and kinematics agree), then upright. Before, the restart of the gated attitude took
// the steps of its gated run for a drift and learnt a "gyro bias" from them (37 rad/s, then 92):
// the attitude spun and stayed gated for ever, with and without the IMU.
TEST(ComEstimatorPlausibility, StartedFarOffTheAttitudeRestartsWithoutInventingABias) {
  for (const bool use_imu : {true, false}) {
    ComEstimatorConfig c;
    c.use_imu = use_imu;
    ComEstimatorModel model{c};
    ComEstimator est{model};
    int tick = 0;
    // the reproducer's pitches (the first a huge angle: a rotation by its remainder mod 2π)
    for (const double pitch :
         {-2.7209498586170615e306, 1.6020463267948966, 1.5707963267948966, 1.5657348376883065}) {
      const Eigen::Matrix3d R =
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()).toRotationMatrix();
      for (int k = 0; k < 8; ++k, ++tick) {
        ComInput in = standing(tick * 1e-3);
        in.W_T_M.topLeftCorner<3, 3>() = R;
        in.imu.orientation = ow::Quaternion::fromEigen(Eigen::Quaterniond(R));
        est.update(in);
      }
    }
    UpdateStatus last;
    for (int k = 0; k < 2000; ++k, ++tick) last = est.update(standing(tick * 1e-3));
    EXPECT_FALSE(last.has(UpdateFlag::kOrientationGated)) << "use_imu " << use_imu;
    EXPECT_LT(attitudeError(est), 1e-3) << "use_imu " << use_imu;
    EXPECT_LT(est.estimate().gyro_bias.norm(), 0.05) << "use_imu " << use_imu;
    EXPECT_TRUE(outputsFinite(est));
  }
}

TEST_F(Standing, LeverArmFarTooLongIsNotUsed) {
  for (int k = 0; k < 50; ++k) {
    ComInput in = standing(t());
    in.imu.angular_velocity = Eigen::Vector3d(0.0, 0.0, 0.1);
    in.W_r_IM = Eigen::Vector3d(1e200, 0.0, 0.0);
    ASSERT_TRUE(step(in).has(UpdateFlag::kLeverArmRejected)) << k;
  }
  EXPECT_TRUE(outputsFinite(est));
  EXPECT_LT(speed(), 1e-3);
}

// Found by fuzz/com_tick (full mode): a stamp of 7e283 s was accepted (a gap beyond reset_timeout:
// a reset) and every later true stamp was timestamp_not_increasing, for ever. Now 100
// (max_consecutive_rejections) increasing stamps behind it restart the clock.
TEST_F(Standing, StampFarAheadLocksOutOnlyUntilTheClockIsTakenAsRestarted) {
  ComInput far = standing(7e283);
  ASSERT_TRUE(step(far).has(UpdateFlag::kReset));
  int restarted_at = -1;
  for (int k = 1; k <= 200; ++k) {
    const UpdateStatus st = step(standing(t()));
    if (k < 100) {
      EXPECT_TRUE(st.has(UpdateFlag::kTimestampNotIncreasing)) << k;
    }
    if (st.has(UpdateFlag::kClockRestarted)) {
      restarted_at = k;
      EXPECT_TRUE(st.has(UpdateFlag::kReset));
    }
  }
  EXPECT_EQ(restarted_at, 100);
  const double now = t();
  EXPECT_TRUE(step(standing(now)).clean());
  EXPECT_DOUBLE_EQ(est.estimate().stamp, now);
  EXPECT_LT(dcmError(), 1e-3);
}

// A stamp stall (the same stamp 300 times) or a clock going back and forth is not a new clock.
TEST_F(Standing, StalledOrJitteringStampsNeverRestartTheClock) {
  const double last = est.estimate().stamp;
  for (int k = 0; k < 300; ++k) {
    const UpdateStatus st = est.update(standing(last - (k % 2) * 1e-3));
    EXPECT_TRUE(st.has(UpdateFlag::kTimestampNotIncreasing));
    EXPECT_FALSE(st.has(UpdateFlag::kClockRestarted));
  }
  EXPECT_TRUE(step(standing(t())).clean());
}

// Found by fuzz/com_tick (nonfinite mode): a NaN in the kinematic angular rate (W_v_M's rotational
// part), which the estimator without an IMU (the commanded robot's) integrates, was replaced by a
// zero rate with a clean status. Now flagged, and the last good rate is held: a robot turning at
// 0.5 rad/s about z keeps turning through five bad ticks.
TEST(ComEstimatorPlausibility, NonFiniteKinematicRateIsFlaggedAndTheLastGoodRateHeld) {
  const ComEstimatorModel model = ComEstimatorModel(ComEstimatorConfig{}).withoutImu();
  ComEstimator est(model);
  const double rate = 0.5;
  auto turning = [&](int k) {
    ComInput in = standing(k * 1e-3);
    const Eigen::Matrix3d R = Eigen::AngleAxisd(rate * k * 1e-3, Eigen::Vector3d::UnitZ()).matrix();
    in.W_T_M.topLeftCorner<3, 3>() = R;
    in.W_v_M.tail<3>() = Eigen::Vector3d(0.0, 0.0, rate);
    return in;
  };
  int k = 1;
  for (; k <= 500; ++k) ASSERT_TRUE(est.update(turning(k)).accepted());
  const double yaw_before = est.estimate().pose[5];
  for (const double bad : {std::nan(""), std::numeric_limits<double>::infinity(), 1e300}) {
    ComInput in = turning(k++);
    in.W_v_M(4) = bad;
    in.W_T_M.topLeftCorner<3, 3>().setConstant(std::nan(""));  // only the rate to go by
    const UpdateStatus st = est.update(in);
    EXPECT_TRUE(st.has(UpdateFlag::kAngularVelocityRejected)) << bad;
    EXPECT_TRUE(outputsFinite(est)) << bad;
  }
  // three ticks at the held 0.5 rad/s: the yaw went on by 1.5 mrad (not 0, as with a zero rate)
  EXPECT_NEAR(est.estimate().pose[5] - yaw_before, 3 * rate * 1e-3, 2e-4);
  EXPECT_TRUE(est.update(turning(k)).clean());
}

// A spike inside the full scale (30 rad/s for 1 ms: 0.03 rad) is integrated and puts the
// orientation beyond both measurements' gates; before, it stayed there for good. The gated run
// shows no drift (a step), so the restart keeps the gyro bias.
TEST_F(Standing, OrientationGatedTooLongRestartsFromTheMeasurement) {
  ComInput in = standing(t());
  in.imu.angular_velocity = Eigen::Vector3d(30.0, 0.0, 0.0);
  const UpdateStatus spike = step(in);
  ASSERT_FALSE(spike.has(UpdateFlag::kImuGyroOutOfRange));
  ASSERT_TRUE(spike.has(UpdateFlag::kOrientationGated));
  ASSERT_GT(attitudeError(est), 0.02);
  int reset_tick = -1;
  for (int k = 0; k < 500 && reset_tick < 0; ++k) {
    if (step(standing(t())).has(UpdateFlag::kOrientationReset)) reset_tick = k;
  }
  EXPECT_EQ(reset_tick, model.config().max_consecutive_rejections - 2);  // the spike's counts
  EXPECT_LT(attitudeError(est), 1e-3);
  EXPECT_LT(est.estimate().gyro_bias.norm(), 1e-3);
  const UpdateStatus after = nominal(400);
  EXPECT_FALSE(after.has(UpdateFlag::kOrientationGated));
  EXPECT_LT(attitudeError(est), 1e-3);
}

// A gyro bias step of 1 rad/s (inside the full scale) walks the orientation out of the gate;
// the restart takes the bias from the drift of the gated run, so it does not walk out again.
TEST_F(Standing, GyroBiasStepIsLearnedFromTheGatedDrift) {
  int resets = 0;
  for (int k = 0; k < 500; ++k) {
    ComInput in = standing(t());
    in.imu.angular_velocity = Eigen::Vector3d(0.0, 1.0, 0.0);
    if (step(in).has(UpdateFlag::kOrientationReset)) ++resets;
  }
  EXPECT_EQ(resets, 1);
  EXPECT_NEAR(est.estimate().gyro_bias.y(), 1.0, 0.05);
  EXPECT_LT(attitudeError(est), 5e-3);
  EXPECT_TRUE(outputsFinite(est));
}

// A velocity far off (an in-range acceleration that was not the CoM's, 10 m/s integrated) is
// rejected tick after tick; before, it stayed for seconds (only the position was ever reset).
TEST(ComEstimatorPlausibility, VelocityRejectedTooLongIsResetFromTheKinematics) {
  ComEstimatorConfig c;
  c.accel_full_scale = 1e5;
  ComEstimatorModel model{c};
  ComEstimator est{model};
  int tick = 0;
  for (; tick < 500; ++tick) ASSERT_TRUE(est.update(standing(tick * 1e-3)).accepted());
  ComInput in = standing(tick++ * 1e-3);
  in.imu.linear_acceleration.x() = 1e4;
  est.update(in);
  const int limit = c.max_consecutive_rejections;
  bool reset = false;
  for (int k = 0; k < limit + 10; ++k)
    reset |= est.update(standing(tick++ * 1e-3)).has(UpdateFlag::kReset);
  EXPECT_TRUE(reset);
  for (int k = 0; k < 300; ++k) est.update(standing(tick++ * 1e-3));
  EXPECT_LT(est.estimate().twist.head<3>().norm(), 0.05);
  EXPECT_LT((est.estimate().dcm - kCom).norm(), 0.02);
}

TEST(ComEstimatorPlausibility, NewSettingsAreValidated) {
  ComEstimatorConfig c;
  c.min_period = 2.0 * c.nominal_period;
  EXPECT_NE(c.validate().find("min_period"), std::string::npos);
  for (double ComEstimatorConfig::*field :
       {&ComEstimatorConfig::accel_full_scale, &ComEstimatorConfig::gyro_full_scale,
        &ComEstimatorConfig::max_com_distance, &ComEstimatorConfig::max_com_speed,
        &ComEstimatorConfig::max_lever_arm, &ComEstimatorConfig::min_period}) {
    ComEstimatorConfig bad;
    bad.*field = -1.0;
    EXPECT_FALSE(bad.validate().empty());
  }
}

// Every flag bit up to the last one has its own name (the table status.cpp derives them from).
TEST(ComEstimatorPlausibility, EveryFlagHasADistinctName) {
  std::set<std::string> names;
  for (int bit = 0; bit <= 29; ++bit) {
    const char* name = ow::toString(static_cast<UpdateFlag>(1u << bit));
    EXPECT_STRNE(name, "unknown") << bit;
    names.insert(name);
  }
  EXPECT_EQ(names.size(), 30u);
}

// A 0.5 s IMU dropout (every channel NaN) that starts with a push, on the synthetic LIPM, with
// the constant-velocity fallback after 50 ms: holding the last good specific force through it
// integrates the push's acceleration for half a second (6× the fault-free error after it). Within
// 0.5 s of the IMU's return the DCM error is back to the fault-free run's (3 seeds; RMS over [t_end
// + 0.5 s, t_end + 1.5 s] at most 1.5× the fault-free one, plus 0.2 mm).
TEST(ComEstimatorRecovery, ImuDropoutDuringAPushRecoversWithinHalfASecond) {
  const double start = 1.0, end = 1.5;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    ow::synthetic::LipmScenario s;
    s.seed = seed;
    const auto run = ow::synthetic::simulate(s);
    ComEstimatorConfig c;
    c.nominal_com_height = s.com_height;
    c.gravity = s.gravity;
    c.M_p_I = s.M_p_I;
    c.imu_hold_time = 0.05;  // the fallback after 50 ms (the default holds for 1 s)
    const ComEstimatorModel model(c);
    ComEstimator nominal(model), faulty(model);
    const double b = std::sqrt(s.com_height / s.gravity);
    double during = 0.0, after_nominal = 0.0, after_faulty = 0.0;
    int n_during = 0, n_after = 0;
    for (const auto& smp : run) {
      ComInput in = smp.input;
      nominal.update(in);
      const double t = in.stamp;
      if (t >= start && t < end) {
        in.imu.linear_acceleration.setConstant(NAN);
        in.imu.angular_velocity.setConstant(NAN);
        in.imu.orientation = ow::Quaternion(NAN, NAN, NAN, NAN);
      }
      faulty.update(in);
      const Eigen::Vector2d truth = (smp.com + b * smp.com_velocity).head<2>();
      const double en = (nominal.estimate().dcm.head<2>() - truth).squaredNorm();
      const double ef = (faulty.estimate().dcm.head<2>() - truth).squaredNorm();
      if (t >= start && t < end) {
        during += ef;
        ++n_during;
      }
      if (t >= end + 0.5 && t < end + 1.5) {
        after_nominal += en;
        after_faulty += ef;
        ++n_after;
      }
    }
    const double rms_nominal = std::sqrt(after_nominal / n_after);
    const double rms_faulty = std::sqrt(after_faulty / n_after);
    std::printf("seed %d: during %.2f mm, after %.3f mm (fault-free %.3f mm)\n",
                static_cast<int>(seed), 1e3 * std::sqrt(during / n_during), 1e3 * rms_faulty,
                1e3 * rms_nominal);
    EXPECT_LT(rms_faulty, 1.5 * rms_nominal + 2e-4) << "seed " << seed;
  }
}

// Before: an accelerometer dropout was bridged with the last raw sample, which on a pelvis IMU
// carries the structure's vibration (±2 m/s² at 30-100 Hz standing, the reason for the 30 Hz
// input low-pass): held for 0.5 s it ran the CoM velocity to 0.67 m/s (fault_imu_dropout_long,
// seed 1). Now the input's low-passed value is held. The dropout here starts on a vibration
// peak, the held raw sample +2 m/s² on x.
TEST_F(Standing, AccelerometerDropoutHoldsTheFilteredInputNotAVibratingSample) {
  const auto vibrating = [&](double t) {
    ComInput in = standing(t);
    in.imu.linear_acceleration.x() += 2.0 * std::sin(2.0 * M_PI * 50.0 * t);
    return in;
  };
  // 1 s of vibration; at 50 Hz the peaks are at t = 0.005 + 0.02 k
  while (t() < 1.5049) ASSERT_FALSE(step(vibrating(t())).has(UpdateFlag::kNumericalFailure));
  double worst_speed = 0.0, worst_dcm = 0.0;
  for (int k = 0; k < 500; ++k) {
    ComInput in = vibrating(t());
    in.imu.linear_acceleration.setConstant(NAN);
    const UpdateStatus st = step(in);
    ASSERT_TRUE(st.has(UpdateFlag::kImuAccelRejected));
    worst_speed = std::max(worst_speed, std::abs(est.estimate().twist.x()));
    worst_dcm = std::max(worst_dcm, dcmError());
  }
  EXPECT_LT(worst_speed, 0.01) << "m/s";
  EXPECT_LT(worst_dcm, 0.003) << "m";
}

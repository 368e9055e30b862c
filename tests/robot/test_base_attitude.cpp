// The fused base attitude on its own: a gyro bias beyond its prior locks the flat foot out of the
// gate, and the restart from the foot (when the IMU attitude sides with it) recovers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "ow/robot/base_attitude.hpp"

namespace ow {
namespace {

TEST(BaseAttitude, RestartsFromTheStanceFootWhenTheGateLocksItOut) {
  // a gyro bias far beyond what the filter expects (0.3 rad/s, prior 0.001 rad/s) walks the
  // attitude away from the flat foot faster than the bias can be learnt; once the foot's
  // orientation is beyond the gate it is never used again, and soon the IMU's neither — unless
  // the filter restarts from the foot when the IMU sides with it
  BaseAttitudeConfig c;
  c.initial_gyro_bias_stddev = 1e-3;
  c.gyro_bias_random_walk = 1e-6;
  auto final_error = [&](int max_rejections, int* restarts) {
    c.max_kinematic_rejections = max_rejections;
    c.drift_min_rejections = max_rejections;  // the vote on its own (the drift rule: below)
    BaseAttitudeFilter f(c, Eigen::Matrix3d::Identity());
    const Eigen::Matrix3d level = Eigen::Matrix3d::Identity();
    f.reset(level);
    const Eigen::Quaterniond imu = Eigen::Quaterniond::Identity();  // the IMU's attitude: level
    for (int k = 0; k < 3000; ++k) {
      f.predict(Eigen::Vector3d(0.3, 0.0, 0.0), 1e-3);  // the robot stands still
      f.correct(&imu, &level);
    }
    *restarts = f.restarts();
    return Eigen::AngleAxisd(f.baseOrientation()).angle();
  };
  int restarts = 0;
  const double locked = final_error(1 << 30, &restarts);
  EXPECT_EQ(restarts, 0);
  EXPECT_GT(locked, 0.5);  // 0.3 rad/s for 3 s, less what was learnt before the lock-out
  const double recovering = final_error(100, &restarts);
  EXPECT_GT(restarts, 0);
  // a restart comes once the filter is 0.05 rad (imu_orientation_stddev) from the IMU and the
  // foot has been rejected for 100 ticks: at most 0.05 + 100 × 0.3e-3 = 0.08 rad at any time
  EXPECT_LT(recovering, 0.1);
  std::printf("attitude error after 3 s: %.3f rad without restarts, %.4f rad with (%d restarts)\n",
              locked, recovering, restarts);
}

// fault_gyro_bias_step_large on its own: a 1 rad/s bias step while the robot stands on a flat
// foot that is not flat on every tick (the sim's standing robot flickers to its edge now and
// then). The foot's and the IMU's residuals both ramp at the bias: the restart comes once that
// drift is significant, not after the filter is 0.05 rad off and 100 votes more; before, each
// tick without a flat foot had restarted the count, and the attitude was never restarted here.
struct BiasStepRun {
  double peak_error = 0.0;   ///< largest attitude error after the step (rad)
  double final_error = 0.0;  ///< attitude error at the end (rad)
  double bias = 0.0;         ///< learnt gyro bias on y (rad/s)
  int restarts = 0;
};

BiasStepRun runBiasStep(const Eigen::Matrix3d& foot, int foot_missing_every) {
  BaseAttitudeConfig c;
  BaseAttitudeFilter f(c, Eigen::Matrix3d::Identity());
  const Eigen::Matrix3d level = Eigen::Matrix3d::Identity();
  f.reset(level);
  const Eigen::Quaterniond imu = Eigen::Quaterniond::Identity();  // the IMU's attitude: level
  BiasStepRun run;
  for (int k = 0; k < 2000; ++k) {
    const double bias = k >= 500 ? 1.0 : 0.0;
    f.predict(Eigen::Vector3d(0.0, bias, 0.0), 1e-3);  // the robot stands still
    f.correct(&imu, k % foot_missing_every == 0 ? nullptr : &foot);
    const double error = Eigen::AngleAxisd(f.baseOrientation()).angle();
    if (k >= 500) run.peak_error = std::max(run.peak_error, error);
    run.final_error = error;
  }
  run.bias = f.gyroBias().y();
  run.restarts = f.restarts();
  return run;
}

TEST(BaseAttitude, GyroBiasStepRestartsOnceTheFootAndTheImuDriftAlike) {
  const BiasStepRun run = runBiasStep(Eigen::Matrix3d::Identity(), 20);
  EXPECT_EQ(run.restarts, 1);
  EXPECT_NEAR(run.bias, 1.0, 0.05);
  // gated after ≈ 5 ms (the 4.6 mrad gate), then 20 gated foot orientations: ≈ 0.03 rad; the
  // vote alone would wait for 0.05 rad + 100 ticks (and a missing foot restarted its count)
  EXPECT_LT(run.peak_error, 0.04);
  EXPECT_LT(run.final_error, 5e-3);
  std::printf("1 rad/s bias step: peak attitude error %.4f rad, bias %.3f rad/s, %d restarts\n",
              run.peak_error, run.bias, run.restarts);
}

TEST(BaseAttitude, AFootAnchoredOffIsNoDriftAndRestartsNothing) {
  // a foot anchored 0.03 rad off (landed on its toe), no gyro bias: a constant offset the IMU
  // does not share. Its gated residuals do not drift, so the drift rule restarts nothing, and
  // the filter stays with the IMU
  BaseAttitudeConfig c;
  BaseAttitudeFilter f(c, Eigen::Matrix3d::Identity());
  f.reset(Eigen::Matrix3d::Identity());
  const Eigen::Quaterniond imu = Eigen::Quaterniond::Identity();
  const Eigen::Matrix3d foot = Eigen::AngleAxisd(0.03, Eigen::Vector3d::UnitY()).toRotationMatrix();
  for (int k = 0; k < 2000; ++k) {
    f.predict(Eigen::Vector3d::Zero(), 1e-3);
    f.correct(&imu, &foot);
  }
  EXPECT_EQ(f.restarts(), 0);
  EXPECT_LT(Eigen::AngleAxisd(f.baseOrientation()).angle(), 0.01);
}

}  // namespace
}  // namespace ow

// The fused base attitude on its own: a gyro bias beyond its prior locks the flat foot out of the
// gate, and the restart from the foot (when the IMU attitude sides with it) recovers.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace ow

// Balance controller: the desired-CoP law, clamping to the feet, ankle torques from the CoP,
// actuator limits, joint classification errors.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "ow/sim/controller.hpp"

namespace ow::sim {
namespace {

const std::vector<std::string> kJoints = {"l_hip_pitch", "l_ankle_pitch", "l_ankle_roll",
                                          "r_hip_pitch", "r_ankle_pitch", "r_ankle_roll",
                                          "torso_pitch", "l_elbow"};

struct Fixture {
  ControllerConfig config;
  Eigen::VectorXd posture = Eigen::VectorXd::Zero(8);
  Eigen::VectorXd limits = Eigen::VectorXd::Constant(8, 1000.0);
  Eigen::VectorXd zero = Eigen::VectorXd::Zero(8);
};

TEST(Controller, DesiredCopFollowsTheDcmLawAndAnkleTorquesRealizeIt) {
  Fixture f;
  f.config.dcm_gain = 2.0;
  f.config.dcm_time_constant = 0.3;
  BalanceController c(f.config, kJoints, JointGroups{}, f.posture, f.limits);
  c.setStance({0.0, 0.1, 0.08}, {0.0, -0.1, 0.08}, {0.01, 0.0});
  const Eigen::Vector3d dcm(0.03, 0.0, 0.87);
  const ControllerOutput& u = c.update(f.zero, f.zero, dcm, {300.0, 400.0}, 1e-3);
  // p_d = ζ + k b (ζ − ζ_ref) = 0.03 + 2·0.3·0.02 = 0.042
  EXPECT_NEAR(u.cop_desired.x(), 0.042, 1e-15);
  EXPECT_NEAR(u.cop_clamped.x(), 0.042, 1e-15);
  // τ_y,i = F_z,i (p_x − a_x,i); posture error 0, so the ankle torque is that alone
  EXPECT_NEAR(u.torque[1], 300.0 * 0.042, 1e-12);
  EXPECT_NEAR(u.torque[4], 400.0 * 0.042, 1e-12);
  EXPECT_NEAR(u.torque[2], 0.0, 1e-12);
  EXPECT_EQ(u.torque[0], 0.0);
  EXPECT_EQ(u.q_command, f.posture);
}

TEST(Controller, CopIsClampedToTheFeetAndTheRestGoesToTheHip) {
  Fixture f;
  f.config.hip_gain = 0.5;
  BalanceController c(f.config, kJoints, JointGroups{}, f.posture, f.limits);
  c.setStance({0.0, 0.1, 0.08}, {0.0, -0.1, 0.08}, {0.0, 0.0});
  const ControllerOutput& u =
      c.update(f.zero, f.zero, Eigen::Vector3d(0.3, -0.4, 0.87), {350.0, 350.0}, 1e-3);
  // toe edge 0.13 minus the 0.015 margin; right foot's outer edge −0.16 plus the margin
  EXPECT_NEAR(u.cop_clamped.x(), 0.115, 1e-15);
  EXPECT_NEAR(u.cop_clamped.y(), -0.145, 1e-15);
  EXPECT_GT(u.cop_desired.x(), 0.3);
  // hip strategy: k_hip · F · (p_d − p)_x on the torso
  EXPECT_NEAR(u.torque[6], 0.5 * 700.0 * (u.cop_desired.x() - 0.115), 1e-9);
}

TEST(Controller, PosturePdAndLimits) {
  Fixture f;
  f.config.dcm_gain = 0.0;
  f.limits[0] = 100.0;
  BalanceController c(f.config, kJoints, JointGroups{}, f.posture, f.limits);
  Eigen::VectorXd q = f.zero;
  q[0] = -0.01;  // 3000 · 0.01 = 30 N m
  q[7] = 0.1;    // arm: 100 · (−0.1) = −10 N m
  const ControllerOutput& u = c.update(q, f.zero, Eigen::Vector3d::Zero(), {0.0, 0.0}, 1e-3);
  EXPECT_NEAR(u.torque[0], 30.0, 1e-12);
  EXPECT_NEAR(u.torque[7], -10.0, 1e-12);
  q[0] = -1.0;  // 3000 N m demanded, limit 100
  EXPECT_NEAR(c.update(q, f.zero, Eigen::Vector3d::Zero(), {0.0, 0.0}, 1e-3).torque[0], 100.0,
              1e-12);
}

TEST(Controller, RejectsModelsWithoutAnkles) {
  ControllerConfig config;
  const std::vector<std::string> names = {"l_hip_pitch", "r_hip_pitch"};
  EXPECT_THROW(BalanceController(config, names, JointGroups{}, Eigen::VectorXd::Zero(2),
                                 Eigen::VectorXd::Ones(2)),
               std::invalid_argument);
  EXPECT_THROW(BalanceController(config, kJoints, JointGroups{}, Eigen::VectorXd::Zero(3),
                                 Eigen::VectorXd::Ones(8)),
               std::invalid_argument);
}

// The joint groups come from the robot's description: other names, no torso, arms by pattern.
TEST(Controller, TakesItsJointGroupsFromTheRobotDescription) {
  const std::vector<std::string> names = {"LeftAnkleY",  "LeftAnkleX", "RightAnkleY",
                                          "RightAnkleX", "LeftArm1",   "Waist"};
  JointGroups groups;
  groups.ankle_pitch = {"LeftAnkleY", "RightAnkleY"};
  groups.ankle_roll = {"LeftAnkleX", "RightAnkleX"};
  groups.torso_pitch = "";
  groups.arms = {"*Arm?"};
  ControllerConfig config;
  config.dcm_gain = 0.0;
  config.arm_kp = 7.0;
  config.ankle_kp = 11.0;
  config.leg_kp = 13.0;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(6);
  BalanceController c(config, names, groups, zero, Eigen::VectorXd::Constant(6, 1e3));
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(6, -1.0);
  const Eigen::VectorXd tau = c.update(q, zero, Eigen::Vector3d::Zero(), {0.0, 0.0}, 1e-3).torque;
  EXPECT_EQ(tau, (Eigen::VectorXd(6) << 11.0, 11.0, 11.0, 11.0, 7.0, 13.0).finished());
  groups.ankle_roll[1] = "RightAnkleZ";
  try {
    BalanceController(config, names, groups, zero, zero);
    ADD_FAILURE() << "a missing ankle joint was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("joints.ankle_roll"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("RightAnkleZ"), std::string::npos) << e.what();
  }
}

TEST(RobotSpec, GlobsMatchWholeNames) {
  EXPECT_TRUE(globMatch("*shoulder*", "l_shoulder_pitch"));
  EXPECT_TRUE(globMatch("*Arm?", "LeftArm1"));
  EXPECT_TRUE(globMatch("knee", "knee"));
  EXPECT_TRUE(globMatch("*", ""));
  EXPECT_FALSE(globMatch("*Arm?", "LeftArm12"));
  EXPECT_FALSE(globMatch("knee", "l_knee"));
  EXPECT_FALSE(globMatch("?", ""));
  EXPECT_TRUE(globMatch("a*b*c", "aXbYbZc"));
  EXPECT_FALSE(globMatch("a*b*c", "aXbYbZ"));
}

}  // namespace
}  // namespace ow::sim

// The stance-anchored leg odometry on its own (the MuJoCo cross-check, exact inputs against
// MuJoCo's CoM, is tests/sim/test_harness.cpp's
// LegOdometry.AnchoredCoMEqualsMujocoWithExactInputs).
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "biped.hpp"
#include "ow/estimator/kinematics/center_of_mass.hpp"
#include "ow/robot/leg_odometry.hpp"

namespace ow {
namespace {

LegOdometryConfig bipedOdometry() {
  LegOdometryConfig c;
  c.left_foot_link = "l_foot";
  c.right_foot_link = "r_foot";
  c.imu_link = "imu";
  return c;
}

// With both feet anchored where the kinematics of a known base pose put them, the anchored base
// pose and CoM equal that base pose's and the CoM computed directly, for any joint angles; the
// base velocity and the CoM velocity are the anchoring differentiated (finite differences).
TEST(LegOdometry, AnchoringReproducesTheBasePoseAndItsDerivative) {
  const RobotModel& robot = *test::bipedModel();
  const std::vector<std::string> names = test::bipedJoints();
  LegOdometry odo(robot, names, bipedOdometry());
  const int n = static_cast<int>(names.size());
  Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(n, -0.3, 0.4);
  const Eigen::VectorXd dq = Eigen::VectorXd::LinSpaced(n, 0.5, -0.2);
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.2, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  const Eigen::Vector3d p(0.3, -0.1, 0.85);
  // the feet where base pose (R, p) and q put them
  odo.update(q, dq, {1.0, 1.0}, OdometryOrientation::kGiven, R);
  odo.setFootAnchors(p + R * odo.B_p_foot(0), R * odo.B_R_foot(0), p + R * odo.B_p_foot(1),
                     R * odo.B_R_foot(1));
  const LegOdometryOutput out = odo.update(q, dq, {300.0, 100.0}, OdometryOrientation::kGiven, R);
  EXPECT_LT((out.W_T_B.topRightCorner<3, 1>() - p).norm(), 1e-12);
  // the CoM straight from the kinematics (q in model order) at that base pose
  KinematicsData data(robot);
  Eigen::VectorXd q_model(robot.nq());
  JointIndexMap(robot, names).toModel(q, q_model);
  Eigen::Matrix4d W_T_B = Eigen::Matrix4d::Identity();
  W_T_B.topLeftCorner<3, 3>() = R;
  W_T_B.topRightCorner<3, 1>() = p;
  EXPECT_LT((out.W_T_M.topRightCorner<3, 1>() - centerOfMass(robot, data, W_T_B, q_model)).norm(),
            1e-12);
  // velocities: the anchored positions at q ± dq·h, central differences (the feet at rest)
  const double h = 1e-6;
  const Eigen::VectorXd q_plus = q + h * dq, q_minus = q - h * dq;
  const Eigen::Vector3d c_plus =
      odo.update(q_plus, dq, {300.0, 100.0}, OdometryOrientation::kGiven, R).W_T_M.col(3).head<3>();
  const Eigen::Vector3d b_plus = odo.output().W_T_B.col(3).head<3>();
  const Eigen::Vector3d c_minus =
      odo.update(q_minus, dq, {300.0, 100.0}, OdometryOrientation::kGiven, R)
          .W_T_M.col(3)
          .head<3>();
  const Eigen::Vector3d b_minus = odo.output().W_T_B.col(3).head<3>();
  EXPECT_LT((out.W_v_M.head<3>() - (c_plus - c_minus) / (2 * h)).norm(), 1e-6);
  EXPECT_LT((out.W_v_B.head<3>() - (b_plus - b_minus) / (2 * h)).norm(), 1e-6);
}

// A foot re-anchored with a tilt (it landed on its toe) and then levelled keeps its heading and
// its anchored position and loses the tilt: the CoM through that foot moves only by the tilt
// taken out of the leg's orientation.
TEST(LegOdometry, LevelFootKeepsHeadingAndPositionAndDropsTheTilt) {
  const RobotModel& robot = *test::bipedModel();
  const std::vector<std::string> names = test::bipedJoints();
  LegOdometry odo(robot, names, bipedOdometry());
  const Eigen::Matrix3d yaw = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d tilted =
      yaw * Eigen::AngleAxisd(0.05, Eigen::Vector3d(0.6, 0.8, 0.0)).toRotationMatrix();
  const Eigen::Vector3d p(0.1, -0.2, 0.08);
  odo.setFootAnchors(p, tilted, p + Eigen::Vector3d(0.0, -0.2, 0.0), yaw);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(names.size()));
  const std::array<double, 2> left_only{500.0, 0.0};  // the left foot is the stance foot
  const LegOdometryOutput before = odo.update(q, q, left_only, OdometryOrientation::kStanceFoot);
  EXPECT_TRUE(before.W_R_F_stance.isApprox(tilted, 1e-12));
  odo.levelFoot(0);
  const LegOdometryOutput after = odo.update(q, q, left_only, OdometryOrientation::kStanceFoot);
  EXPECT_TRUE(after.W_R_F_stance.isApprox(yaw, 1e-12));  // 0.4 rad heading kept, tilt gone
  // the anchored origin stays: the base is the foot's anchor less R·B_p_F either way
  const Eigen::Vector3d B_p_F_before =
      before.W_T_B.topLeftCorner<3, 3>().transpose() * (p - before.W_T_B.topRightCorner<3, 1>());
  const Eigen::Vector3d B_p_F_after =
      after.W_T_B.topLeftCorner<3, 3>().transpose() * (p - after.W_T_B.topRightCorner<3, 1>());
  EXPECT_TRUE(B_p_F_after.isApprox(B_p_F_before, 1e-12));
  const Eigen::Matrix3d R = after.W_T_B.topLeftCorner<3, 3>();
  const Eigen::Matrix3d B_R_F = R.transpose() * after.W_R_F_stance;
  EXPECT_TRUE(B_R_F.isApprox(before.W_T_B.topLeftCorner<3, 3>().transpose() * tilted, 1e-12));
  // the base orientation follows the levelled foot: it turned by exactly the tilt removed
  const Eigen::AngleAxisd turn(R * before.W_T_B.topLeftCorner<3, 3>().transpose());
  EXPECT_NEAR(turn.angle(), 0.05, 1e-12);
}

// The odometry reuses its base-frame pass when q and q̇ repeat bit for bit: the output must be
// what a fresh computation gives, and a changed input must be recomputed.
TEST(LegOdometry, ReusedPassGivesTheSameOutputAndAChangeRecomputes) {
  const RobotModel& robot = *test::bipedModel();
  const std::vector<std::string> names = test::bipedJoints();
  LegOdometry reusing(robot, names, bipedOdometry()), fresh(robot, names, bipedOdometry());
  const int n = static_cast<int>(names.size());
  Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(n, -0.3, 0.3),
                  dq = Eigen::VectorXd::Constant(n, 0.1);
  const std::array<double, 2> w{300.0, 200.0};
  const LegOdometryOutput first = reusing.update(q, dq, w, OdometryOrientation::kStanceFoot);
  const LegOdometryOutput second = reusing.update(q, dq, w, OdometryOrientation::kStanceFoot);
  EXPECT_EQ(reusing.reusedPasses(), 1);
  EXPECT_EQ(first.W_T_M, second.W_T_M);
  EXPECT_EQ(first.W_v_M, second.W_v_M);
  q[3] += 1e-3;
  const LegOdometryOutput changed = reusing.update(q, dq, w, OdometryOrientation::kStanceFoot);
  EXPECT_EQ(reusing.reusedPasses(), 1);
  const LegOdometryOutput& expected = fresh.update(q, dq, w, OdometryOrientation::kStanceFoot);
  EXPECT_EQ(changed.W_T_M, expected.W_T_M);
  EXPECT_EQ(changed.W_v_M, expected.W_v_M);
  EXPECT_NE(changed.W_T_M, first.W_T_M);
}

}  // namespace
}  // namespace ow

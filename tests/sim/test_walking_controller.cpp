// Walking controller: the feedback relative to the feet (WalkingConfig::dcm_relative_to_feet).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "ow/sim/walking_controller.hpp"

namespace ow::sim {
namespace {

/// Two 6-joint legs (hip yaw, roll, pitch, knee, ankle pitch, roll), hips 0.1 m to each side,
/// 0.3 m segments, soles 0.2 × 0.1 m centred 0.02 m ahead of the ankle, 0.05 m below it.
struct Legs {
  std::vector<std::string> names = {
      "l_hip_yaw", "l_hip_roll", "l_hip_pitch", "l_knee", "l_ankle_pitch", "l_ankle_roll",
      "r_hip_yaw", "r_hip_roll", "r_hip_pitch", "r_knee", "r_ankle_pitch", "r_ankle_roll"};
  LegChains chains;
  Eigen::VectorXd posture = Eigen::VectorXd::Zero(12);
  Eigen::VectorXd limits = Eigen::VectorXd::Constant(12, 1e4);
  Legs() {
    for (std::size_t k = 0; k < 2; ++k) {
      for (std::size_t j = 0; j < 6; ++j) chains.joints[k][j] = static_cast<int>(6 * k + j);
      chains.geometry[k].P_p_hip = Eigen::Vector3d(0.0, k == 0 ? 0.1 : -0.1, -0.1);
      chains.geometry[k].thigh = 0.3;
      chains.geometry[k].shank = 0.3;
      chains.sole_min[k] = Eigen::Vector2d(-0.08, -0.05);
      chains.sole_max[k] = Eigen::Vector2d(0.12, 0.05);
      chains.sole_depth[k] = 0.05;
    }
  }
  WalkingController controller(const WalkingConfig& config) const {
    return WalkingController(config, ControllerConfig{}, names, JointGroups{}, posture, limits,
                             chains);
  }
};

/// Double support, the plan's DCM ahead of the feet and moving; the feet where the plan puts
/// them (foot link origins: sole centre − its offset, sole depth up), the CoM and DCM 1 cm off.
struct Tick {
  WalkReference ref;
  WalkingInput in;
  Tick() {
    ref.feet[0].land_position = ref.feet[0].lift_position = Eigen::Vector2d(0.02, 0.1);
    ref.feet[1].land_position = ref.feet[1].lift_position = Eigen::Vector2d(0.02, -0.1);
    ref.dcm = Eigen::Vector3d(0.03, 0.01, 0.6);
    ref.dcm_velocity = Eigen::Vector3d(0.05, 0.0, 0.0);
    ref.com = Eigen::Vector3d(0.01, 0.0, 0.6);
    in.reference = &ref;
    in.dcm = Eigen::Vector3d(0.04, 0.0, 0.6);
    in.com = Eigen::Vector3d(0.02, -0.005, 0.6);
    in.foot_load = {250.0, 350.0};
    in.feet = {Eigen::Vector3d(0.0, 0.1, 0.05), Eigen::Vector3d(0.0, -0.1, 0.05)};
  }
  /// the source's frame moved by d: DCM, CoM and feet alike
  void shiftSource(const Eigen::Vector2d& d) {
    in.dcm.head<2>() += d;
    in.com.head<2>() += d;
    for (auto& foot : in.feet) foot.head<2>() += d;
  }
};

/// the torques of `ticks` ticks of a fresh controller on `tick` (encoders at the posture)
Eigen::VectorXd torques(const Legs& legs, const WalkingConfig& config, const Tick& tick,
                        int ticks) {
  WalkingController c = legs.controller(config);
  const Eigen::VectorXd q = legs.posture, dq = Eigen::VectorXd::Zero(12);
  Eigen::VectorXd tau;
  for (int k = 0; k < ticks; ++k) tau = c.update(q, dq, tick.in).torque;
  return tau;
}

// A leg odometry that drifted (a slipped or re-anchored foot) moves the DCM, the CoM and the
// feet of the estimate together. Relative to the feet the controller does not see it: the same
// torques to rounding; fed back in W it acts on the drift as on a DCM error.
TEST(WalkingController, FeedbackRelativeToTheFeetIgnoresACommonShiftOfTheSourceFrame) {
  const Legs legs;
  const Tick tick;
  Tick shifted;
  shifted.shiftSource(Eigen::Vector2d(0.03, -0.02));
  WalkingConfig on;
  on.dcm_relative_to_feet = true;
  const Eigen::VectorXd a = torques(legs, on, tick, 50), b = torques(legs, on, shifted, 50);
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-9 * a.cwiseAbs().maxCoeff());
  WalkingConfig off;
  off.dcm_relative_to_feet = false;
  const Eigen::VectorXd c = torques(legs, off, tick, 50), d = torques(legs, off, shifted, 50);
  EXPECT_GT((c - d).cwiseAbs().maxCoeff(), 1.0);
}

// With the source's feet on the plan's footsteps the shift is zero: the same torques as the
// feedback in W (to the rounding of the sole's centre offset); a foot off its footstep moves the
// feedback by its load share.
TEST(WalkingController, FeetOnTheirFootstepsGiveTheFeedbackInTheWorld) {
  const Legs legs;
  Tick tick;
  WalkingConfig on, off;
  on.dcm_relative_to_feet = true;
  off.dcm_relative_to_feet = false;
  const Eigen::VectorXd same = torques(legs, on, tick, 20), world = torques(legs, off, tick, 20);
  EXPECT_LT((same - world).cwiseAbs().maxCoeff(), 1e-12 * world.cwiseAbs().maxCoeff());
  // the left foot (250 of 600 N) 0.024 m behind its footstep: the DCM and CoM fed back are
  // 0.024 · 250/600 = 0.01 m ahead of the source's
  Tick left_back = tick;
  left_back.in.feet[0].x() -= 0.024;
  Tick ahead = tick;
  ahead.in.dcm.x() += 0.01;
  ahead.in.com.x() += 0.01;
  const Eigen::VectorXd a = torques(legs, on, left_back, 20), b = torques(legs, off, ahead, 20);
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-9 * a.cwiseAbs().maxCoeff());
}

}  // namespace
}  // namespace ow::sim

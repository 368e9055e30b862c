// Balance controller (robot side): joint PD about a posture plus DCM feedback realized as ankle
// torques (ankle strategy) and, beyond the feet, a torso torque (hip strategy).
//
//   desired CoP   p_d = ζ + (k_dcm / ω)(ζ − ζ_ref),  ω = 1/b          (so ζ̇ = −k_dcm (ζ − ζ_ref))
//   clamped       p   = clamp(p_d, feet rectangle shrunk by a margin)
//   ankle pitch   τ_y,i += F_z,i (p_x − a_x,i)      ankle roll τ_x,i += −F_z,i (p_y − ζ_ref,y)
//   hip strategy  τ_torso += k_hip F_z (p_d − p)_x
// with a_i the ankle (foot link origin) of foot i and F_z,i its vertical load from the ankle F/T.
// It uses only what a robot has: encoder angles and velocities, a DCM, ankle forces, and the
// feet's stance positions. Gravity is not compensated with MuJoCo's model (stiff PD instead).
#pragma once

#include <Eigen/Core>
#include <array>
#include <span>
#include <string>
#include <vector>

#include "ow/sim/robot_spec.hpp"

namespace ow::sim {

/// Which DCM the balance controller is fed.
enum class DcmSource {
  kTrue,       ///< ground truth from MuJoCo
  kEstimated,  ///< the real robot's CoMM estimate
  kRaw,        ///< unfiltered kinematics: c_kin + b ċ_kin from encoder finite differences
};

/// Name of a DCM source: "true", "estimated", "raw".
const char* toString(DcmSource source) noexcept;

/// Gains and geometry of the balance controller. Units SI; angles rad.
struct ControllerConfig {
  /// posture PD gains of hip, knee and torso joints (N m/rad, N m s/rad)
  double leg_kp = 3000.0;
  double leg_kd = 50.0;
  /// posture PD gains of the ankle joints (N m/rad, N m s/rad)
  double ankle_kp = 3000.0;
  double ankle_kd = 50.0;
  /// posture PD gains of the arm joints
  double arm_kp = 100.0;
  double arm_kd = 2.0;
  /// cut-off of the first-order low-pass on the encoder velocities used by the D terms (Hz)
  double velocity_cutoff_hz = 20.0;
  /// DCM feedback gain k_dcm (1/s); 0 disables the DCM feedback (pure posture PD)
  double dcm_gain = 3.0;
  /// DCM time constant b = 1/ω (s)
  double dcm_time_constant = 0.3;
  /// sole rectangle in the foot link frame (x, y, m): [min, max]; defaults: owcomm humanoid
  Eigen::Vector2d sole_min = Eigen::Vector2d(-0.09, -0.06);
  Eigen::Vector2d sole_max = Eigen::Vector2d(0.13, 0.06);
  /// the desired CoP is kept this far inside the feet's rectangle (m)
  double cop_margin = 0.015;
  /// hip strategy: torso pitch torque per newton-metre of CoP demand beyond the feet (1)
  double hip_gain = 0.0;
  /// limit of the ankle-strategy torque per ankle (N m)
  double max_ankle_torque = 200.0;
};

/// One tick of controller output.
struct ControllerOutput {
  /// joint torques in the controller's joint order (N m), clamped to the effort limits
  Eigen::VectorXd torque;
  /// commanded joint positions: posture plus balance offsets (rad), for the commanded CoMM
  Eigen::VectorXd q_command;
  /// desired CoP before and after clamping to the feet (x, y in W, m)
  Eigen::Vector2d cop_desired = Eigen::Vector2d::Zero();
  Eigen::Vector2d cop_clamped = Eigen::Vector2d::Zero();
};

/// Joint PD + DCM feedback. Sized in the constructor; update() allocates nothing.
class BalanceController {
 public:
  /// Controller for joints named `joint_names` (its joint order) holding `posture` (rad) with
  /// torques within ±`effort_limits` (N m); `groups` (the robot description's) names the ankle
  /// and torso joints and the arms' patterns, the rest are legs. Throws std::invalid_argument if
  /// sizes disagree or a group's joint is missing.
  BalanceController(const ControllerConfig& config, std::span<const std::string> joint_names,
                    const JointGroups& groups, const Eigen::VectorXd& posture,
                    const Eigen::VectorXd& effort_limits);

  /// Sets the stance ankle positions (foot link origins in W, m) and orientations' yaw-free
  /// rectangle, and the DCM reference ζ_ref (x, y in W, m).
  void setStance(const Eigen::Vector3d& W_p_left_ankle, const Eigen::Vector3d& W_p_right_ankle,
                 const Eigen::Vector2d& dcm_reference) noexcept;

  /// Computes torques from the encoder angles `q` (rad) and velocities `dq` (rad/s), the DCM
  /// `dcm` (W, m) and the feet's vertical loads {left, right} (N, ≥ 0); returns output().
  const ControllerOutput& update(const Eigen::Ref<const Eigen::VectorXd>& q,
                                 const Eigen::Ref<const Eigen::VectorXd>& dq,
                                 const Eigen::Vector3d& dcm, const std::array<double, 2>& foot_load,
                                 double dt) noexcept;

  const ControllerOutput& output() const noexcept { return out_; }
  const ControllerConfig& config() const noexcept { return config_; }

 private:
  ControllerConfig config_;
  Eigen::VectorXd posture_, limits_, kp_, kd_, dq_filtered_;
  bool has_velocity_ = false;
  std::array<int, 2> ankle_pitch_{-1, -1};
  std::array<int, 2> ankle_roll_{-1, -1};
  int torso_ = -1;
  std::array<Eigen::Vector3d, 2> ankle_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  Eigen::Vector2d dcm_reference_ = Eigen::Vector2d::Zero();
  ControllerOutput out_;
};

}  // namespace ow::sim

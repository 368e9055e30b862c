// Walking controller (robot side, a first prototype): tracks a DCM plan with DCM feedback and
// walks the feet through their planned footsteps by leg IK and stiff joint PD.
//
//   desired VRP   r_d = ξ_ref − ξ̇_ref/ω + (1 + k/ω)(ξ − ξ_ref)     (so ξ̇ − ξ̇_ref = −k (ξ − ξ_ref))
//   clamped       r   = clamp(r_d, support rectangle shrunk by a margin): the stance sole in
//                       single support, the rectangle of both soles in double support
//   CoM command   ẍ_c = ω² (x_c − r),  x_c, ẋ_c integrated every tick from the plan's start
//   pelvis        p_c = x_c + (pelvis − CoM at the first tick), constant height, upright, the
//                       mean heading of the feet
//   feet          the stance foot where the plan put it, the swing foot on swingFoot() from its
//                 lift-off pose to its planned landing
//   joints        legs by closed-form IK of the feet relative to the pelvis (leg_ik.hpp), the
//                 rest at the posture; joint PD to those targets plus, on each loaded foot, the
//                 ankle torques that move its CoP toward r (BalanceController's ankle strategy)
// The DCM ξ and CoM fed back are the source's, taken relative to the standing feet and placed on
// the plan's footsteps (WalkingConfig::dcm_relative_to_feet). Contact switching follows the plan's
// timing. Uses what a robot has: encoders, a DCM and CoM estimate, ankle loads, and the model's
// leg geometry. Frames W (world) and P (pelvis); SI units.
#pragma once

#include <Eigen/Core>
#include <array>
#include <span>
#include <string>

#include "ow/sim/controller.hpp"
#include "ow/sim/leg_ik.hpp"

namespace ow::sim {

/// One foot's part of a walking reference: planned sole centre poses on the ground (W, m, rad).
struct FootReference {
  /// sole centre and heading at lift-off (= the current pose while the foot stands)
  Eigen::Vector2d lift_position = Eigen::Vector2d::Zero();
  double lift_yaw = 0.0;
  /// sole centre and heading at landing (= the current pose while the foot stands)
  Eigen::Vector2d land_position = Eigen::Vector2d::Zero();
  double land_yaw = 0.0;
  /// the foot swings now, at progress ∈ [0, 1] of its swing
  bool swinging = false;
  double progress = 0.0;
};

/// A walking plan at one instant (W, SI).
struct WalkReference {
  /// DCM ξ_ref and its velocity ξ̇_ref (m, m/s)
  Eigen::Vector3d dcm = Eigen::Vector3d::Zero();
  Eigen::Vector3d dcm_velocity = Eigen::Vector3d::Zero();
  /// CoM of the plan (m): the CoM command starts here
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  /// left, right
  std::array<FootReference, 2> feet{};
  /// footsteps landed so far
  int steps_landed = 0;
};

/// A walking plan the harness samples every tick (implemented outside sim/, e.g. from
/// ow::walking::DcmPlan). sample() must not allocate.
class WalkReferenceSource {
 public:
  virtual ~WalkReferenceSource() = default;
  /// The plan at simulation time `t` (s) into `out`.
  virtual void sample(double t, WalkReference& out) const noexcept = 0;
};

/// How the CoM command follows the DCM law.
enum class ComCommand {
  /// ẍ_c = ω² (x_c − r), r the clamped desired VRP (the DCM law through the CoM acceleration)
  kVrp,
  /// ẋ_c = −ω (x_c − ξ_c), ξ_c = ξ_ref − g (ξ − ξ_ref): the plan's CoM with a proportional DCM
  /// correction g (dcm_position_gain); the DCM law's VRP goes to the ankles alone
  kDcm,
};

/// Gains of the walking controller. Units SI; angles rad.
struct WalkingConfig {
  /// how the CoM command is made
  ComCommand com_command = ComCommand::kDcm;
  /// g of ComCommand::kDcm (1)
  double dcm_position_gain = 0.0;
  /// add the model's gravity and contact feed-forward torques (GravityFeedForward)
  bool gravity_feedforward = true;
  /// DCM feedback gain k (1/s)
  double dcm_gain = 3.0;
  /// swing foot apex height above the ground (m)
  double swing_height = 0.045;
  /// the VRP is kept this far inside the support rectangle (m)
  double cop_margin = 0.015;
  /// the ankle-strategy torques are scaled by this (0: IK and PD alone)
  double ankle_cop_gain = 1.0;
  /// pelvis height change from the start (m), negative = lower, blended in over
  /// pelvis_height_time (s) from the controller's first tick (quintic; 0: at once)
  double pelvis_height_offset = 0.0;
  double pelvis_height_time = 0.0;
  /// aim the swing foot relative to the stance foot's measured pose (leg FK) instead of the
  /// commanded pelvis
  bool swing_from_stance = true;
  /// feed back the source's DCM and CoM relative to the source's standing feet, placed on the
  /// plan's: ξ_fb = ξ + s_plan − s, s the load-weighted feet the plan has standing (foot link
  /// origins: the robot side's for the estimated and raw sources, MuJoCo's for the true one).
  /// The leg odometry's drift in W (slipped, re-anchored feet) is common to ξ and s and cancels,
  /// and so does a foot landed off its footstep
  bool dcm_relative_to_feet = true;
};

/// The legs' joints and geometry, from the model.
struct LegChains {
  /// left, right: joint indices (controller order) in chain order yaw, roll, pitch, knee, ankle
  /// pitch, ankle roll
  std::array<std::array<int, 6>, 2> joints{};
  /// the closed form's geometry (closed_form), or any 6-hinge chain (numerical IK)
  bool closed_form = true;
  std::array<LegGeometry, 2> geometry{};
  std::array<LegChain, 2> chain{};
  /// sole rectangle of each foot in its foot frame: [min, max] (x, y, m) and the sole's height
  /// below the foot link origin (m, > 0)
  std::array<Eigen::Vector2d, 2> sole_min{}, sole_max{};
  std::array<double, 2> sole_depth{0.08, 0.08};
};

/// Each foot's share of the weight in `ref`, not normalized: 0 for a foot the plan swings, its
/// ankle load (N) otherwise, at least 1 N. The gravity feed-forward's shares and the feedback
/// relative to the feet (WalkingConfig::dcm_relative_to_feet) both weigh the feet so.
std::array<double, 2> standingFootWeights(const WalkReference& ref,
                                          const std::array<double, 2>& load) noexcept;

/// What update() reads.
struct WalkingInput {
  double dt = 1e-3;
  const WalkReference* reference = nullptr;
  /// DCM and CoM used for feedback (W, m)
  Eigen::Vector3d dcm = Eigen::Vector3d::Zero();
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  /// vertical loads {left, right} from the ankle F/T (N)
  std::array<double, 2> foot_load{0.0, 0.0};
  /// the feet {left, right} in the frame of `dcm` and `com` (foot link origins, m), for
  /// WalkingConfig::dcm_relative_to_feet
  std::array<Eigen::Vector3d, 2> feet{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  /// feed-forward joint torques (N m, controller order), or null
  const Eigen::VectorXd* feedforward = nullptr;
};

/// DCM tracking + leg IK + joint PD. Sized in the constructor; update() allocates nothing.
class WalkingController {
 public:
  /// `balance` supplies the PD gains, effort limits and ω = 1/dcm_time_constant; `posture` the
  /// non-leg joints' targets. Throws std::invalid_argument if sizes disagree.
  WalkingController(const WalkingConfig& config, const ControllerConfig& balance,
                    std::span<const std::string> joint_names, const JointGroups& groups,
                    const Eigen::VectorXd& posture, const Eigen::VectorXd& effort_limits,
                    const LegChains& legs);

  /// Torques from the encoders `q`, `dq` (rad, rad/s) and `in`; returns output().
  const ControllerOutput& update(const Eigen::Ref<const Eigen::VectorXd>& q,
                                 const Eigen::Ref<const Eigen::VectorXd>& dq,
                                 const WalkingInput& in) noexcept;

  const ControllerOutput& output() const noexcept { return out_; }
  /// commanded CoM and pelvis position (W, m) of the last update
  const Eigen::Vector3d& comCommand() const noexcept { return com_cmd_; }
  const Eigen::Vector3d& pelvisCommand() const noexcept { return pelvis_cmd_; }

 private:
  void start(const Eigen::Ref<const Eigen::VectorXd>& q, const WalkingInput& in) noexcept;
  /// the shift s_plan − s of WalkingConfig::dcm_relative_to_feet (zero when off or unknown)
  Eigen::Vector2d feetShift(const WalkingInput& in) const noexcept;
  void trackDcm(const WalkingInput& in) noexcept;
  void legTargets(const Eigen::Ref<const Eigen::VectorXd>& q, const WalkReference& ref) noexcept;
  void ankleStrategy(const WalkReference& ref, const WalkingInput& in) noexcept;
  Eigen::Vector3d ankleTarget(int side, const Eigen::Vector2d& sole, double yaw,
                              double height) const noexcept;
  /// leg `k`'s forward kinematics at the joint angles of `q` (controller order), by its chain
  void legPose(std::size_t k, const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Vector3d& P_p,
               Eigen::Matrix3d& P_R_F) const noexcept;
  /// leg `k`'s joint targets for the foot pose, into target_ (a chain solves from the last ones)
  void solveLeg(std::size_t k, const Eigen::Vector3d& P_p, const Eigen::Matrix3d& P_R_F) noexcept;

  WalkingConfig config_;
  LegChains legs_;
  double omega_ = 1.0;
  Eigen::VectorXd posture_, target_, limits_, kp_, kd_, dq_filtered_;
  double velocity_cutoff_hz_ = 20.0;
  bool started_ = false;
  double elapsed_ = 0.0;  // s since the first tick
  Eigen::Vector3d com_cmd_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_velocity_cmd_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d pelvis_offset_ = Eigen::Vector3d::Zero();  // pelvis − CoM at the start (W)
  Eigen::Vector3d pelvis_cmd_ = Eigen::Vector3d::Zero();
  std::array<Eigen::Vector3d, 2> ankle_cmd_{};
  ControllerOutput out_;
};

}  // namespace ow::sim

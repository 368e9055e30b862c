#include "ow/sim/walking_controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ow::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Matrix2d yawMatrix(double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  Eigen::Matrix2d R;
  R << c, -s, s, c;
  return R;
}

Eigen::Matrix3d rotZ(double yaw) {
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).matrix();
}

/// The foot's heading now: its lift-off heading blended toward the landing one while it swings.
double currentYaw(const FootReference& f, double swing_height) {
  if (!f.swinging) return f.land_yaw;
  return swingFoot(Eigen::Vector3d::Zero(), f.lift_yaw, Eigen::Vector3d::Zero(), f.land_yaw,
                   swing_height, f.progress)
      .yaw;
}

}  // namespace

WalkingController::WalkingController(const WalkingConfig& config, const ControllerConfig& balance,
                                     std::span<const std::string> joint_names,
                                     const JointGroups& groups, const Eigen::VectorXd& posture,
                                     const Eigen::VectorXd& effort_limits, const LegChains& legs)
    : config_(config),
      legs_(legs),
      omega_(1.0 / balance.dcm_time_constant),
      posture_(posture),
      target_(posture),
      limits_(effort_limits),
      velocity_cutoff_hz_(balance.velocity_cutoff_hz) {
  const auto n = static_cast<Eigen::Index>(joint_names.size());
  if (posture.size() != n || effort_limits.size() != n) {
    throw std::invalid_argument("WalkingController: expected " + std::to_string(n) +
                                " posture and effort entries");
  }
  for (const auto& chain : legs.joints) {
    for (int j : chain) {
      if (j < 0 || j >= n) throw std::invalid_argument("WalkingController: leg joint out of range");
    }
  }
  // the balancer's gains and groups: arms by pattern, ankles by the chain, the rest legs
  kp_.resize(n);
  kd_.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::string& name = joint_names[static_cast<std::size_t>(i)];
    const bool arm = std::any_of(groups.arms.begin(), groups.arms.end(),
                                 [&](const std::string& p) { return globMatch(p, name); });
    bool ankle = false;
    for (const auto& chain : legs.joints) ankle = ankle || chain[4] == i || chain[5] == i;
    kp_[i] = arm ? balance.arm_kp : ankle ? balance.ankle_kp : balance.leg_kp;
    kd_[i] = arm ? balance.arm_kd : ankle ? balance.ankle_kd : balance.leg_kd;
  }
  dq_filtered_ = Eigen::VectorXd::Zero(n);
  out_.torque = Eigen::VectorXd::Zero(n);
  out_.q_command = posture_;
}

Eigen::Vector3d WalkingController::ankleTarget(int side, const Eigen::Vector2d& sole, double yaw,
                                               double height) const noexcept {
  // the foot link origin from the sole centre: back by the sole centre's offset in the foot
  const auto k = static_cast<std::size_t>(side);
  const Eigen::Vector2d centre = 0.5 * (legs_.sole_min[k] + legs_.sole_max[k]);
  Eigen::Vector3d a;
  a.head<2>() = sole - yawMatrix(yaw) * centre;
  a.z() = legs_.sole_depth[k] + height;
  return a;
}

void WalkingController::legPose(std::size_t k, const Eigen::Ref<const Eigen::VectorXd>& q,
                                Eigen::Vector3d& P_p, Eigen::Matrix3d& P_R_F) const noexcept {
  LegAngles angles;
  for (std::size_t j = 0; j < 6; ++j) angles[static_cast<Eigen::Index>(j)] = q[legs_.joints[k][j]];
  if (legs_.closed_form) {
    legForwardKinematics(legs_.geometry[k], angles, P_p, P_R_F);
  } else {
    legForwardKinematics(legs_.chain[k], angles, P_p, P_R_F);
  }
}

void WalkingController::solveLeg(std::size_t k, const Eigen::Vector3d& P_p,
                                 const Eigen::Matrix3d& P_R_F) noexcept {
  LegAngles angles;
  for (std::size_t j = 0; j < 6; ++j) {
    angles[static_cast<Eigen::Index>(j)] = target_[legs_.joints[k][j]];
  }
  if (legs_.closed_form) {
    legInverseKinematics(legs_.geometry[k], P_p, P_R_F, angles);
  } else {
    // out of reach it ends near the nearest pose, as the closed form
    LegAngles solved = angles;
    if (!legInverseKinematics(legs_.chain[k], P_p, P_R_F, solved)) {
      solved = legs_.chain[k].restart;  // e.g. the first solve from a stretched knee
      legInverseKinematics(legs_.chain[k], P_p, P_R_F, solved);
    }
    if (solved.allFinite()) angles = solved;
  }
  for (std::size_t j = 0; j < 6; ++j) {
    target_[legs_.joints[k][j]] = angles[static_cast<Eigen::Index>(j)];
  }
}

void WalkingController::start(const Eigen::Ref<const Eigen::VectorXd>& q,
                              const WalkingInput& in) noexcept {
  // the pelvis from the standing feet by leg FK (pelvis upright), its offset from the CoM
  Eigen::Vector3d pelvis = Eigen::Vector3d::Zero();
  for (int side = 0; side < 2; ++side) {
    const auto k = static_cast<std::size_t>(side);
    Eigen::Vector3d P_p_ankle;
    Eigen::Matrix3d P_R_F;
    legPose(k, q, P_p_ankle, P_R_F);
    const FootReference& f = in.reference->feet[k];
    pelvis += 0.5 * (ankleTarget(side, f.land_position, f.land_yaw, 0.0) - P_p_ankle);
  }
  pelvis_offset_ = pelvis - in.com;
  elapsed_ = 0.0;
  com_cmd_ = in.com;
  com_velocity_cmd_.setZero();
  started_ = true;
}

std::array<double, 2> standingFootWeights(const WalkReference& ref,
                                          const std::array<double, 2>& load) noexcept {
  return {ref.feet[0].swinging ? 0.0 : std::max(load[0], 1.0),
          ref.feet[1].swinging ? 0.0 : std::max(load[1], 1.0)};
}

Eigen::Vector2d WalkingController::feetShift(const WalkingInput& in) const noexcept {
  Eigen::Vector2d shift = Eigen::Vector2d::Zero();
  if (!config_.dcm_relative_to_feet) return shift;
  // the plan's standing feet, weighted by their loads
  const std::array<double, 2> w = standingFootWeights(*in.reference, in.foot_load);
  double sum = 0.0;
  for (int side = 0; side < 2; ++side) {
    const auto k = static_cast<std::size_t>(side);
    const FootReference& f = in.reference->feet[k];
    if (f.swinging) continue;
    shift += w[k] * (ankleTarget(side, f.land_position, f.land_yaw, 0.0) - in.feet[k]).head<2>();
    sum += w[k];
  }
  return sum > 0.0 && shift.allFinite() ? Eigen::Vector2d(shift / sum) : Eigen::Vector2d::Zero();
}

void WalkingController::trackDcm(const WalkingInput& in) noexcept {
  const WalkReference& ref = *in.reference;
  const Eigen::Vector2d xi = in.dcm.head<2>();
  const Eigen::Vector2d xi_ref = ref.dcm.head<2>();
  // desired VRP with DCM feedback
  out_.cop_desired = xi_ref - ref.dcm_velocity.head<2>() / omega_;
  if (xi.allFinite()) out_.cop_desired += (1.0 + config_.dcm_gain / omega_) * (xi - xi_ref);
  // clamped to the rectangle of the standing soles
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e9), hi = Eigen::Vector2d::Constant(-1e9);
  for (std::size_t k = 0; k < 2; ++k) {
    const FootReference& f = ref.feet[k];
    if (f.swinging) continue;
    const Eigen::Matrix2d R = yawMatrix(f.land_yaw);
    const Eigen::Vector2d half = 0.5 * (legs_.sole_max[k] - legs_.sole_min[k]);
    const Eigen::Vector2d extent = R.cwiseAbs() * half;
    lo = lo.cwiseMin(f.land_position - extent);
    hi = hi.cwiseMax(f.land_position + extent);
  }
  lo.array() += config_.cop_margin;
  hi.array() -= config_.cop_margin;
  out_.cop_clamped = out_.cop_desired.cwiseMax(lo).cwiseMin(hi);
  if (config_.com_command == ComCommand::kVrp) {
    // CoM command: ẍ = ω² (x − r), integrated
    const Eigen::Vector2d acc = omega_ * omega_ * (com_cmd_.head<2>() - out_.cop_clamped);
    com_velocity_cmd_.head<2>() += in.dt * acc;
  } else {
    // CoM command: ẋ = −ω (x − ξ_c), ξ_c the plan's DCM corrected by the DCM error
    Eigen::Vector2d xi_c = xi_ref;
    if (xi.allFinite()) xi_c -= config_.dcm_position_gain * (xi - xi_ref);
    com_velocity_cmd_.head<2>() = -omega_ * (com_cmd_.head<2>() - xi_c);
  }
  com_cmd_.head<2>() += in.dt * com_velocity_cmd_.head<2>();
}

void WalkingController::legTargets(const Eigen::Ref<const Eigen::VectorXd>& q,
                                   const WalkReference& ref) noexcept {
  // the pelvis: CoM command plus the start offset, heading the mean of the feet's
  const double yaw_l = currentYaw(ref.feet[0], config_.swing_height);
  const double yaw_r = currentYaw(ref.feet[1], config_.swing_height);
  const double yaw =
      std::atan2(std::sin(yaw_l) + std::sin(yaw_r), std::cos(yaw_l) + std::cos(yaw_r));
  pelvis_cmd_ = com_cmd_ + pelvis_offset_;
  pelvis_cmd_.z() +=
      config_.pelvis_height_offset * (config_.pelvis_height_time > 0.0
                                          ? quinticBlend(elapsed_ / config_.pelvis_height_time)
                                          : 1.0);
  const Eigen::Matrix3d W_R_P = rotZ(yaw);
  // each foot in W: standing where planned or on its swing
  std::array<double, 2> foot_yaw{};
  for (int side = 0; side < 2; ++side) {
    const auto k = static_cast<std::size_t>(side);
    const FootReference& f = ref.feet[k];
    foot_yaw[k] = f.land_yaw;
    ankle_cmd_[k] = ankleTarget(side, f.land_position, f.land_yaw, 0.0);
    if (!f.swinging) continue;
    const SwingPoint p =
        swingFoot(Eigen::Vector3d(f.lift_position.x(), f.lift_position.y(), 0.0), f.lift_yaw,
                  Eigen::Vector3d(f.land_position.x(), f.land_position.y(), 0.0), f.land_yaw,
                  config_.swing_height, f.progress);
    foot_yaw[k] = p.yaw;
    ankle_cmd_[k] = ankleTarget(side, p.position.head<2>(), p.yaw, p.position.z());
  }
  // the standing feet relative to the commanded pelvis; a swing foot relative to where the
  // stance foot is (its leg's FK), so the pelvis's tracking error does not move the landing
  const int swing = ref.feet[0].swinging ? 0 : ref.feet[1].swinging ? 1 : -1;
  Eigen::Vector3d P_p_stance = Eigen::Vector3d::Zero();
  if (swing >= 0) {
    Eigen::Matrix3d R;
    legPose(static_cast<std::size_t>(1 - swing), q, P_p_stance, R);
  }
  for (int side = 0; side < 2; ++side) {
    const auto k = static_cast<std::size_t>(side);
    Eigen::Vector3d P_p_ankle = W_R_P.transpose() * (ankle_cmd_[k] - pelvis_cmd_);
    if (side == swing && config_.swing_from_stance) {
      P_p_ankle = P_p_stance + W_R_P.transpose() * (ankle_cmd_[k] - ankle_cmd_[1 - k]);
    }
    solveLeg(k, P_p_ankle, W_R_P.transpose() * rotZ(foot_yaw[k]));
  }
}

void WalkingController::ankleStrategy(const WalkReference& ref, const WalkingInput& in) noexcept {
  // each standing, loaded foot takes the CoP toward r: pitch always, roll in single support
  const bool single = ref.feet[0].swinging || ref.feet[1].swinging;
  const double limit = 200.0;
  // (the feed-forward already puts the CoP under the CoM: the ankles add the rest)
  for (std::size_t k = 0; k < 2; ++k) {
    if (ref.feet[k].swinging) continue;
    const double fz = std::max(in.foot_load[k], 0.0) * config_.ankle_cop_gain;
    const Eigen::Vector2d from = in.feedforward ? Eigen::Vector2d(in.com.head<2>())
                                                : Eigen::Vector2d(ankle_cmd_[k].head<2>());
    const Eigen::Vector2d d =
        yawMatrix(ref.feet[k].land_yaw).transpose() * (out_.cop_clamped - from);
    out_.torque[legs_.joints[k][4]] += std::clamp(fz * d.x(), -limit, limit);
    if (single) out_.torque[legs_.joints[k][5]] += std::clamp(-fz * d.y(), -limit, limit);
  }
}

const ControllerOutput& WalkingController::update(const Eigen::Ref<const Eigen::VectorXd>& q,
                                                  const Eigen::Ref<const Eigen::VectorXd>& dq,
                                                  const WalkingInput& in) noexcept {
  // the feedback in the plan's frame
  WalkingInput fb = in;
  const Eigen::Vector2d shift = feetShift(in);
  fb.dcm.head<2>() += shift;
  fb.com.head<2>() += shift;
  // low-passed encoder velocities for the D terms
  const double alpha = 1.0 - std::exp(-2.0 * kPi * velocity_cutoff_hz_ * in.dt);
  if (!started_) {
    dq_filtered_ = dq;
    start(q, fb);
  } else {
    dq_filtered_ += alpha * (dq - dq_filtered_);
  }
  // DCM feedback → CoM command; feet and pelvis → leg joint targets
  elapsed_ += in.dt;
  trackDcm(fb);
  legTargets(q, *in.reference);
  // joint PD about the targets, the ankle strategy, the actuator limits
  out_.q_command = target_;
  out_.torque = kp_.cwiseProduct(target_ - q) - kd_.cwiseProduct(dq_filtered_);
  if (in.feedforward) out_.torque += *in.feedforward;
  ankleStrategy(*in.reference, fb);
  out_.torque = out_.torque.cwiseMax(-limits_).cwiseMin(limits_);
  return out_;
}

}  // namespace ow::sim

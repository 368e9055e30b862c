#include "ow/sim/controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ow::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;

/// Index of the joint `name` in `names`; throws naming the group and the joints.
int requireJoint(std::span<const std::string> names, const std::string& name, const char* group) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    throw std::invalid_argument(std::string("BalanceController: joints.") + group +
                                ": expected a hinge joint of the model, got '" + name + "'");
  }
  return static_cast<int>(it - names.begin());
}

}  // namespace

const char* toString(DcmSource source) noexcept {
  switch (source) {
    case DcmSource::kTrue:
      return "true";
    case DcmSource::kEstimated:
      return "estimated";
    case DcmSource::kRaw:
      return "raw";
  }
  return "?";
}

BalanceController::BalanceController(const ControllerConfig& config,
                                     std::span<const std::string> joint_names,
                                     const JointGroups& groups, const Eigen::VectorXd& posture,
                                     const Eigen::VectorXd& effort_limits)
    : config_(config), posture_(posture), limits_(effort_limits) {
  const auto n = static_cast<Eigen::Index>(joint_names.size());
  if (posture.size() != n || effort_limits.size() != n) {
    throw std::invalid_argument(
        "BalanceController: expected " + std::to_string(n) + " posture and effort entries, got " +
        std::to_string(posture.size()) + " and " + std::to_string(effort_limits.size()));
  }
  kp_.resize(n);
  kd_.resize(n);
  dq_filtered_ = Eigen::VectorXd::Zero(n);
  // the groups' joints: ankles and torso by name, arms by pattern, the rest are legs
  for (std::size_t k = 0; k < 2; ++k) {
    ankle_pitch_[k] = requireJoint(joint_names, groups.ankle_pitch[k], "ankle_pitch");
    ankle_roll_[k] = requireJoint(joint_names, groups.ankle_roll[k], "ankle_roll");
  }
  if (!groups.torso_pitch.empty()) {
    torso_ = requireJoint(joint_names, groups.torso_pitch, "torso_pitch");
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::string& name = joint_names[static_cast<std::size_t>(i)];
    const bool arm = std::any_of(groups.arms.begin(), groups.arms.end(),
                                 [&](const std::string& p) { return globMatch(p, name); });
    const bool ankle =
        std::find(ankle_pitch_.begin(), ankle_pitch_.end(), i) != ankle_pitch_.end() ||
        std::find(ankle_roll_.begin(), ankle_roll_.end(), i) != ankle_roll_.end();
    kp_[i] = arm ? config.arm_kp : ankle ? config.ankle_kp : config.leg_kp;
    kd_[i] = arm ? config.arm_kd : ankle ? config.ankle_kd : config.leg_kd;
  }
  out_.torque = Eigen::VectorXd::Zero(n);
  out_.q_command = posture_;
}

void BalanceController::setStance(const Eigen::Vector3d& W_p_left_ankle,
                                  const Eigen::Vector3d& W_p_right_ankle,
                                  const Eigen::Vector2d& dcm_reference) noexcept {
  ankle_[0] = W_p_left_ankle;
  ankle_[1] = W_p_right_ankle;
  dcm_reference_ = dcm_reference;
}

const ControllerOutput& BalanceController::update(const Eigen::Ref<const Eigen::VectorXd>& q,
                                                  const Eigen::Ref<const Eigen::VectorXd>& dq,
                                                  const Eigen::Vector3d& dcm,
                                                  const std::array<double, 2>& foot_load,
                                                  double dt) noexcept {
  // low-passed encoder velocities for the D terms
  const double alpha = 1.0 - std::exp(-2.0 * kPi * config_.velocity_cutoff_hz * dt);
  if (!has_velocity_) {
    dq_filtered_ = dq;
    has_velocity_ = true;
  } else {
    dq_filtered_ += alpha * (dq - dq_filtered_);
  }

  // posture PD
  out_.q_command = posture_;
  out_.torque = kp_.cwiseProduct(posture_ - q) - kd_.cwiseProduct(dq_filtered_);

  // DCM feedback: desired CoP, clamped to the rectangle spanned by both soles minus a margin
  const Eigen::Vector2d zeta = dcm.head<2>();
  if (config_.dcm_gain > 0.0 && zeta.allFinite()) {
    const double omega = 1.0 / config_.dcm_time_constant;
    out_.cop_desired = zeta + (config_.dcm_gain / omega) * (zeta - dcm_reference_);
    Eigen::Vector2d lo =
        (ankle_[0].head<2>() + config_.sole_min).cwiseMin(ankle_[1].head<2>() + config_.sole_min);
    Eigen::Vector2d hi =
        (ankle_[0].head<2>() + config_.sole_max).cwiseMax(ankle_[1].head<2>() + config_.sole_max);
    lo.array() += config_.cop_margin;
    hi.array() -= config_.cop_margin;
    out_.cop_clamped = out_.cop_desired.cwiseMax(lo).cwiseMin(hi);

    // ankle strategy: each foot carries its share of the CoP demand
    const double total_load = foot_load[0] + foot_load[1];
    const double y_half = 0.5 * (config_.sole_max.y() - config_.sole_min.y()) - config_.cop_margin;
    const double dy = std::clamp(out_.cop_clamped.y() - dcm_reference_.y(), -y_half, y_half);
    for (std::size_t k = 0; k < 2; ++k) {
      const double fz = std::max(foot_load[k], 0.0);
      const double tau_pitch = std::clamp(fz * (out_.cop_clamped.x() - ankle_[k].x()),
                                          -config_.max_ankle_torque, config_.max_ankle_torque);
      const double tau_roll =
          std::clamp(-fz * dy, -config_.max_ankle_torque, config_.max_ankle_torque);
      out_.torque[ankle_pitch_[k]] += tau_pitch;
      out_.torque[ankle_roll_[k]] += tau_roll;
    }
    // hip strategy: the CoP demand the feet cannot take goes to the torso
    if (torso_ >= 0 && config_.hip_gain != 0.0) {
      const double excess = out_.cop_desired.x() - out_.cop_clamped.x();
      out_.torque[torso_] += config_.hip_gain * total_load * excess;
    }
  }

  // actuator limits
  out_.torque = out_.torque.cwiseMax(-limits_).cwiseMin(limits_);
  return out_;
}

}  // namespace ow::sim

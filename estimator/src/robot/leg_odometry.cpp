#include "ow/robot/leg_odometry.hpp"

#include <cmath>
#include <stdexcept>

namespace ow {

namespace {

int requireLink(const RobotModel& model, const std::string& name) {
  const int i = model.linkIndex(name);
  if (i < 0) {
    throw std::invalid_argument("LegOdometry: the robot model '" + model.source +
                                "' has no link named '" + name + "'");
  }
  return i;
}

}  // namespace

LegOdometry::LegOdometry(const RobotModel& model, std::span<const std::string> source_joint_names,
                         const LegOdometryConfig& config)
    : model_(&model),
      config_(config),
      map_(model, source_joint_names),
      data_(model),
      q_(Eigen::VectorXd::Zero(model.nq())),
      dq_(Eigen::VectorXd::Zero(model.nq())),
      q_source_(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(source_joint_names.size()))),
      dq_source_(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(source_joint_names.size()))),
      J_rel_(3, model.nq()) {
  feet_[0].link = requireLink(model, config.left_foot_link);
  feet_[1].link = requireLink(model, config.right_foot_link);
  imu_link_ = requireLink(model, config.imu_link);
  // the joints on the path root → foot, for the foot-origin Jacobian
  for (Foot& foot : feet_) {
    for (int l = foot.link; l > 0; l = model.links[static_cast<std::size_t>(l)].parent) {
      const int qi = model.links[static_cast<std::size_t>(l)].q_index;
      if (qi >= 0) foot.chain.push_back({l, qi});
    }
    foot.B_J_v.assign(foot.chain.size(), Eigen::Vector3d::Zero());
  }
}

void LegOdometry::setFootAnchors(const Eigen::Vector3d& W_p_left, const Eigen::Matrix3d& W_R_left,
                                 const Eigen::Vector3d& W_p_right,
                                 const Eigen::Matrix3d& W_R_right) noexcept {
  feet_[0].W_p = W_p_left;
  feet_[0].W_R = W_R_left;
  feet_[1].W_p = W_p_right;
  feet_[1].W_R = W_R_right;
}

void LegOdometry::reanchorFoot(int i) noexcept {
  if (i < 0 || i > 1 || !has_pass_) return;
  Foot& f = feet_[static_cast<std::size_t>(i)];
  const Eigen::Matrix3d R = out_.W_T_B.topLeftCorner<3, 3>();
  f.W_p = out_.W_T_B.topRightCorner<3, 1>() + R * data_.W_p_L[static_cast<std::size_t>(f.link)];
  f.W_R = R * data_.W_R_L[static_cast<std::size_t>(f.link)];
}

std::array<double, 2> normalizedWeights(const std::array<double, 2>& weights) noexcept {
  const double w_sum = weights[0] + weights[1];
  const double left = w_sum > 0.0 ? weights[0] / w_sum : 0.5;
  return {left, 1.0 - left};
}

Eigen::Matrix3d levelled(const Eigen::Matrix3d& W_R_F) noexcept {
  // the smallest rotation that takes the sole's normal to the vertical (about a horizontal axis)
  const Eigen::Vector3d n = W_R_F.col(2);
  const Eigen::Vector3d axis = n.cross(Eigen::Vector3d::UnitZ());
  const double s = axis.norm();
  if (!(s > 0.0)) return W_R_F;
  return Eigen::AngleAxisd(std::atan2(s, n.z()), axis / s).toRotationMatrix() * W_R_F;
}

void LegOdometry::levelFoot(int i) noexcept {
  if (i < 0 || i > 1) return;
  Eigen::Matrix3d& R = feet_[static_cast<std::size_t>(i)].W_R;
  R = levelled(R);
}

void LegOdometry::setFootHeight(int i, const Eigen::Vector3d& F_p, double z) noexcept {
  if (i < 0 || i > 1 || !std::isfinite(z)) return;
  Foot& f = feet_[static_cast<std::size_t>(i)];
  f.W_p.z() = z - (f.W_R * F_p).z();
}

const LegOdometryOutput& LegOdometry::update(const Eigen::Ref<const Eigen::VectorXd>& q,
                                             const Eigen::Ref<const Eigen::VectorXd>& dq,
                                             const std::array<double, 2>& weights,
                                             OdometryOrientation source,
                                             const Eigen::Matrix3d& W_R_B_given,
                                             const Eigen::Vector3d& W_omega_given,
                                             const std::array<FootPivot, 2>* pivots) noexcept {
  baseFramePass(q, dq);

  // stance weights normalized; the heavier stance foot's orientation through the leg joints
  // (exact while it is flat)
  const std::array<double, 2> w = normalizedWeights(weights);
  const int stance = w[0] >= w[1] ? 0 : 1;
  const Foot& sf = feet_[static_cast<std::size_t>(stance)];
  out_.stance_foot = stance;
  out_.W_R_B_stance = sf.W_R * data_.W_R_L[static_cast<std::size_t>(sf.link)].transpose();
  out_.W_R_F_stance = sf.W_R;
  // the base's rate in B if the stance foot does not rotate (the legs' rates only)
  out_.B_omega_B_stance = -sf.B_omega_rel;

  // base orientation and angular velocity: given, or the stance foot's (which does not rotate)
  Eigen::Matrix3d R = W_R_B_given;
  Eigen::Vector3d omega = W_omega_given;
  if (source == OdometryOrientation::kStanceFoot) {
    R = out_.W_R_B_stance;
    omega = -(R * sf.B_omega_rel);
  }

  anchor(R, omega, w, pivots);
  if (config_.joint_angle_variance > 0.0 && config_.joint_velocity_variance > 0.0) {
    propagateCovariance(R, w);
  }
  return out_;
}

void LegOdometry::baseFramePass(const Eigen::Ref<const Eigen::VectorXd>& q,
                                const Eigen::Ref<const Eigen::VectorXd>& dq) noexcept {
  // The base-frame part depends on q and q̇ alone. When both equal the last update's to the bit
  // (the commanded posture of a standing robot; a quantized encoder that has not moved by an
  // LSB) it is reused as it is: the same inputs give the same doubles, so nothing changes but
  // the cost. NaN never compares equal, so a NaN input is recomputed.
  if (has_pass_ && q.cwiseEqual(q_source_).all() && dq.cwiseEqual(dq_source_).all()) {
    ++reused_passes_;
    return;
  }
  q_source_ = q;
  dq_source_ = dq;
  has_pass_ = true;
  map_.toModel(q, q_);
  map_.toModel(dq, dq_);

  // kinematics in the base frame B: link poses, B_p_M, J_M and J_M q̇ (base at rest)
  computeComState(*model_, data_, Eigen::Matrix4d::Identity(), CartesianVelocity::Zero(), q_, dq_);

  // each foot's origin velocity and angular velocity relative to B (Σ axis q̇, axis × r q̇)
  for (Foot& foot : feet_) {
    const Eigen::Vector3d& B_p_F = data_.W_p_L[static_cast<std::size_t>(foot.link)];
    foot.B_v_rel.setZero();
    foot.B_omega_rel.setZero();
    for (std::size_t k = 0; k < foot.chain.size(); ++k) {
      const ChainJoint& j = foot.chain[k];
      const Eigen::Vector3d& axis = data_.W_axis[static_cast<std::size_t>(j.link)];
      foot.B_J_v[k] = axis.cross(B_p_F - data_.W_p_L[static_cast<std::size_t>(j.link)]);
      foot.B_v_rel += foot.B_J_v[k] * dq_[j.q_index];
      foot.B_omega_rel += axis * dq_[j.q_index];
    }
  }
}

void LegOdometry::anchor(const Eigen::Matrix3d& R, const Eigen::Vector3d& omega,
                         const std::array<double, 2>& w,
                         const std::array<FootPivot, 2>* pivots) noexcept {
  const Eigen::Vector3d B_p_M = data_.W_p_M;
  const Eigen::Vector3d B_v_M = data_.W_v_M;
  // base position, base velocity and CoM velocity averaged over the stance feet
  Eigen::Vector3d W_p_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d W_vB = Eigen::Vector3d::Zero();
  Eigen::Vector3d W_cd = Eigen::Vector3d::Zero();
  for (int i = 0; i < 2; ++i) {
    if (w[i] == 0.0) continue;
    const Foot& f = feet_[static_cast<std::size_t>(i)];
    const Eigen::Vector3d& B_p_F = data_.W_p_L[static_cast<std::size_t>(f.link)];
    // a foot rolling about a point of its sole (pivots[i].active): its orientation follows from
    // the base orientation and the leg, W_R_F = R B_R_F, so its origin has swung about the pivot
    // by the rotation from its anchored orientation, and it moves with ω_F × (p_F − p_pivot)
    Eigen::Vector3d W_p_F = f.W_p;
    Eigen::Vector3d W_v_F = Eigen::Vector3d::Zero();
    if (pivots != nullptr && (*pivots)[static_cast<std::size_t>(i)].active) {
      const Eigen::Matrix3d W_R_F = R * data_.W_R_L[static_cast<std::size_t>(f.link)];
      const Eigen::Vector3d W_p_pivot = f.W_p + f.W_R * (*pivots)[static_cast<std::size_t>(i)].F_p;
      W_p_F = W_p_pivot + (W_R_F * f.W_R.transpose()) * (f.W_p - W_p_pivot);
      W_v_F = (omega + R * f.B_omega_rel).cross(W_p_F - W_p_pivot);
    }
    W_p_B += w[i] * (W_p_F - R * B_p_F);
    W_vB += w[i] * (W_v_F - omega.cross(R * B_p_F) - R * f.B_v_rel);
    W_cd += w[i] * (omega.cross(R * (B_p_M - B_p_F)) + R * (B_v_M - f.B_v_rel) + W_v_F);
  }
  const Eigen::Vector3d W_c = W_p_B + R * B_p_M;

  out_.W_T_B.setIdentity();
  out_.W_T_B.topLeftCorner<3, 3>() = R;
  out_.W_T_B.topRightCorner<3, 1>() = W_p_B;
  out_.W_v_B.head<3>() = W_vB;
  out_.W_v_B.tail<3>() = omega;
  out_.W_T_M.setIdentity();
  out_.W_T_M.topLeftCorner<3, 3>() = R;
  out_.W_T_M.topRightCorner<3, 1>() = W_c;
  out_.W_v_M.head<3>() = W_cd;
  out_.W_v_M.tail<3>() = omega;
  out_.W_p_I = W_p_B + R * data_.W_p_L[static_cast<std::size_t>(imu_link_)];
  out_.W_r_IM = W_c - out_.W_p_I;
}

void LegOdometry::propagateCovariance(const Eigen::Matrix3d& R,
                                      const std::array<double, 2>& w) noexcept {
  // encoder noise through the CoM Jacobian relative to the stance feet,
  // J_rel = R Σ w_i (J_M − J_Fi); Σ_c = σ_q² J Jᵀ, Σ_ċ = σ_q̇² J Jᵀ
  J_rel_ = data_.J_M_q;
  for (int i = 0; i < 2; ++i) {
    const Foot& f = feet_[static_cast<std::size_t>(i)];
    if (w[i] == 0.0) continue;
    for (std::size_t k = 0; k < f.chain.size(); ++k) {
      J_rel_.col(f.chain[k].q_index) -= w[i] * f.B_J_v[k];
    }
  }
  // J Jᵀ (3×3; a coefficient-wise product: no temporary, no allocation)
  const Eigen::Matrix3d JJt = R * J_rel_.lazyProduct(J_rel_.transpose()) * R.transpose();
  out_.covariance.setZero();
  out_.covariance.topLeftCorner<3, 3>() = config_.joint_angle_variance * JJt;
  out_.covariance.bottomRightCorner<3, 3>() = config_.joint_velocity_variance * JJt;
}

}  // namespace ow

// The one forward pass shared by the kinematics algorithms (private header).
#pragma once

#include <cassert>
#include <cmath>

#include "ow/estimator/fast_math.hpp"
#include "ow/estimator/kinematics/kinematics_data.hpp"
#include "ow/estimator/kinematics/robot_model.hpp"

namespace ow::kin_detail {

/// how far a pass goes: link poses; + CoM; + CoM Jacobian
enum class Pass { kPoses, kCom, kJacobian };

/// Rotation by `angle` (rad) about the unit axis `a` (Rodrigues), elementary axes fast.
inline Eigen::Matrix3d axisRotation(const Eigen::Vector3d& a, double angle) noexcept {
  double s, c;
  sinCos(angle, s, c);
  const double t = 1.0 - c;
  Eigen::Matrix3d R;
  R << t * a.x() * a.x() + c, t * a.x() * a.y() - s * a.z(), t * a.x() * a.z() + s * a.y(),
      t * a.x() * a.y() + s * a.z(), t * a.y() * a.y() + c, t * a.y() * a.z() - s * a.x(),
      t * a.x() * a.z() - s * a.y(), t * a.y() * a.z() + s * a.x(), t * a.z() * a.z() + c;
  return R;
}

/// W_R_J · axisRotation(a, angle) into `out`. For the unit axes x, y, z (every joint of the
/// project's humanoid) only the non-zero terms of the product are formed: the zero entries of the
/// elementary rotation contribute exact zeros to Eigen's sums, so the result is the same to the
/// bit (up to the sign of an exact zero) at a third of the multiplications; other axes take
/// the general product.
/// Returns the unit axis' index (0, 1, 2), −1 for another axis.
inline int rotateAboutAxis(const Eigen::Matrix3d& W_R_J, const Eigen::Vector3d& a, double angle,
                           Eigen::Matrix3d& out) noexcept {
  const int unit = a.x() == 1.0 && a.y() == 0.0 && a.z() == 0.0   ? 0
                   : a.x() == 0.0 && a.y() == 1.0 && a.z() == 0.0 ? 1
                   : a.x() == 0.0 && a.y() == 0.0 && a.z() == 1.0 ? 2
                                                                  : -1;
  if (unit < 0) {
    out.noalias() = W_R_J * axisRotation(a, angle);
    return unit;
  }
  double s, c;
  sinCos(angle, s, c);
  // the axis entry of axisRotation: t·1·1 + c with t = 1 − c (not 1: the same rounding)
  const double d = (1.0 - c) + c;
  // columns (u, v) spanning the plane of rotation, in the right-handed order of the axis
  const int u = (unit + 1) % 3;
  const int v = (unit + 2) % 3;
  out.col(unit) = W_R_J.col(unit) * d;
  out.col(u) = W_R_J.col(u) * c + W_R_J.col(v) * s;
  out.col(v) = W_R_J.col(u) * (-s) + W_R_J.col(v) * c;
  return unit;
}

/// Link poses in W (forward, parents first), then subtree Σ m·c (backward), CoM, and Jacobian
/// columns ∂c/∂q_i = a_i × (Σ_sub m·c − m_sub p_i) / M (revolute), a_i m_sub / M (prismatic).
template <Pass kPass>
inline void comPass(const RobotModel& model, KinematicsData& data, const Eigen::Matrix4d& W_T_B,
                    const Eigen::Ref<const Eigen::VectorXd>& q) noexcept {
  assert(q.size() == model.nq());
  const int n = model.nlinks();
  const Link* links = model.links.data();
  Eigen::Matrix3d* W_R_L = data.W_R_L.data();
  Eigen::Vector3d* W_p_L = data.W_p_L.data();
  Eigen::Vector3d* mc = data.subtree_mc.data();
  data.W_T_B = W_T_B;

  // root link = floating base
  W_R_L[0] = W_T_B.topLeftCorner<3, 3>();
  W_p_L[0] = W_T_B.topRightCorner<3, 1>();
  if constexpr (kPass != Pass::kPoses) {
    mc[0].noalias() = links[0].mass * (W_p_L[0] + W_R_L[0] * links[0].L_p_C);
  }

  // forward: each link from its parent through the joint origin and the joint motion
  for (int k = 1; k < n; ++k) {
    const Link& link = links[k];
    const Eigen::Matrix3d& W_R_P = W_R_L[link.parent];
    W_p_L[k].noalias() = W_p_L[link.parent] + W_R_P * link.P_p_J;
    Eigen::Matrix3d W_R_J;
    if (link.has_origin_rotation) {
      W_R_J.noalias() = W_R_P * link.P_R_J;
    } else {
      W_R_J = W_R_P;
    }
    switch (link.joint_type) {
      case JointType::kFixed:
        W_R_L[k] = W_R_J;
        break;
      case JointType::kRevolute:
      case JointType::kContinuous: {
        [[maybe_unused]] const int unit =
            rotateAboutAxis(W_R_J, link.J_axis, q[link.q_index], W_R_L[k]);
        // the axis in W, W_R_J J_axis: for a unit axis the column of W_R_J
        if constexpr (kPass == Pass::kJacobian) {
          if (unit >= 0) {
            data.W_axis[k] = W_R_J.col(unit);
          } else {
            data.W_axis[k].noalias() = W_R_J * link.J_axis;
          }
        }
        break;
      }
      case JointType::kPrismatic: {
        W_R_L[k] = W_R_J;
        const Eigen::Vector3d axis = W_R_P * link.P_axis;
        W_p_L[k] += q[link.q_index] * axis;
        if constexpr (kPass == Pass::kJacobian) data.W_axis[k] = axis;
        break;
      }
    }
    if constexpr (kPass != Pass::kPoses) {
      mc[k].noalias() = link.mass * (W_p_L[k] + W_R_L[k] * link.L_p_C);
    }
  }
  if constexpr (kPass == Pass::kPoses) return;

  // backward: subtree Σ m·c, children before parents
  for (int k = n - 1; k > 0; --k) mc[links[k].parent] += mc[k];
  const double inv_mass = 1.0 / model.total_mass;
  data.W_p_M = inv_mass * mc[0];
  if constexpr (kPass != Pass::kJacobian) return;

  // CoM Jacobian columns, one per movable joint
  const int nq = model.nq();
  for (int i = 0; i < nq; ++i) {
    const int k = model.movable_links[i];
    const Link& link = links[k];
    if (link.joint_type == JointType::kPrismatic) {
      data.J_M_q.col(i) = (link.subtree_mass * inv_mass) * data.W_axis[k];
    } else {
      data.J_M_q.col(i) = inv_mass * data.W_axis[k].cross(mc[k] - link.subtree_mass * W_p_L[k]);
    }
  }
}

}  // namespace ow::kin_detail

// The one forward pass shared by the kinematics algorithms (private header).
#pragma once

#include <cassert>
#include <cmath>

#include <Eigen/Geometry>

#include "ow/estimator/kinematics/kinematics_data.hpp"
#include "ow/estimator/kinematics/robot_model.hpp"

namespace ow::kin_detail {

/// how far a pass goes: link poses; + CoM; + CoM Jacobian
enum class Pass { kPoses, kCom, kJacobian };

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
        // the joint's rotation about its unit axis, and that axis in W
        W_R_L[k].noalias() =
            W_R_J * Eigen::AngleAxisd(q[link.q_index], link.J_axis).toRotationMatrix();
        if constexpr (kPass == Pass::kJacobian) data.W_axis[k].noalias() = W_R_J * link.J_axis;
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

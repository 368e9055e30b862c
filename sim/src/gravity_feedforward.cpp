#include "ow/sim/gravity_feedforward.hpp"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

namespace ow::sim {

GravityFeedForward::GravityFeedForward(const mjModel* model, const std::string& base_body,
                                       const std::array<std::string, 2>& foot_bodies,
                                       const std::vector<int>& qpos_adr)
    : m_(model), qpos_adr_(qpos_adr) {
  const int base = mj_name2id(m_, mjOBJ_BODY, base_body.c_str());
  if (base < 0 || m_->body_jntnum[base] < 1 || m_->jnt_type[m_->body_jntadr[base]] != mjJNT_FREE) {
    throw std::invalid_argument("GravityFeedForward: expected a body '" + base_body +
                                "' with a free joint");
  }
  base_dof_ = m_->jnt_dofadr[m_->body_jntadr[base]];
  base_qpos_ = m_->jnt_qposadr[m_->body_jntadr[base]];
  for (std::size_t k = 0; k < 2; ++k) {
    feet_[k] = mj_name2id(m_, mjOBJ_BODY, foot_bodies[k].c_str());
    if (feet_[k] < 0) {
      throw std::invalid_argument("GravityFeedForward: expected a body '" + foot_bodies[k] + "'");
    }
  }
  // each hinge's dof, from its qpos address
  for (int adr : qpos_adr_) {
    int dof = -1;
    for (int j = 0; j < m_->njnt; ++j) {
      if (m_->jnt_qposadr[j] == adr) dof = m_->jnt_dofadr[j];
    }
    dof_adr_.push_back(dof);
  }
  d_ = mj_makeData(m_);
  bias_.resize(static_cast<std::size_t>(m_->nv));
  jacp_.resize(static_cast<std::size_t>(3 * m_->nv));
  jacr_.resize(static_cast<std::size_t>(3 * m_->nv));
}

GravityFeedForward::~GravityFeedForward() {
  mj_deleteData(d_);
}

bool GravityFeedForward::compute(const Eigen::Ref<const Eigen::VectorXd>& q, double yaw,
                                 const std::array<double, 2>& weight,
                                 Eigen::Ref<Eigen::VectorXd> tau) noexcept {
  // the scratch state: base upright at the heading, the measured joints, at rest
  mju_copy(d_->qpos, m_->qpos0, m_->nq);
  d_->qpos[base_qpos_ + 3] = std::cos(0.5 * yaw);
  d_->qpos[base_qpos_ + 4] = 0.0;
  d_->qpos[base_qpos_ + 5] = 0.0;
  d_->qpos[base_qpos_ + 6] = std::sin(0.5 * yaw);
  for (std::size_t i = 0; i < qpos_adr_.size(); ++i) {
    d_->qpos[qpos_adr_[i]] = q[static_cast<Eigen::Index>(i)];
  }
  mju_zero(d_->qvel, m_->nv);
  mj_kinematics(m_, d_);
  mj_comPos(m_, d_);
  // gravity forces c(q) (zero velocity, zero acceleration)
  mj_rne(m_, d_, 0, bias_.data());
  tau.setZero();
  for (std::size_t i = 0; i < dof_adr_.size(); ++i) {
    tau[static_cast<Eigen::Index>(i)] = bias_[static_cast<std::size_t>(dof_adr_[i])];
  }
  // each foot's wrench from its share of the base rows, its joints' part subtracted
  using Jac = Eigen::Map<const Eigen::Matrix<mjtNum, 3, Eigen::Dynamic, Eigen::RowMajor>>;
  const Eigen::Map<const Eigen::Matrix<mjtNum, 6, 1>> c_base(bias_.data() + base_dof_);
  for (std::size_t k = 0; k < 2; ++k) {
    if (!(weight[k] > 0.0)) continue;
    mj_jacBody(m_, d_, jacp_.data(), jacr_.data(), feet_[k]);
    const Jac Jp(jacp_.data(), 3, m_->nv), Jr(jacr_.data(), 3, m_->nv);
    Eigen::Matrix<double, 6, 6> A;  // A = J_k,baseᵀ: rows base dofs, columns (force, torque)
    A.leftCols<3>() = Jp.middleCols<6>(base_dof_).transpose();
    A.rightCols<3>() = Jr.middleCols<6>(base_dof_).transpose();
    const Eigen::PartialPivLU<Eigen::Matrix<double, 6, 6>> lu(A);
    if (!(std::abs(lu.determinant()) > 1e-12)) {
      tau.setZero();
      return false;
    }
    const Eigen::Matrix<double, 6, 1> F = lu.solve(weight[k] * c_base);
    for (std::size_t i = 0; i < dof_adr_.size(); ++i) {
      const int v = dof_adr_[i];
      tau[static_cast<Eigen::Index>(i)] -= Jp.col(v).dot(F.head<3>()) + Jr.col(v).dot(F.tail<3>());
    }
  }
  return true;
}

}  // namespace ow::sim

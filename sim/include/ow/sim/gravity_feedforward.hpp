// Gravity and contact feed-forward of a standing or walking robot (robot side, from the model):
// the joint torques that hold the robot still at its measured joint angles with its weight shared
// by the feet in given proportions,
//   c(q) = τ + Σ_k J_kᵀ F_k           (statics, F_k the ground wrench on foot k at its origin)
//   base rows:  J_k,baseᵀ F_k = w_k c_base(q)    (each foot carries its share w_k of the weight)
//   joint rows: τ = c_joints(q) − Σ_k J_k,jointsᵀ F_k
// with c(q) MuJoCo's gravity forces (mj_rne at zero velocity) on a scratch mjData of the model,
// the base upright at a given heading. The scratch data is made once; compute() allocates nothing.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace ow::sim {

/// Joint torques that hold the robot's weight on its feet (N m, controller joint order).
class GravityFeedForward {
 public:
  /// For `model` (not owned; it must outlive this) with the free joint of `base_body`, the
  /// hinges at `qpos_adr` (controller order) and the feet `foot_bodies` {left, right}. Throws
  /// std::invalid_argument if a body is missing or the base has no free joint.
  GravityFeedForward(const mjModel* model, const std::string& base_body,
                     const std::array<std::string, 2>& foot_bodies,
                     const std::vector<int>& qpos_adr);
  ~GravityFeedForward();
  GravityFeedForward(const GravityFeedForward&) = delete;
  GravityFeedForward& operator=(const GravityFeedForward&) = delete;

  /// The torques for joint angles `q` (rad), base heading `yaw` (rad, upright) and the feet's
  /// shares `weight` {left, right} (≥ 0, sum 1) into `tau`; returns false (τ = 0) if a
  /// foot's 6×6 statics is singular.
  bool compute(const Eigen::Ref<const Eigen::VectorXd>& q, double yaw,
               const std::array<double, 2>& weight, Eigen::Ref<Eigen::VectorXd> tau) noexcept;

 private:
  const mjModel* m_;
  mjData* d_ = nullptr;
  int base_dof_ = 0;
  int base_qpos_ = 0;
  std::array<int, 2> feet_{};
  std::vector<int> qpos_adr_, dof_adr_;
  std::vector<mjtNum> bias_, jacp_, jacr_;
};

}  // namespace ow::sim

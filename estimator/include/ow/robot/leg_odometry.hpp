// Leg odometry: the robot-side forward kinematics (FKM) for the CoMM inputs — the URDF model,
// measured (or commanded) joints, and OpenWalker's stance-foot anchoring instead of a measured base
// pose.
//
//   W_p_B = Σ w_i (W_p_Fi − W_R_B B_p_Fi(q)) / Σ w_i        (feet fixed where they stand)
//   W_c   = W_p_B + W_R_B B_p_M(q)
//   W_ċ   = Σ w_i [ω × W_R_B (B_p_M − B_p_Fi) + W_R_B (J_M − J_Fi) q̇] / Σ w_i
// The velocity is the anchoring differentiated with each stance foot at rest: ω the base angular
// velocity in W, J_M the CoM Jacobian and J_Fi the foot-origin Jacobian, both in the base frame B.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "ow/estimator/kinematics/kinematics.hpp"
#include "ow/estimator/types.hpp"

namespace ow {

/// Names and noise figures the leg odometry needs; defaults match the generated owcomm humanoid
/// URDF.
struct LegOdometryConfig {
  std::string left_foot_link = "l_foot";
  std::string right_foot_link = "r_foot";
  std::string imu_link = "imu";
  /// per-joint angle variance of the encoders (rad²), e.g. LSB²/12; ≤ 0: no covariance output
  double joint_angle_variance = 0.0;
  /// per-joint velocity variance of the finite-difference velocities ((rad/s)²), e.g. 2·LSB²/12/T²
  double joint_velocity_variance = 0.0;
};

/// Where LegOdometry::update() takes the base orientation from.
enum class OdometryOrientation {
  kGiven,       ///< W_R_B and ω_B are inputs (from the IMU, or from the fused base attitude)
  kStanceFoot,  ///< from the heavier stance foot's anchored orientation and the joints
};

/// A stance foot that may be rolling about a point of its sole (its CoP at an edge): the FKM then
/// takes the foot's orientation from the base orientation and the leg instead of "flat where it
/// started", and swings the foot's origin about that point.
struct FootPivot {
  bool active = false;
  /// pivot point in the foot link's frame (m), e.g. the CoP on the sole
  Eigen::Vector3d F_p = Eigen::Vector3d::Zero();
};

/// Leg odometry result, all in W.
struct LegOdometryOutput {
  /// CoM pose: rotation W_R_B (the base orientation), position W_c (m)
  HomogeneousTransformation W_T_M = HomogeneousTransformation::Identity();
  /// CoM twist [W_ċ (m/s); ω_B (rad/s)]
  CartesianVelocity W_v_M = CartesianVelocity::Zero();
  /// reconstructed base pose W_T_B
  HomogeneousTransformation W_T_B = HomogeneousTransformation::Identity();
  /// base twist [W_v_B (m/s, velocity of the base origin); ω_B (rad/s)], the stance feet at rest
  CartesianVelocity W_v_B = CartesianVelocity::Zero();
  /// IMU link position W_p_I (m)
  Eigen::Vector3d W_p_I = Eigen::Vector3d::Zero();
  /// lever arm W_r_IM = W_c − W_p_I (m)
  Eigen::Vector3d W_r_IM = Eigen::Vector3d::Zero();
  /// base orientation the heavier stance foot gives through the leg joints (whatever the source
  /// used), and which foot that is (0 left, 1 right)
  Eigen::Matrix3d W_R_B_stance = Eigen::Matrix3d::Identity();
  int stance_foot = 0;
  /// that foot's anchored orientation W_R_F (W_R_B_stance = W_R_F · B_R_Fᵀ)
  Eigen::Matrix3d W_R_F_stance = Eigen::Matrix3d::Identity();
  /// the base's angular velocity (in B, rad/s) with that foot at rest: from the leg joints' rates
  Eigen::Vector3d B_omega_B_stance = Eigen::Vector3d::Zero();
  /// covariance of [W_c; W_ċ] from the encoder noise through the relative CoM Jacobian; NaN when
  /// the config gives no variances
  Eigen::Matrix<double, 6, 6> covariance =
      Eigen::Matrix<double, 6, 6>::Constant(std::numeric_limits<double>::quiet_NaN());
};

/// Stance weights {left, right} (≥ 0) normalized to sum 1, as LegOdometry::update() anchors with
/// them; both 0 (no foot loaded): {0.5, 0.5}.
std::array<double, 2> normalizedWeights(const std::array<double, 2>& weights) noexcept;

/// `W_R_F` turned by the smallest rotation (about a horizontal axis) that makes its z axis — a
/// sole's normal — vertical: the heading about the vertical is kept.
Eigen::Matrix3d levelled(const Eigen::Matrix3d& W_R_F) noexcept;

/// Stance-anchored FKM over a RobotModel. Sized in the constructor; update() allocates nothing.
class LegOdometry {
 public:
  /// FKM for `model` (must outlive it) fed joints in the order `source_joint_names` (e.g.
  /// MuJoCo's hinge order); throws std::invalid_argument for unknown links or joints.
  LegOdometry(const RobotModel& model, std::span<const std::string> source_joint_names,
              const LegOdometryConfig& config = {});

  /// Sets where the feet stand: foot link origins W_p_F (m) and orientations W_R_F.
  void setFootAnchors(const Eigen::Vector3d& W_p_left, const Eigen::Matrix3d& W_R_left,
                      const Eigen::Vector3d& W_p_right, const Eigen::Matrix3d& W_R_right) noexcept;

  /// Computes the CoM state from joint angles `q` (rad) and velocities `dq` (rad/s) in source
  /// order, the stance weights {left, right} (≥ 0, not both 0) and, for kGiven, the base
  /// orientation W_R_B and angular velocity W_ω_B (rad/s), and optionally which stance feet pivot
  /// about a point of their sole (FootPivot; meaningful with a given orientation); returns
  /// output().
  const LegOdometryOutput& update(const Eigen::Ref<const Eigen::VectorXd>& q,
                                  const Eigen::Ref<const Eigen::VectorXd>& dq,
                                  const std::array<double, 2>& weights, OdometryOrientation source,
                                  const Eigen::Matrix3d& W_R_B = Eigen::Matrix3d::Identity(),
                                  const Eigen::Vector3d& W_omega_B = Eigen::Vector3d::Zero(),
                                  const std::array<FootPivot, 2>* pivots = nullptr) noexcept;

  /// Re-anchors foot `i` (0 left, 1 right) where the last update's base pose and joints put it
  /// (e.g. after it lifted and landed elsewhere); its orientation then is W_R_B B_R_F.
  void reanchorFoot(int i) noexcept;

  /// Levels foot `i`'s anchored orientation by the smallest rotation that makes its sole
  /// horizontal (heading about the vertical kept), its anchored position unchanged: for a foot that
  /// lies flat on the (level) ground again after landing with the tilt it was re-anchored with (on
  /// its toe, say).
  void levelFoot(int i) noexcept;

  /// Moves foot `i`'s anchor vertically so that the point `F_p` of its sole (in the foot link's
  /// frame) is at height `z` in W, its orientation unchanged: a levelled foot put on a floor of
  /// known height.
  void setFootHeight(int i, const Eigen::Vector3d& F_p, double z) noexcept;

  const LegOdometryOutput& output() const noexcept { return out_; }
  /// anchored position W_p_F (m) and orientation W_R_F of foot i (0 left, 1 right)
  const Eigen::Vector3d& footPosition(int i) const noexcept { return feet_[i & 1].W_p; }
  const Eigen::Matrix3d& footOrientation(int i) const noexcept { return feet_[i & 1].W_R; }
  /// pose of foot i's link frame in the base frame B at the last update's joints (m)
  const Eigen::Vector3d& B_p_foot(int i) const noexcept {
    return data_.W_p_L[static_cast<std::size_t>(feet_[i & 1].link)];
  }
  const Eigen::Matrix3d& B_R_foot(int i) const noexcept {
    return data_.W_R_L[static_cast<std::size_t>(feet_[i & 1].link)];
  }
  const RobotModel& model() const noexcept { return *model_; }
  /// joint angles in model order of the last update (rad)
  const Eigen::VectorXd& modelQ() const noexcept { return q_; }
  /// updates that reused the previous base-frame kinematics because q and q̇ were bit-identical
  /// to the previous update's (the result is the same either way; this only counts the saving)
  std::int64_t reusedPasses() const noexcept { return reused_passes_; }

 private:
  struct ChainJoint {
    int link;     // link moved by the joint
    int q_index;  // its coordinate
  };
  struct Foot {
    int link = -1;
    std::vector<ChainJoint> chain;  // joints from the root to the foot
    // per chain joint: axis × (p_F − p_joint), the foot origin's Jacobian column in B (computed
    // with the pass, reused by the covariance)
    std::vector<Eigen::Vector3d> B_J_v;
    Eigen::Vector3d W_p = Eigen::Vector3d::Zero();
    Eigen::Matrix3d W_R = Eigen::Matrix3d::Identity();
    // per-update scratch in B
    Eigen::Vector3d B_v_rel = Eigen::Vector3d::Zero();
    Eigen::Vector3d B_omega_rel = Eigen::Vector3d::Zero();
  };

  // stages of update(): the kinematics in B (reused while q, q̇ repeat), the anchoring of the base
  // and the CoM on the stance feet, the encoder noise through the relative CoM Jacobian
  void baseFramePass(const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>& dq) noexcept;
  void anchor(const Eigen::Matrix3d& R, const Eigen::Vector3d& omega,
              const std::array<double, 2>& w, const std::array<FootPivot, 2>* pivots) noexcept;
  void propagateCovariance(const Eigen::Matrix3d& R, const std::array<double, 2>& w) noexcept;

  const RobotModel* model_;
  LegOdometryConfig config_;
  JointIndexMap map_;
  KinematicsData data_;
  std::array<Foot, 2> feet_;
  int imu_link_ = -1;
  Eigen::VectorXd q_, dq_;
  // q and q̇ of the last base-frame pass in source order, to reuse it when they repeat
  Eigen::VectorXd q_source_, dq_source_;
  bool has_pass_ = false;
  std::int64_t reused_passes_ = 0;
  Eigen::Matrix<double, 3, Eigen::Dynamic> J_rel_;
  LegOdometryOutput out_;
};

}  // namespace ow

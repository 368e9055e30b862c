// Closed-form inverse kinematics of a 6-DoF leg with intersecting hip axes (yaw z, roll x,
// pitch y at one point) and intersecting ankle axes (pitch y, roll x at the foot link origin),
// after Kajita et al., "Introduction to Humanoid Robotics" (2014), §2.5 (IK_leg), and a swing
// foot trajectory. Frames: P = pelvis (base body) frame; a foot pose is its foot link origin (the
// ankle) and orientation in P. Angles rad, lengths m. Allocates nothing; no MuJoCo.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <limits>

namespace ow::sim {

/// The leg's geometry in the pelvis frame P.
struct LegGeometry {
  /// hip joint centre in P (m)
  Eigen::Vector3d P_p_hip = Eigen::Vector3d::Zero();
  /// hip-to-knee and knee-to-ankle lengths along −z of the zero posture (m)
  double thigh = 0.38;
  double shank = 0.38;
};

/// Joint angles of one leg in chain order: hip yaw, hip roll, hip pitch, knee, ankle pitch,
/// ankle roll (rad).
using LegAngles = Eigen::Matrix<double, 6, 1>;

/// Forward kinematics: the ankle position in P (m) and the foot orientation P_R_F of `q`.
void legForwardKinematics(const LegGeometry& leg, const LegAngles& q, Eigen::Vector3d& P_p_ankle,
                          Eigen::Matrix3d& P_R_F) noexcept;

/// Inverse kinematics: the angles that put the ankle at `P_p_ankle` with foot orientation
/// `P_R_F`, with the knee bent forward (knee ≥ 0). Returns false (and a stretched knee, the
/// nearest pose) if the ankle is out of reach.
bool legInverseKinematics(const LegGeometry& leg, const Eigen::Vector3d& P_p_ankle,
                          const Eigen::Matrix3d& P_R_F, LegAngles& q) noexcept;

/// A 6-hinge leg of any geometry, for the robots whose hips and ankles are not LegGeometry's
/// intersecting yaw-roll-pitch chain (the G1's hip is pitch-roll-yaw, with offsets between the
/// axes): each hinge's frame at zero angle relative to the previous one's (the first's relative
/// to P), its axis in that frame, then the foot link origin relative to the last hinge's frame.
/// The foot's orientation is given as its sole's: the foot link's times the transpose of its
/// orientation at zero angles (the robot's zero posture stands on flat soles), so it is the
/// identity for an upright pelvis over flat feet, as LegGeometry's foot frame.
struct LegChain {
  std::array<Eigen::Isometry3d, 6> link{};
  std::array<Eigen::Vector3d, 6> axis{};
  Eigen::Isometry3d foot = Eigen::Isometry3d::Identity();
  /// the foot link's orientation in P at zero angles
  Eigen::Matrix3d foot_neutral = Eigen::Matrix3d::Identity();
  /// each hinge's range [lower, upper] (rad; ±infinity where unlimited): the IK stays inside,
  /// so a stretched knee bends the way the joint can
  std::array<Eigen::Vector2d, 6> range{};
  /// where the IK starts over when it does not converge from the last angles: the knee (the
  /// fourth hinge of a 6-DoF leg) bent, since at a stretched knee the leg's length has no
  /// gradient (a robot standing on straight legs, then lowered to walk, starts there)
  LegAngles restart = LegAngles::Zero();
  LegChain() {
    range.fill(Eigen::Vector2d(-std::numeric_limits<double>::infinity(),
                               std::numeric_limits<double>::infinity()));
  }
};

/// Forward kinematics of a LegChain: the foot link origin in P and the sole's orientation.
void legForwardKinematics(const LegChain& leg, const LegAngles& q, Eigen::Vector3d& P_p_ankle,
                          Eigen::Matrix3d& P_R_F) noexcept;

/// Inverse kinematics of a LegChain by damped least squares on the 6-D pose error (the
/// geometric Jacobian from the chain's frames), from the angles in `q` (the previous solution: a
/// walking leg moves little per tick) to those putting the foot link at `P_p_ankle` with the sole
/// at `P_R_F`, each step clamped into the joints' ranges. At most kLegChainIterations steps;
/// returns whether the error fell below 1e-9 (m, rad). Allocates nothing.
inline constexpr int kLegChainIterations = 50;
bool legInverseKinematics(const LegChain& leg, const Eigen::Vector3d& P_p_ankle,
                          const Eigen::Matrix3d& P_R_F, LegAngles& q) noexcept;

/// A swing foot's planned position and heading at one instant (W, m, rad).
struct SwingPoint {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double yaw = 0.0;
};

/// The quintic blend 10s³ − 15s⁴ + 6s⁵ of s clamped to [0, 1]: from 0 to 1 with zero velocity
/// and acceleration at both ends.
double quinticBlend(double s) noexcept;

/// Swing foot at progress s ∈ [0, 1] from (lift, lift_yaw) to (land, land_yaw): horizontal
/// position and yaw by the quintic blend 10s³ − 15s⁴ + 6s⁵ (zero velocity and acceleration at
/// both ends), height `height` · 64 s³ (1 − s)³ above the straight line between the two (zero
/// velocity at both ends, `height` at s = ½). s is clamped to [0, 1].
SwingPoint swingFoot(const Eigen::Vector3d& lift, double lift_yaw, const Eigen::Vector3d& land,
                     double land_yaw, double height, double s) noexcept;

}  // namespace ow::sim

// Foot contacts from the ankle force/torque sensors: the centre of pressure (CoP) of each foot, and
// whether the foot lies flat, rolls about an edge or carries no weight.
//
// A foot can only roll about an edge of its sole once its CoP has reached that edge, and the ankle
// F/T sensor measures the CoP. So a loaded foot whose CoP is at least an edge margin inside the
// sole, with no ankle torque saturated, is flat; otherwise it may be rolling about its CoP.
#pragma once

#include <Eigen/Core>

namespace ow {

/// Wrench [force (N); torque (N·m)], both expressed in one frame (an F/T sensor's S).
using Wrench = Eigen::Matrix<double, 6, 1>;

/// Per-foot sole rectangle in the F/T sensor frame S (x forward, y left, z up; axes aligned with
/// the foot link frame F), and the sensor's height above the sole (m): what turns an ankle wrench
/// into a CoP. Defaults: the project humanoid's foot.
struct SoleGeometry {
  double x_min = -0.09, x_max = 0.13, y_min = -0.06, y_max = 0.06;
  double sensor_height = 0.04;
  /// the sensor's position in the foot link frame F (m; axes aligned with it)
  Eigen::Vector3d F_p_S = Eigen::Vector3d(0.0, 0.0, -0.04);
};

/// CoP (x, y) in the sensor frame S of a foot from the wrench [f; τ] at the sensor (S frame,
/// either sign convention: the CoP is a ratio) and the sensor height d above the sole:
/// x = −(τ_y + d f_x)/f_z, y = (τ_x − d f_y)/f_z. Returns false if |f_z| is below min_normal_force
/// (or the wrench is not finite).
bool footCop(const Wrench& S_wrench, double sensor_height, double min_normal_force,
             Eigen::Vector2d& S_cop) noexcept;

/// Distance (m) of `S_cop` inside the sole rectangle (negative outside).
double copMargin(const SoleGeometry& sole, const Eigen::Vector2d& S_cop) noexcept;

/// What an ankle F/T reading says about its foot's contact.
struct FootContact {
  /// |f_z| ≥ the minimum normal force, so there is a CoP
  bool loaded = false;
  /// the CoP is at least the edge margin inside the sole and no ankle torque is saturated: the
  /// foot cannot be rolling
  bool flat = false;
  /// the CoP in the foot link frame (m), on the sole; a saturated torque puts it on that edge
  Eigen::Vector3d F_p_cop = Eigen::Vector3d::Zero();
  /// the foot's tilt from the sole's compliance (rotation vector in the foot frame, rad):
  /// [−c_x F_n (y − y_c), c_y F_n (x − x_c), 0] with F_n the normal load and (x_c, y_c) the sole's
  /// centre; zero unless loaded
  Eigen::Vector3d F_tilt = Eigen::Vector3d::Zero();
};

/// Classifies a foot from its sensor wrench [f; τ] (S frame), the sensor's range per axis (a
/// torque at ≥ 99 % of it is saturated: the CoP lies beyond what the sensor can see, e.g. the
/// Axia80's ±20 N·m is 28 mm of CoP under 720 N, so the sole's edge on that side is taken), the
/// minimum normal force for a CoP, the edge margin (m) and the sole compliance (rad/(N·m), see
/// ContactConfig::sole_compliance).
FootContact footContact(const Wrench& S_wrench, const SoleGeometry& sole, const Wrench& range,
                        double min_normal_force, double edge_margin,
                        const Eigen::Vector2d& sole_compliance = Eigen::Vector2d::Zero()) noexcept;

}  // namespace ow

// Robot-side base attitude for the FKM anchoring: the pelvis orientation W_R_B from the gyro,
// corrected by the stance foot's kinematic orientation while that foot is flat on the ground and,
// weakly, by the IMU's own attitude output.
//
// Why: anchoring the CoM at a stance foot needs the base orientation. Taken from the IMU attitude
// (OpenWalker's way) its ≈ 0.5° error tilts the anchored CoM by ≈ 8 mm; taken from the stance foot
// through the leg joints it is exact to encoder precision, but only while the foot is flat — when
// a push rolls the foot onto an edge the foot's tilt goes straight into the CoM (cm). A foot can
// only roll about an edge once its centre of pressure (CoP) has reached it, and the ankle F/T
// sensor measures that CoP. So: the foot's orientation is used while its CoP is at least
// `cop_edge_margin` inside the sole, and gyro integration (bias estimated while the foot was
// flat) carries the orientation across the roll. Each measurement also passes a χ² gate.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ow/estimator/orientation_filter.hpp"

namespace ow::sim {

/// Noise settings of BaseAttitudeFilter (rad, rad/s, per axis).
struct BaseAttitudeConfig {
  /// gyro white-noise density (rad/s/√Hz) and bias random walk (rad/s²/√Hz), from the IMU preset
  double gyro_noise_density = 0.014 * 3.14159265358979323846 / 180.0;
  double gyro_bias_random_walk = 1e-5;
  /// standard deviation of the initial gyro bias (rad/s)
  double initial_gyro_bias_stddev = 0.02;
  /// the IMU attitude output taken as white noise of this standard deviation (rad). Its real
  /// error is a slowly varying offset (≈ 0.5°, τ ≈ 10 s for the BMI088 preset), so it is given a
  /// deliberately large value: it only keeps the orientation from drifting when no foot is flat
  double imu_orientation_stddev = 0.05;
  /// standard deviation of the stance foot's kinematic base orientation (rad): encoder
  /// quantization through the leg chain (≈ √3 · LSB/√12 for a 3-joint pitch chain)
  double kinematic_orientation_stddev = 1e-3;
  /// probability of the χ² gate on each orientation measurement
  double gate_probability = 0.9999;
  /// a foot counts as flat while its CoP is at least this far inside the sole (m)
  double cop_edge_margin = 0.01;
  /// sole compliance (rad per N·m) about the foot's x (roll) and y (pitch) axes: a flat foot
  /// loaded off its sole's centre tilts by c·M, M the ground reaction's moment about the centre
  /// (soft contact here, the rubber sole on a real robot). The stance foot's orientation that
  /// corrects the attitude is the anchored one tilted by this much, not the anchored one. Default:
  /// identified for models/owcomm_humanoid.xml's MuJoCo contact by a least-squares fit of foot
  /// tilt on moment over four push scenarios (the test FootCop.SoleTiltFromComplianceMatchesMujoco
  /// checks it); the ratio roll/pitch ≈ (length/width)², as for a bed of springs. 0 = rigid
  Eigen::Vector2d sole_compliance = Eigen::Vector2d(2.7e-4, 7.5e-5);
  /// the sole is viscoelastic: its tilt follows c·M through a first-order lag of this time
  /// constant (s); identified with the compliance (residual tilt 0.16 → 0.09 mrad in pitch, 0.37 →
  /// 0.16 mrad in roll against a static model), and MuJoCo's contact time constant (solref) is
  /// 0.02 s too
  double sole_time_constant = 0.02;
  /// after this many consecutive ticks with a flat stance foot whose orientation the gate
  /// rejected while the IMU attitude was closer to the foot's than to the filter's and the
  /// filter more than imu_orientation_stddev from the IMU's, the attitude
  /// restarts from that foot (zero gyro bias, initial variances): a wrong bias estimate otherwise
  /// walks the attitude out of the gate for good (seen with the MPU-6050's ±20 °/s zero-rate
  /// offset). Without the IMU's vote a foot anchored wrongly (landed on its toe) would restart it
  /// wrongly
  int max_kinematic_rejections = 100;
};

/// Per-foot sole rectangle in the F/T sensor frame S (x forward, y left, z up), and the sensor's
/// height above the sole (m): what turns an ankle wrench into a CoP.
struct SoleGeometry {
  double x_min = -0.09, x_max = 0.13, y_min = -0.06, y_max = 0.06;
  double sensor_height = 0.04;
  /// the sensor's position in the foot link frame (m; axes aligned with it)
  Eigen::Vector3d F_p_S = Eigen::Vector3d(0.0, 0.0, -0.04);
};

/// CoP (x, y) in the sensor frame S of a foot from the wrench [f; τ] at the sensor (S frame,
/// either sign convention: the CoP is a ratio) and the sensor height d above the sole:
/// x = −(τ_y + d f_x)/f_z, y = (τ_x − d f_y)/f_z. Returns false if |f_z| is below min_normal_force.
bool footCop(const Eigen::Matrix<double, 6, 1>& S_wrench, double sensor_height,
             double min_normal_force, Eigen::Vector2d& S_cop) noexcept;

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
/// BaseAttitudeConfig::sole_compliance).
FootContact footContact(const Eigen::Matrix<double, 6, 1>& S_wrench, const SoleGeometry& sole,
                        const Eigen::Matrix<double, 6, 1>& range, double min_normal_force,
                        double edge_margin,
                        const Eigen::Vector2d& sole_compliance = Eigen::Vector2d::Zero()) noexcept;

/// Gyro-propagated base attitude corrected by a flat stance foot and the IMU attitude. Works on
/// the IMU frame I (W_R_I) like the CoMM's orientation filter; B_R_I is the IMU mounting in the
/// base. No allocation; every method is noexcept.
class BaseAttitudeFilter {
 public:
  BaseAttitudeFilter(const BaseAttitudeConfig& config, const Eigen::Matrix3d& B_R_I) noexcept;

  /// Starts from base orientation W_R_B (e.g. the stance foot's at t = 0).
  void reset(const Eigen::Matrix3d& W_R_B) noexcept;
  bool initialized() const noexcept { return initialized_; }

  /// Propagates with the gyro I_ω (rad/s, in I) over dt (s).
  void predict(const Eigen::Vector3d& I_omega, double dt) noexcept;

  /// Corrects with the IMU attitude W_q_I (null: none this tick) and the stance foot's kinematic
  /// base orientation W_R_B (null: no foot flat). Returns what was used; restarts from W_R_B
  /// after max_kinematic_rejections gated ones in a row that the IMU attitude sided with.
  ow::OrientationCorrection correct(const Eigen::Quaterniond* imu_W_q_I,
                                    const Eigen::Matrix3d* kinematic_W_R_B) noexcept;

  /// estimated base orientation W_R_B and bias-corrected base angular velocity in W (rad/s) for
  /// the last gyro sample
  Eigen::Matrix3d baseOrientation() const noexcept;
  Eigen::Vector3d baseAngularVelocity() const noexcept;
  /// estimated gyro bias (rad/s, in I) and orientation standard deviation (rad)
  const Eigen::Vector3d& gyroBias() const noexcept { return filter_.gyroBias(); }
  double orientationStddev() const noexcept;
  /// restarts from the stance foot after repeated gate rejections, since construction
  int restarts() const noexcept { return restarts_; }

 private:
  BaseAttitudeConfig config_;
  Eigen::Matrix3d B_R_I_;
  ow::OrientationFilter filter_;
  Eigen::Vector3d last_gyro_ = Eigen::Vector3d::Zero();
  bool initialized_ = false;
  int kinematic_rejections_ = 0;
  int restarts_ = 0;
};

}  // namespace ow::sim

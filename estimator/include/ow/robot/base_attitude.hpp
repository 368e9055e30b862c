// Robot-side base attitude for the leg odometry's anchoring: the pelvis orientation W_R_B from the
// gyro, corrected by the stance foot's kinematic orientation while that foot is flat on the ground
// and, weakly, by the IMU's own attitude output.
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

namespace ow {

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
  /// after this many consecutive ticks with a flat stance foot whose orientation the gate
  /// rejected while the IMU attitude was closer to the foot's than to the filter's and the
  /// filter more than imu_orientation_stddev from the IMU's, the attitude
  /// restarts from that foot (zero gyro bias, initial variances): a wrong bias estimate otherwise
  /// walks the attitude out of the gate for good (seen with the MPU-6050's ±20 °/s zero-rate
  /// offset). Without the IMU's vote a foot anchored wrongly (landed on its toe) would restart it
  /// wrongly
  int max_kinematic_rejections = 100;
  /// the restart also comes after this many gated flat-foot orientations (not necessarily in a
  /// row) once they drift away from the filter at a significant least-squares rate and the IMU
  /// attitude has moved away from the filter by the same rotation since the run began (within
  /// half of it): a gyro bias step, which both sources see as the same ramp, while a foot anchored
  /// wrongly is a constant offset the IMU does not share. The vote above waits for the filter to
  /// be imu_orientation_stddev off: 50 ms at a 1 rad/s bias step, then 100 ticks more, 0.15 rad
  /// in all (fault_gyro_bias_step_large). 20 ticks give the rate to σ_kin √(12/20³)/Δt ≈ 4 % of a
  /// 1 rad/s step with the default σ_kin and a 1 kHz tick; not tuned on a scenario
  int drift_min_rejections = 20;
};

/// Gyro-propagated base attitude corrected by a flat stance foot and the IMU attitude. Works on
/// the IMU frame I (W_R_I) like the CoMM's orientation filter; B_R_I is the IMU mounting in the
/// base. No allocation; every method is noexcept.
class BaseAttitudeFilter {
 public:
  BaseAttitudeFilter(const BaseAttitudeConfig& config, const Eigen::Matrix3d& B_R_I) noexcept;

  /// Starts from base orientation W_R_B (e.g. the stance foot's at t = 0).
  void reset(const Eigen::Matrix3d& W_R_B) noexcept;
  bool initialized() const noexcept { return initialized_; }

  /// Propagates with the gyro I_ω (rad/s, in I) over dt (s); held_rate_stddev as
  /// OrientationFilter::predict's (a gap: kGapRateStddev).
  void predict(const Eigen::Vector3d& I_omega, double dt, double held_rate_stddev = 0.0) noexcept;

  /// Corrects with the IMU attitude W_q_I (null: none this tick) and the stance foot's kinematic
  /// base orientation W_R_B (null: no foot flat). Returns what was used; restarts from W_R_B
  /// after max_kinematic_rejections gated ones in a row that the IMU attitude sided with (a tick
  /// without a flat foot or without the IMU attitude is no vote and breaks no row), or once the
  /// gated ones drift as the IMU attitude does (drift_min_rejections).
  OrientationCorrection correct(const Eigen::Quaterniond* imu_W_q_I,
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
  double gate3_;  ///< χ² threshold of a 3-D orientation residual at gate_probability
  OrientationFilter filter_;
  Eigen::Vector3d last_gyro_ = Eigen::Vector3d::Zero();
  bool initialized_ = false;
  /// whether the IMU attitude drifts from the filter as the gated foot does (see correct())
  bool driftConfirmed(const Eigen::Quaterniond& before, const Eigen::Quaterniond* imu_W_q_I,
                      const Eigen::Quaterniond* kinematic_W_q_I) noexcept;

  int kinematic_rejections_ = 0;
  int restarts_ = 0;
  /// the foot's and the IMU's residuals (rotation vectors, W) at the gated run's first tick with
  /// both; valid while drift_reference_
  Eigen::Vector3d z_kin_ref_ = Eigen::Vector3d::Zero(), z_imu_ref_ = Eigen::Vector3d::Zero();
  bool drift_reference_ = false;
};

}  // namespace ow

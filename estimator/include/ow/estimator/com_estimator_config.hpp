// Settings of the CoM estimator, in physical units (noise densities from the IMU datasheet).
#pragma once

#include <Eigen/Core>

#include <array>
#include <string>

#include "ow/estimator/types.hpp"

namespace ow {

/// How the DCM time constant b = √(Δz/g) obtains Δz.
enum class DcmHeightMode {
  kNominal,  ///< Δz = nominal_com_height, a constant
  /// Δz = filtered CoM z − support_height; nominal_com_height instead (kDcmHeightFallback) when
  /// that is not finite or further than dcm_height_tolerance × nominal_com_height from it
  kFilteredHeight,
};

/// Everything the estimator needs to know, set once. Defaults: a Bosch BMI088 IMU at 1 kHz
/// (datasheet: accelerometer 175 µg/√Hz, gyro 0.014 °/s/√Hz) and encoder-grade kinematics.
struct ComEstimatorConfig {
  // timing
  /// nominal tick period (s); used for the sampled-noise conversions of the outputs
  double nominal_period = 1e-3;
  /// a gap longer than this (s) is flagged kTimestampJump (and still predicted over)
  double max_period = 0.02;
  /// a gap longer than this (s) re-initializes the state from the measurements (kReset)
  double reset_timeout = 0.2;

  // IMU noise (datasheet units)
  /// accelerometer white-noise density (m/s²/√Hz); BMI088: 175 µg/√Hz
  double accel_noise_density = 175e-6 * 9.80665;
  /// accelerometer bias random walk (m/s³/√Hz)
  double accel_bias_random_walk = 1e-4;
  /// gyro white-noise density (rad/s/√Hz); BMI088: 0.014 °/s/√Hz
  double gyro_noise_density = 0.014 * 3.14159265358979323846 / 180.0;
  /// gyro bias random walk (rad/s²/√Hz)
  double gyro_bias_random_walk = 1e-5;
  /// CoM acceleration the rigid-body IMU model does not explain (limbs moving relative to the
  /// pelvis: 2ω×ṙ + r̈, and the residual of the lever-arm terms), as a white-noise density
  /// (m/s²/√Hz). Covered by process noise, not modelled (see com_estimator.cpp).
  double unmodeled_accel_density = 0.01;
  /// the CoM acceleration error the IMU model makes in proportion to the acceleration it measures
  /// (the limbs' relative motion and the low-passes' lag grow with it): white noise of density
  /// κ·|a_in| per axis (κ in √s). It enters only the reported covariances, propagated with the
  /// filter's own gain; the gain is left as unmodeled_accel_density makes it (raising that
  /// instead made the filter trust the noisy kinematics: docs/covariance.md). 0: the reported
  /// covariances are the filter's
  double unmodeled_accel_relative_density = 0.1;
  /// standard deviation of the initial accelerometer bias (m/s²); BMI088 zero-g offset ±20 mg
  double initial_accel_bias_stddev = 0.2;
  /// standard deviation of the initial gyro bias (rad/s); BMI088 zero-rate offset ±1 °/s
  double initial_gyro_bias_stddev = 0.02;

  // kinematic measurements (FKM), encoder noise propagated through the CoM Jacobian
  /// kinematic CoM position standard deviation per axis (m)
  double kinematic_position_stddev = 1e-4;
  /// kinematic CoM velocity standard deviation per axis (m/s)
  double kinematic_velocity_stddev = 0.03;
  /// kinematic CoM-frame orientation standard deviation per axis (rad)
  double kinematic_orientation_stddev = 0.01;
  /// IMU attitude-filter orientation standard deviation per axis (rad)
  double imu_orientation_stddev = 0.005;

  // IMU mounting
  /// orientation of the IMU frame I in the CoM frame M (the base/pelvis orientation)
  Quaternion M_q_I;
  /// position of the IMU in the CoM frame M (m), used for the lever arm r = W_c − W_p_I when the
  /// input does not carry one
  Eigen::Vector3d M_p_I = Eigen::Vector3d::Zero();
  /// add the rigid-body lever-arm terms ω̇×r + ω×(ω×r) to the IMU acceleration
  bool lever_arm_terms = true;
  /// cut-off (Hz) of the two-pole low-pass on the CoM's motion relative to the IMU (the
  /// non-rigid part of the differentiated lever arm, ṙ − ω×r, when the input carries W_r_IM);
  /// its derivative is added to the IMU acceleration. 0 = not modelled (process noise only)
  double relative_motion_cutoff_hz = 20.0;
  /// cut-off (Hz) of the two-pole low-pass on the CoM acceleration the IMU gives the filter (all
  /// terms above, in W). An IMU on the pelvis also feels the pelvis's structural vibration
  /// against the limbs (30–100 Hz, tens of µm: no encoder resolves it), which the CoM does not
  /// share; unfiltered, it is most of the estimate's velocity error standing still. 0 = off
  double accel_input_cutoff_hz = 30.0;
  /// cut-off (Hz) of the first-order low-pass on the differentiated angular velocity (ω̇)
  double angular_accel_cutoff_hz = 15.0;
  /// use the IMU (false: kinematics only, constant-velocity model, e.g. the commanded robot)
  bool use_imu = true;
  /// white acceleration density (m/s²/√Hz) of the constant-velocity model when use_imu is false
  double kinematics_only_accel_density = 2.0;
  /// an IMU channel missing for up to this long (s) is held: the gyro by its last good sample,
  /// the accelerometer by the input's last low-passed value (a held raw sample carries the
  /// pelvis's structural vibration, ±2 m/s² standing: held through a 0.5 s dropout it had run the
  /// CoM velocity to 0.67 m/s). Beyond it the translation predicts with a constant-velocity
  /// model (bias frozen) and the orientation with the kinematic rate, until the IMU is back.
  /// Measured on the harness: docs/scenarios.md, *Fault classes* (fault_imu_dropout*)
  double imu_hold_time = 1.0;
  /// white acceleration density (m/s²/√Hz) of that constant-velocity model: a standing or pushed
  /// humanoid's CoM acceleration, ≈ 1 m/s² over the LIPM time constant √(Δz/g) ≈ 0.3 s
  double imu_dropout_accel_density = 0.5;

  // DCM
  /// Δz of the DCM time constant. Default kFilteredHeight: the robot's own CoM height, so a
  /// crouch or a push that lowers the CoM changes b as it changes the pendulum (1 cm of 0.87 m is
  /// 0.6 % of b). Both robots of a ComModule share it: the commanded robot's height is that of
  /// the commanded posture (noise-free), so real − commanded DCM is the tracking error in c and
  /// in b alike. kNominal for a controller that wants the DCM of its own constant-ω plan.
  DcmHeightMode dcm_height_mode = DcmHeightMode::kFilteredHeight;
  /// nominal CoM height above the support Δz (m); kFilteredHeight's fallback
  double nominal_com_height = 0.85;
  /// height of the support surface in W (m) for kFilteredHeight (W's z of the floor)
  double support_height = 0.0;
  /// kFilteredHeight: a filtered height further than this fraction of nominal_com_height from
  /// it is implausible and the nominal one is used (kDcmHeightFallback). 0.5: below half its
  /// standing height a humanoid sits or lies (no pendulum left to speak of), above 1.5× its legs
  /// cannot reach the floor (a CoM that high is in flight, or a support_height that is not W's
  /// floor); in between b stays within 0.71–1.22 × the nominal b
  double dcm_height_tolerance = 0.5;
  /// gravity magnitude g (m/s²); the gravity vector is (0, 0, −g) in W
  double gravity = 9.81;

  // plausibility: what a sample can be at all (beyond it, it is corrupt, not a measurement)
  /// accelerometer full scale (m/s², per component): a sample with a component at or beyond it
  /// is saturated or corrupt and is not integrated (kImuAccelOutOfRange); BMI088: ±24 g at most
  double accel_full_scale = 24.0 * 9.80665;
  /// gyro full scale (rad/s, per component), as accel_full_scale (kImuGyroOutOfRange);
  /// BMI088: ±2000 °/s at most
  double gyro_full_scale = 2000.0 * 3.14159265358979323846 / 180.0;
  /// a stamp less than this (s) after the last accepted one rejects the tick
  /// (kTimestampTooClose): a repeated or duplicated sample, not a time step
  double min_period = 1e-4;
  /// a kinematic CoM position component farther than this (m) from W's origin is left out
  /// (kPositionImplausible)
  double max_com_distance = 1e4;
  /// a kinematic CoM velocity component faster than this (m/s) is left out
  /// (kVelocityImplausible)
  double max_com_speed = 10.0;
  /// an input lever arm W_r_IM longer than this (m) is not used (kLeverArmRejected)
  double max_lever_arm = 5.0;

  // robustness
  /// probability of the χ² innovation gate (per measurement group)
  double gate_probability = 0.9999;
  /// a kinematic group whose NIS is between the gate and gate × this factor is used with its
  /// noise inflated to put it on the gate (kPositionDownweighted / kVelocityDownweighted); only
  /// beyond the product is it rejected. 1 = reject everything beyond the gate
  double gate_downweight_factor = 100.0;
  /// consecutive ticks with a gated kinematic position before the position is reset, with a
  /// rejected kinematic velocity before the velocity is reset, and with the more precise
  /// orientation measurement gated (the other one, if any, not siding with the filter) before the
  /// orientation restarts from it (kOrientationReset)
  int max_consecutive_rejections = 100;
  /// quaternions with |‖q‖ − 1| below this are normalized, above it rejected
  double quaternion_norm_tolerance = 0.05;
  /// W_T_M rotations with max|RᵀR − I| above this are rejected
  double rotation_orthonormality_tolerance = 1e-3;

  /// Empty if every setting is valid, otherwise one sentence naming the first bad field, its
  /// value and what was expected.
  std::string validate() const;
};

}  // namespace ow

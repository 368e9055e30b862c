// Error-state Kalman filter for the orientation of the IMU frame and the gyro bias.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ow/estimator/kalman_filter.hpp"

namespace ow {

/// Noise settings of the OrientationFilter, in datasheet units.
struct OrientationNoise {
  double gyro_noise_density = 0.0;            ///< rad/s/√Hz
  double gyro_bias_random_walk = 0.0;         ///< rad/s²/√Hz
  double initial_gyro_bias_stddev = 0.0;      ///< rad/s
  double imu_orientation_stddev = 0.0;        ///< rad, per axis
  double kinematic_orientation_stddev = 0.0;  ///< rad, per axis
};

/// The noise settings of any configuration that names them as OrientationNoise does (the CoMM's,
/// the fused base attitude's).
template <typename Config>
OrientationNoise orientationNoiseOf(const Config& c) noexcept {
  OrientationNoise noise;
  noise.gyro_noise_density = c.gyro_noise_density;
  noise.gyro_bias_random_walk = c.gyro_bias_random_walk;
  noise.initial_gyro_bias_stddev = c.initial_gyro_bias_stddev;
  noise.imu_orientation_stddev = c.imu_orientation_stddev;
  noise.kinematic_orientation_stddev = c.kinematic_orientation_stddev;
  return noise;
}

/// Which orientation measurements one correct() used.
struct OrientationCorrection {
  bool imu_used = false;
  bool kinematic_used = false;
  bool gated = false;     ///< at least one measurement was beyond the gate
  bool singular = false;  ///< the innovation covariance was not positive definite
};

/// Orientation W_R_I of the IMU frame I and gyro bias (in I), propagated with the gyro and
/// corrected by orientation measurements (the IMU's attitude quaternion and the kinematic CoM
/// frame rotation). Error state per axis δx = [δθ (global rotation vector, W, rad); δb_g
/// (gyro-bias error, W, rad/s)], with W_R_I(true) = exp(δθ) W_R_I(estimate); the error is moved
/// into the nominal state after every correction.
///
/// Structure used: with isotropic initial covariance, isotropic gyro noise and isotropic
/// measurement noise, and the bias error expressed in W (δθ̇ = −δb_g − n_g), the 6×6 error
/// covariance is [a I, c I; c I, d I] at every step, so one 2-state filter (a, c, d) carries it
/// and its gain applies to all three axes. Neglected: the rotation of the body-fixed bias error
/// by the body's own motion within a step (a skew term of order |ω| Δt in c).
class OrientationFilter {
 public:
  /// the per-axis error filter [δθ, δb_g]; its covariance is the isotropic block factor
  using Kf = KalmanFilter<2, 1, 1>;

  /// Sets the filter's noise settings and the χ² gate threshold for a 3-D orientation residual.
  void configure(const OrientationNoise& noise, double gate3) noexcept;

  /// Re-initializes to orientation W_q_I (unit) with per-axis orientation standard deviation
  /// sigma_theta (rad) and zero gyro bias.
  void reset(const Eigen::Quaterniond& W_q_I, double sigma_theta) noexcept;

  /// Propagates the orientation by the bias-corrected gyro rate I_ω_m (rad/s, in I) over dt (s).
  void predict(const Eigen::Vector3d& I_omega_measured, double dt) noexcept;

  /// Corrects with the orientation measurements given (null = absent), each of W_R_I. Each
  /// measurement is gated on its own 3-D normalized innovation squared; the accepted ones are
  /// fused as one measurement (their information-weighted mean, exact for a common H = [I 0]
  /// and independent isotropic noise).
  OrientationCorrection correct(const Eigen::Quaterniond* imu_W_q_I,
                                const Eigen::Quaterniond* kinematic_W_q_I) noexcept;

  /// What restore() needs to undo the steps since: orientation, bias, error covariance.
  struct Snapshot {
    Eigen::Quaterniond q;
    Eigen::Vector3d bias;
    Kf::StateMatrix P;
  };
  Snapshot snapshot() const noexcept { return {q_, bias_, kf_.covariance()}; }
  void restore(const Snapshot& s) noexcept {
    q_ = s.q;
    bias_ = s.bias;
    kf_.reset(Kf::State::Zero(), s.P);
  }

  /// estimated orientation W_R_I
  const Eigen::Quaterniond& orientation() const noexcept { return q_; }
  /// estimated gyro bias in I (rad/s)
  const Eigen::Vector3d& gyroBias() const noexcept { return bias_; }
  /// variance of the orientation error per axis (rad²; the 3×3 covariance is this × I)
  double orientationVariance() const noexcept { return kf_.covariance()(0, 0); }
  /// variance of the gyro-bias error per axis ((rad/s)²; the 3×3 covariance is this × I)
  double gyroBiasVariance() const noexcept { return kf_.covariance()(1, 1); }
  /// the per-axis 2×2 factor [a c; c d] of the error covariance
  const Kf::StateMatrix& covarianceFactor() const noexcept { return kf_.covariance(); }

 private:
  OrientationNoise noise_;
  double gate3_ = 0.0;
  Kf kf_;
  Eigen::Quaterniond q_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d bias_ = Eigen::Vector3d::Zero();
};

/// Rotation vector (axis × angle, rad) of a unit quaternion, with the angle in [0, π].
Eigen::Vector3d rotationVector(const Eigen::Quaterniond& q) noexcept;

/// Unit quaternion of a rotation vector (axis × angle, rad).
Eigen::Quaterniond quaternionFromRotationVector(const Eigen::Vector3d& v) noexcept;

}  // namespace ow

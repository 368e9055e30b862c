// Error-state Kalman filter for the orientation of the IMU frame and the gyro bias.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ow/estimator/kalman_filter.hpp"

namespace ow {

/// Noise settings of the OrientationFilter, in datasheet units.
/// The standard deviation of a robot base's angular rate over a gap in the samples (rad/s): what
/// a humanoid's base may turn at under a push or in a step, unknown when one gyro sample is held
/// over the gap. A 51 ms clock jump integrated with the held sample's own noise put the fused
/// attitude 9 mrad off with 0.1 mrad of standard deviation: every flat-foot measurement gated.
inline constexpr double kGapRateStddev = 1.0;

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

/// The two kinds of orientation measurement correct() takes.
enum class OrientationSource { kImu, kKinematic };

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

  /// Sets the filter's noise settings, the χ² gate threshold for a 3-D orientation residual and
  /// the source whose gated measurements restart() starts from.
  void configure(const OrientationNoise& noise, double gate3,
                 OrientationSource restart_source) noexcept;

  /// Re-initializes to orientation W_q_I (unit) with per-axis orientation standard deviation
  /// sigma_theta (rad) and zero gyro bias.
  void reset(const Eigen::Quaterniond& W_q_I, double sigma_theta) noexcept;

  /// Propagates the orientation by the bias-corrected gyro rate I_ω_m (rad/s, in I) over dt (s).
  /// held_rate_stddev (rad/s): over a gap, one sample is no measurement of the rate between, so
  /// the angle's variance grows by (held_rate_stddev·dt)² too (kGapRateStddev; 0 for a step).
  void predict(const Eigen::Vector3d& I_omega_measured, double dt,
               double held_rate_stddev = 0.0) noexcept;

  /// Corrects with the orientation measurements given (null = absent), each of W_R_I. Each
  /// measurement is gated on its own 3-D normalized innovation squared; the accepted ones are
  /// fused as one measurement (their information-weighted mean, exact for a common H = [I 0]
  /// and independent isotropic noise).
  OrientationCorrection correct(const Eigen::Quaterniond* imu_W_q_I,
                                const Eigen::Quaterniond* kinematic_W_q_I) noexcept;

  /// The current run of gated measurements of the restart source: how many, over what time, the
  /// sums of the least-squares line through their residuals (rotation vectors z(t), W) and the
  /// last one. The line's slope is the rate at which the estimate drifts from that source: a gyro
  /// bias the filter missed (dz/dt = −W_R_I Δb); a step (a spike integrated) has none.
  struct GatedRun {
    int count = 0;
    double t = 0.0;  ///< time since the run's first measurement (s)
    double sum_t = 0.0, sum_tt = 0.0;
    Eigen::Vector3d sum_z = Eigen::Vector3d::Zero(), sum_tz = Eigen::Vector3d::Zero();
    double sum_zz = 0.0;  ///< Σ|z|², for how well the line fits
    Eigen::Quaterniond last = Eigen::Quaterniond::Identity();
    Eigen::Vector3d bias_at_start = Eigen::Vector3d::Zero();  ///< before the first was gated
  };
  /// the restart source's current run of gated measurements (count 0: its last one was used)
  const GatedRun& gatedRun() const noexcept { return run_; }

  /// The current gated run's drift rate (dz/dt, rad/s, W: the least-squares slope of its
  /// residuals) into `slope` and its per-axis variance into `variance`; true if the rate is
  /// significant (beyond three of its standard deviations, at least three measurements) and the
  /// run is a drift: the line explains the residuals (their RMS about it within three of the
  /// source's standard deviations: a step, a spike integrated or a filter started far away, is
  /// no line) and the drift over the run stays below π/2 (beyond, the rotation vectors wrap and
  /// the slope means nothing); false (outputs untouched) otherwise.
  bool driftRate(Eigen::Vector3d& slope, double& variance) const noexcept;

  /// Restarts from the restart source's last gated measurement, with per-axis orientation
  /// standard deviation sigma_theta: the gyro bias goes back to its value before the run (other
  /// measurements may have pulled it meanwhile), corrected by the run's drift rate where that
  /// rate is significant (beyond three of its standard deviations; its variance then joins the
  /// bias variance). Returns false (nothing changed) without a gated run.
  bool restart(double sigma_theta) noexcept;

  /// What restore() needs to undo the steps since: orientation, bias, error covariance, run.
  struct Snapshot {
    Eigen::Quaterniond q;
    Eigen::Vector3d bias;
    Kf::StateMatrix P;
    GatedRun run;
  };
  Snapshot snapshot() const noexcept { return {q_, bias_, kf_.covariance(), run_}; }
  void restore(const Snapshot& s) noexcept {
    q_ = s.q;
    bias_ = s.bias;
    kf_.reset(Kf::State::Zero(), s.P);
    run_ = s.run;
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
  void trackRun(const Eigen::Quaterniond* q, const Eigen::Vector3d& z, bool used) noexcept;

  OrientationNoise noise_;
  double gate3_ = 0.0;
  OrientationSource restart_source_ = OrientationSource::kImu;
  GatedRun run_;
  Kf kf_;
  Eigen::Quaterniond q_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d bias_ = Eigen::Vector3d::Zero();
};

/// Rotation vector (axis × angle, rad) of a unit quaternion, with the angle in [0, π].
Eigen::Vector3d rotationVector(const Eigen::Quaterniond& q) noexcept;

/// Unit quaternion of a rotation vector (axis × angle, rad).
Eigen::Quaterniond quaternionFromRotationVector(const Eigen::Vector3d& v) noexcept;

}  // namespace ow

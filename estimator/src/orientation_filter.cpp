#include "ow/estimator/orientation_filter.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ow {

Eigen::Vector3d rotationVector(const Eigen::Quaterniond& q_in) noexcept {
  // shortest rotation: w ≥ 0
  const Eigen::Quaterniond q = q_in.w() < 0.0 ? Eigen::Quaterniond(-q_in.coeffs()) : q_in;
  const double s = q.vec().norm();
  // small angles: 2·atan2(s, w)/s = 2/w to first order (the next term, s²/w², is below 1e-16
  // relative for s < 1e-8)
  if (s < 1e-8) return (2.0 / q.w()) * q.vec();
  return q.vec() * (2.0 * std::atan2(s, q.w()) / s);
}

Eigen::Quaterniond quaternionFromRotationVector(const Eigen::Vector3d& v) noexcept {
  const double angle = v.norm();
  // small angles: cos(a/2) = 1 and sin(a/2)/a = 1/2 to first order (a² < 1e-16)
  if (angle < 1e-8) return Eigen::Quaterniond(1.0, 0.5 * v.x(), 0.5 * v.y(), 0.5 * v.z());
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, v / angle));
}

void OrientationFilter::configure(const OrientationNoise& noise, double gate3,
                                  OrientationSource restart_source) noexcept {
  noise_ = noise;
  gate3_ = gate3;
  restart_source_ = restart_source;
}

void OrientationFilter::reset(const Eigen::Quaterniond& W_q_I, double sigma_theta) noexcept {
  q_ = W_q_I.normalized();
  bias_.setZero();
  const double sb = noise_.initial_gyro_bias_stddev;
  Kf::StateMatrix P;
  P << sigma_theta * sigma_theta, 0.0, 0.0, sb * sb;
  kf_.reset(Kf::State::Zero(), P);
  run_ = GatedRun{};
}

void OrientationFilter::predict(const Eigen::Vector3d& I_omega_measured, double dt,
                                double held_rate_stddev) noexcept {
  // nominal state: W_R_I ← W_R_I exp((ω_m − b) dt)
  q_ = q_ * quaternionFromRotationVector((I_omega_measured - bias_) * dt);
  q_.normalize();
  // error state per axis: δθ̇ = −δb − n_g, δḃ = n_b (prediction 2.1, 2.2; the mean stays 0)
  const double qg = noise_.gyro_noise_density * noise_.gyro_noise_density;
  const double qb = noise_.gyro_bias_random_walk * noise_.gyro_bias_random_walk;
  Kf::StateMatrix F;
  F << 1.0, -dt, 0.0, 1.0;
  Kf::StateMatrix Q;
  const double held = held_rate_stddev * dt;
  Q << qg * dt + qb * dt * dt * dt * (1.0 / 3.0) + held * held, -qb * dt * dt / 2.0,
      -qb * dt * dt / 2.0, qb * dt;
  kf_.predict(F, Kf::InputMatrix::Zero(), Kf::Input::Zero(), Q);
  if (run_.count > 0) run_.t += dt;
}

OrientationCorrection OrientationFilter::correct(
    const Eigen::Quaterniond* imu_W_q_I, const Eigen::Quaterniond* kinematic_W_q_I) noexcept {
  OrientationCorrection out;
  const double a = kf_.covariance()(0, 0);
  // residual of one measurement as a global rotation vector z = log(q_m q̂⁻¹) (H = [I 0]),
  // gated on its normalized innovation squared |z|² / (a + σ²)
  auto residual = [&](const Eigen::Quaterniond* q, double sigma, Eigen::Vector3d& z) {
    if (q == nullptr) return false;
    z = rotationVector(*q * q_.conjugate());
    const double s = a + sigma * sigma;
    if (!(s > 0.0)) {
      out.singular = true;
      return false;
    }
    if (z.squaredNorm() / s > gate3_) {
      out.gated = true;
      return false;
    }
    return true;
  };
  Eigen::Vector3d z_imu, z_kin;
  const double si2 = noise_.imu_orientation_stddev * noise_.imu_orientation_stddev;
  const double sk2 = noise_.kinematic_orientation_stddev * noise_.kinematic_orientation_stddev;
  out.imu_used = residual(imu_W_q_I, noise_.imu_orientation_stddev, z_imu);
  out.kinematic_used = residual(kinematic_W_q_I, noise_.kinematic_orientation_stddev, z_kin);
  if (restart_source_ == OrientationSource::kImu) {
    trackRun(imu_W_q_I, z_imu, out.imu_used);
  } else {
    trackRun(kinematic_W_q_I, z_kin, out.kinematic_used);
  }
  if (!out.imu_used && !out.kinematic_used) return out;

  // fuse the accepted measurements: information-weighted mean and its variance
  Eigen::Vector3d z;
  double var;
  if (out.imu_used && out.kinematic_used) {
    var = 1.0 / (1.0 / si2 + 1.0 / sk2);
    z = var * (z_imu / si2 + z_kin / sk2);
  } else if (out.imu_used) {
    var = si2;
    z = z_imu;
  } else {
    var = sk2;
    z = z_kin;
  }
  // one scalar update gives the covariance and the gain shared by the three axes (2.3-2.8)
  Kf::MeasurementMatrix H;
  H << 1.0, 0.0;
  if (kf_.update(Kf::Measurement(z.x()), H, Kf::MeasurementCovariance(var)) !=
      KalmanUpdateResult::kAccepted) {
    out.singular = true;
    out.imu_used = out.kinematic_used = false;
    return out;
  }
  const Kf::Gain& K = kf_.gain();
  // move the error into the nominal state and reset it; the bias error lives in W
  const Eigen::Vector3d dtheta = K(0) * z;
  const Eigen::Vector3d dbias_W = K(1) * z;
  bias_ += q_.conjugate() * dbias_W;
  q_ = quaternionFromRotationVector(dtheta) * q_;
  q_.normalize();
  kf_.mutableState().setZero();
  return out;
}

void OrientationFilter::trackRun(const Eigen::Quaterniond* q, const Eigen::Vector3d& z,
                                 bool used) noexcept {
  if (q == nullptr) return;  // no measurement: the run (if any) goes on
  if (used) {
    run_ = GatedRun{};
    return;
  }
  if (run_.count == 0) {
    run_.t = 0.0;
    run_.bias_at_start = bias_;
  }
  ++run_.count;
  run_.sum_t += run_.t;
  run_.sum_tt += run_.t * run_.t;
  run_.sum_z += z;
  run_.sum_tz += run_.t * z;
  run_.sum_zz += z.squaredNorm();
  run_.last = *q;
}

bool OrientationFilter::driftRate(Eigen::Vector3d& slope, double& variance) const noexcept {
  if (run_.count < 3) return false;
  const double sigma = restart_source_ == OrientationSource::kImu
                           ? noise_.imu_orientation_stddev
                           : noise_.kinematic_orientation_stddev;
  // the residuals' least-squares slope and its variance σ² n / (n Σt² − (Σt)²)
  const double n = run_.count;
  const double den = n * run_.sum_tt - run_.sum_t * run_.sum_t;
  if (!(den > 0.0)) return false;
  const Eigen::Vector3d s = (n * run_.sum_tz - run_.sum_t * run_.sum_z) / den;
  const double var = sigma * sigma * n / den;
  if (!(s.squaredNorm() > 9.0 * 3.0 * var)) return false;
  // a drift, not a step: the residuals about the line (sum of squares over the three axes, n − 2
  // degrees of freedom each) within 3σ RMS, and no wrap of the rotation vectors over the run
  const double rss =
      run_.sum_zz - run_.sum_z.squaredNorm() / n - s.dot(run_.sum_tz - run_.sum_t * run_.sum_z / n);
  if (n > 2.0 && !(rss <= 9.0 * sigma * sigma * 3.0 * (n - 2.0))) return false;
  if (!(s.norm() * run_.t < 0.5 * std::numbers::pi)) return false;
  slope = s;
  variance = var;
  return true;
}

bool OrientationFilter::restart(double sigma_theta) noexcept {
  if (run_.count == 0) return false;
  double bias_var = kf_.covariance()(1, 1);
  Eigen::Vector3d slope;
  double slope_var = 0.0;
  const bool drifting = driftRate(slope, slope_var);
  q_ = run_.last.normalized();
  bias_ = run_.bias_at_start;
  if (drifting) {
    bias_ -= q_.conjugate() * slope;  // dz/dt = −W_R_I Δb
    bias_var = std::max(bias_var, slope_var);
  }
  Kf::StateMatrix P;
  P << sigma_theta * sigma_theta, 0.0, 0.0, bias_var;
  kf_.reset(Kf::State::Zero(), P);
  run_ = GatedRun{};
  return true;
}

}  // namespace ow

#include "ow/estimator/orientation_filter.hpp"

#include <cmath>

namespace ow {

Eigen::Vector3d rotationVector(const Eigen::Quaterniond& q_in) noexcept {
  // shortest rotation: w ≥ 0
  Eigen::Quaterniond q = q_in.w() < 0.0 ? Eigen::Quaterniond(-q_in.coeffs()) : q_in;
  const double s2 = q.vec().squaredNorm();
  // small angles (every correction of a tracking filter): 2·atan2(s, w)/s = (2/w)·atan(x)/x
  // with x = s/w, whose series 1 − x²/3 + x⁴/5 − x⁶/7 + x⁸/9 stops short by x¹⁰/11 < 1e-16
  // relative for x² < 1e-3 (angles below 3.6°)
  const double w2 = q.w() * q.w();
  if (s2 < 1e-3 * w2) {
    const double inv_w = 1.0 / q.w();
    const double x2 = s2 * inv_w * inv_w;
    const double series =
        1.0 - x2 * (1.0 / 3.0 - x2 * (1.0 / 5.0 - x2 * (1.0 / 7.0 - x2 * (1.0 / 9.0))));
    return (2.0 * series * inv_w) * q.vec();
  }
  const double s = std::sqrt(s2);
  const double angle = 2.0 * std::atan2(s, q.w());
  return q.vec() * (angle / s);
}

Eigen::Quaterniond quaternionFromRotationVector(const Eigen::Vector3d& v) noexcept {
  const double angle2 = v.squaredNorm();
  if (angle2 < 1e-4) {
    // |v| < 0.01 rad (a gyro step, a correction): cos(a/2) = 1 − a²/8 + a⁴/384 − a⁶/46080 and
    // sin(a/2)/a = 1/2 − a²/48 + a⁴/3840 − a⁶/645120; the first terms left out are below 1e-23
    const double a2 = angle2;
    const double w = 1.0 - a2 * (1.0 / 8.0 - a2 * (1.0 / 384.0 - a2 * (1.0 / 46080.0)));
    const double k = 0.5 - a2 * (1.0 / 48.0 - a2 * (1.0 / 3840.0 - a2 * (1.0 / 645120.0)));
    return Eigen::Quaterniond(w, k * v.x(), k * v.y(), k * v.z());
  }
  const double angle = std::sqrt(angle2);
  const double half = 0.5 * angle;
  const Eigen::Vector3d axis = v / angle;
  const double s = std::sin(half);
  return Eigen::Quaterniond(std::cos(half), s * axis.x(), s * axis.y(), s * axis.z());
}

namespace {

// q / |q| with one division (Eigen's normalize() divides each coefficient)
void normalize(Eigen::Quaterniond& q) noexcept {
  q.coeffs() *= 1.0 / std::sqrt(q.coeffs().squaredNorm());
}

}  // namespace

void OrientationFilter::configure(const OrientationNoise& noise, double gate3) noexcept {
  noise_ = noise;
  gate3_ = gate3;
}

void OrientationFilter::reset(const Eigen::Quaterniond& W_q_I, double sigma_theta) noexcept {
  q_ = W_q_I.normalized();
  bias_.setZero();
  const double sb = noise_.initial_gyro_bias_stddev;
  Kf::StateMatrix P;
  P << sigma_theta * sigma_theta, 0.0, 0.0, sb * sb;
  kf_.reset(Kf::State::Zero(), P);
}

void OrientationFilter::predict(const Eigen::Vector3d& I_omega_measured, double dt) noexcept {
  // nominal state: W_R_I ← W_R_I exp((ω_m − b) dt)
  q_ = q_ * quaternionFromRotationVector((I_omega_measured - bias_) * dt);
  normalize(q_);
  // error state per axis: δθ̇ = −δb − n_g, δḃ = n_b (prediction 2.1, 2.2; the mean stays 0)
  const double qg = noise_.gyro_noise_density * noise_.gyro_noise_density;
  const double qb = noise_.gyro_bias_random_walk * noise_.gyro_bias_random_walk;
  Kf::StateMatrix F;
  F << 1.0, -dt, 0.0, 1.0;
  Kf::StateMatrix Q;
  Q << qg * dt + qb * dt * dt * dt * (1.0 / 3.0), -qb * dt * dt / 2.0, -qb * dt * dt / 2.0, qb * dt;
  kf_.predict(F, Kf::InputMatrix::Zero(), Kf::Input::Zero(), Q);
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
  normalize(q_);
  kf_.mutableState().setZero();
  return out;
}

}  // namespace ow

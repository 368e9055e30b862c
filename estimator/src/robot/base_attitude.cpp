#include "ow/sim/base_attitude.hpp"

#include <algorithm>
#include <cmath>

#include "ow/estimator/chi_squared.hpp"

namespace ow::sim {

bool footCop(const Eigen::Matrix<double, 6, 1>& S_wrench, double sensor_height,
             double min_normal_force, Eigen::Vector2d& S_cop) noexcept {
  const double fx = S_wrench[0], fy = S_wrench[1], fz = S_wrench[2];
  const double tx = S_wrench[3], ty = S_wrench[4];
  if (!(std::abs(fz) >= min_normal_force)) return false;
  // foot at rest and light: the sensor wrench balances the ground force at the CoP p, so the
  // moment about the sensor is (p − s) × f with p − s = (x, y, −d)
  S_cop.x() = -(ty + sensor_height * fx) / fz;
  S_cop.y() = (tx - sensor_height * fy) / fz;
  return S_cop.allFinite();
}

double copMargin(const SoleGeometry& sole, const Eigen::Vector2d& p) noexcept {
  return std::min({p.x() - sole.x_min, sole.x_max - p.x(), p.y() - sole.y_min, sole.y_max - p.y()});
}

FootContact footContact(const Eigen::Matrix<double, 6, 1>& S_wrench, const SoleGeometry& sole,
                        const Eigen::Matrix<double, 6, 1>& range, double min_normal_force,
                        double edge_margin, const Eigen::Vector2d& sole_compliance) noexcept {
  FootContact out;
  Eigen::Vector2d cop;
  if (!footCop(S_wrench, sole.sensor_height, min_normal_force, cop)) return out;
  out.loaded = true;
  const bool sat_x = std::abs(S_wrench[3]) >= 0.99 * range[3];
  const bool sat_y = std::abs(S_wrench[4]) >= 0.99 * range[4];
  if (sat_x) cop.y() = cop.y() >= 0.5 * (sole.y_min + sole.y_max) ? sole.y_max : sole.y_min;
  if (sat_y) cop.x() = cop.x() >= 0.5 * (sole.x_min + sole.x_max) ? sole.x_max : sole.x_min;
  out.flat = !sat_x && !sat_y && copMargin(sole, cop) >= edge_margin;
  out.F_p_cop = sole.F_p_S + Eigen::Vector3d(cop.x(), cop.y(), -sole.sensor_height);
  // load off the centre sinks that side of a compliant sole: positive pitch (about y) puts the
  // toe down, positive roll (about x) the right edge (−y) down
  const double f_n = std::abs(S_wrench[2]);
  out.F_tilt =
      Eigen::Vector3d(-sole_compliance.x() * f_n * (cop.y() - 0.5 * (sole.y_min + sole.y_max)),
                      sole_compliance.y() * f_n * (cop.x() - 0.5 * (sole.x_min + sole.x_max)), 0.0);
  return out;
}

BaseAttitudeFilter::BaseAttitudeFilter(const BaseAttitudeConfig& config,
                                       const Eigen::Matrix3d& B_R_I) noexcept
    : config_(config), B_R_I_(B_R_I) {
  ow::OrientationNoise noise;
  noise.gyro_noise_density = config.gyro_noise_density;
  noise.gyro_bias_random_walk = config.gyro_bias_random_walk;
  noise.initial_gyro_bias_stddev = config.initial_gyro_bias_stddev;
  noise.imu_orientation_stddev = config.imu_orientation_stddev;
  noise.kinematic_orientation_stddev = config.kinematic_orientation_stddev;
  filter_.configure(noise, ow::chiSquaredQuantile(config.gate_probability, 3));
}

void BaseAttitudeFilter::reset(const Eigen::Matrix3d& W_R_B) noexcept {
  filter_.reset(Eigen::Quaterniond(W_R_B * B_R_I_).normalized(),
                config_.kinematic_orientation_stddev);
  initialized_ = true;
  kinematic_rejections_ = 0;
}

void BaseAttitudeFilter::predict(const Eigen::Vector3d& I_omega, double dt) noexcept {
  if (I_omega.allFinite()) last_gyro_ = I_omega;
  filter_.predict(last_gyro_, dt);
}

ow::OrientationCorrection BaseAttitudeFilter::correct(
    const Eigen::Quaterniond* imu_W_q_I, const Eigen::Matrix3d* kinematic_W_R_B) noexcept {
  Eigen::Quaterniond q_kin;
  const Eigen::Quaterniond* kin = nullptr;
  if (kinematic_W_R_B != nullptr) {
    q_kin = Eigen::Quaterniond(*kinematic_W_R_B * B_R_I_).normalized();
    kin = &q_kin;
  }
  const Eigen::Quaterniond before = filter_.orientation();
  const ow::OrientationCorrection used = filter_.correct(imu_W_q_I, kin);
  // a rejected foot counts against the filter only while the IMU attitude sides with the foot
  // (two sources against one) and the filter is beyond the IMU's own standard deviation from
  // it. A foot whose anchor is off (landed on its toe, crept) is the foot's fault, and the gate
  // is right to keep rejecting it: the IMU then agrees with the filter
  bool outvoted = false;
  if (kin != nullptr && !used.kinematic_used && imu_W_q_I != nullptr) {
    const double filter_to_imu = before.angularDistance(*imu_W_q_I);
    outvoted = filter_to_imu > config_.imu_orientation_stddev &&
               q_kin.angularDistance(*imu_W_q_I) < filter_to_imu;
  }
  if (!outvoted) {
    kinematic_rejections_ = 0;
  } else if (++kinematic_rejections_ >= config_.max_kinematic_rejections) {
    filter_.reset(q_kin, config_.kinematic_orientation_stddev);
    kinematic_rejections_ = 0;
    ++restarts_;
  }
  return used;
}

Eigen::Matrix3d BaseAttitudeFilter::baseOrientation() const noexcept {
  return filter_.orientation().toRotationMatrix() * B_R_I_.transpose();
}

Eigen::Vector3d BaseAttitudeFilter::baseAngularVelocity() const noexcept {
  return filter_.orientation() * (last_gyro_ - filter_.gyroBias());
}

double BaseAttitudeFilter::orientationStddev() const noexcept {
  return std::sqrt(std::max(filter_.orientationVariance(), 0.0));
}

}  // namespace ow::sim

#include "ow/robot/base_attitude.hpp"

#include <algorithm>
#include <cmath>

#include "ow/estimator/chi_squared.hpp"

namespace ow {

BaseAttitudeFilter::BaseAttitudeFilter(const BaseAttitudeConfig& config,
                                       const Eigen::Matrix3d& B_R_I) noexcept
    : config_(config), B_R_I_(B_R_I) {
  filter_.configure(orientationNoiseOf(config), chiSquaredQuantile(config.gate_probability, 3),
                    OrientationSource::kKinematic);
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

OrientationCorrection BaseAttitudeFilter::correct(const Eigen::Quaterniond* imu_W_q_I,
                                                  const Eigen::Matrix3d* kinematic_W_R_B) noexcept {
  Eigen::Quaterniond q_kin;
  const Eigen::Quaterniond* kin = nullptr;
  if (kinematic_W_R_B != nullptr) {
    q_kin = Eigen::Quaterniond(*kinematic_W_R_B * B_R_I_).normalized();
    kin = &q_kin;
  }
  const Eigen::Quaterniond before = filter_.orientation();
  const OrientationCorrection used = filter_.correct(imu_W_q_I, kin);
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
    // from the foot, the gyro bias corrected by the drift its rejected orientations showed
    filter_.restart(config_.kinematic_orientation_stddev);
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

}  // namespace ow

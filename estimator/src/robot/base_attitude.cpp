#include "ow/robot/base_attitude.hpp"

#include <algorithm>
#include <cmath>

#include "ow/estimator/chi_squared.hpp"

namespace ow {

BaseAttitudeFilter::BaseAttitudeFilter(const BaseAttitudeConfig& config,
                                       const Eigen::Matrix3d& B_R_I) noexcept
    : config_(config), B_R_I_(B_R_I), gate3_(chiSquaredQuantile(config.gate_probability, 3)) {
  filter_.configure(orientationNoiseOf(config), gate3_, OrientationSource::kKinematic);
}

void BaseAttitudeFilter::reset(const Eigen::Matrix3d& W_R_B) noexcept {
  filter_.reset(Eigen::Quaterniond(W_R_B * B_R_I_).normalized(),
                config_.kinematic_orientation_stddev);
  initialized_ = true;
  kinematic_rejections_ = 0;
  drift_reference_ = false;
}

void BaseAttitudeFilter::predict(const Eigen::Vector3d& I_omega, double dt,
                                 double held_rate_stddev) noexcept {
  if (I_omega.allFinite()) last_gyro_ = I_omega;
  filter_.predict(last_gyro_, dt, held_rate_stddev);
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
  // is right to keep rejecting it: the IMU then agrees with the filter. A tick without both is
  // no vote: the count stays (a flat foot that flickered to its edge for one tick had restarted
  // the count, and a 1 rad/s bias step went 0.8 s unanswered, fault_gyro_bias_step_large)
  if (kin != nullptr && imu_W_q_I != nullptr) {
    bool outvoted = false;
    if (!used.kinematic_used) {
      const double filter_to_imu = before.angularDistance(*imu_W_q_I);
      outvoted = filter_to_imu > config_.imu_orientation_stddev &&
                 q_kin.angularDistance(*imu_W_q_I) < filter_to_imu;
    }
    kinematic_rejections_ = outvoted ? kinematic_rejections_ + 1 : 0;
  }
  const bool drifting = driftConfirmed(before, imu_W_q_I, kin);
  if (kinematic_rejections_ >= config_.max_kinematic_rejections || drifting) {
    // from the foot, the gyro bias corrected by the drift its rejected orientations showed
    filter_.restart(config_.kinematic_orientation_stddev);
    kinematic_rejections_ = 0;
    drift_reference_ = false;
    ++restarts_;
  }
  return used;
}

bool BaseAttitudeFilter::driftConfirmed(const Eigen::Quaterniond& before,
                                        const Eigen::Quaterniond* imu_W_q_I,
                                        const Eigen::Quaterniond* kinematic_W_q_I) noexcept {
  const OrientationFilter::GatedRun& run = filter_.gatedRun();
  if (run.count == 0) drift_reference_ = false;
  if (run.count == 0 || kinematic_W_q_I == nullptr || imu_W_q_I == nullptr) return false;
  // both residuals against the orientation they were gated on
  const Eigen::Vector3d z_kin = rotationVector(*kinematic_W_q_I * before.conjugate());
  const Eigen::Vector3d z_imu = rotationVector(*imu_W_q_I * before.conjugate());
  if (!drift_reference_) {
    z_kin_ref_ = z_kin;
    z_imu_ref_ = z_imu;
    drift_reference_ = true;
    return false;
  }
  if (run.count < config_.drift_min_rejections) return false;
  // the foot's residuals drift at a significant rate and have moved beyond the gate's radius
  // since the run began (a robot rocking on its soles showed a 5σ rate of 7 mrad/s over 0.4 s
  // of sparse flat ticks that had moved 3 mrad, an LSB or two: balancer_raw_dcm), and the IMU's
  // moved as the foot's did
  Eigen::Vector3d slope;
  double slope_variance = 0.0;
  if (!filter_.driftRate(slope, slope_variance)) return false;
  const Eigen::Vector3d moved_kin = z_kin - z_kin_ref_;
  const Eigen::Vector3d moved_imu = z_imu - z_imu_ref_;
  const double gate_radius = std::sqrt(gate3_) * config_.kinematic_orientation_stddev;
  if (!(moved_kin.norm() > gate_radius)) return false;
  return (moved_imu - moved_kin).norm() < 0.5 * moved_kin.norm();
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

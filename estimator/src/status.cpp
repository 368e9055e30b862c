#include "ow/estimator/status.hpp"

#include <cstring>

namespace ow {

namespace {
// every flag with its name, in bit order: toString() and describe() read this one table
constexpr FlagName kUpdateFlagNames[] = {
    {static_cast<std::uint32_t>(UpdateFlag::kInitialized), "initialized"},
    {static_cast<std::uint32_t>(UpdateFlag::kReset), "reset"},
    {static_cast<std::uint32_t>(UpdateFlag::kTimestampNotIncreasing), "timestamp_not_increasing"},
    {static_cast<std::uint32_t>(UpdateFlag::kTimestampInvalid), "timestamp_invalid"},
    {static_cast<std::uint32_t>(UpdateFlag::kTimestampJump), "timestamp_jump"},
    {static_cast<std::uint32_t>(UpdateFlag::kPositionNonFinite), "position_non_finite"},
    {static_cast<std::uint32_t>(UpdateFlag::kVelocityNonFinite), "velocity_non_finite"},
    {static_cast<std::uint32_t>(UpdateFlag::kPoseRotationRejected), "pose_rotation_rejected"},
    {static_cast<std::uint32_t>(UpdateFlag::kImuAccelRejected), "imu_accel_rejected"},
    {static_cast<std::uint32_t>(UpdateFlag::kImuGyroRejected), "imu_gyro_rejected"},
    {static_cast<std::uint32_t>(UpdateFlag::kImuOrientationRejected), "imu_orientation_rejected"},
    {static_cast<std::uint32_t>(UpdateFlag::kImuOrientationNormalized),
     "imu_orientation_normalized"},
    {static_cast<std::uint32_t>(UpdateFlag::kPositionGated), "position_gated"},
    {static_cast<std::uint32_t>(UpdateFlag::kVelocityGated), "velocity_gated"},
    {static_cast<std::uint32_t>(UpdateFlag::kOrientationGated), "orientation_gated"},
    {static_cast<std::uint32_t>(UpdateFlag::kDcmHeightFallback), "dcm_height_fallback"},
    {static_cast<std::uint32_t>(UpdateFlag::kNumericalFailure), "numerical_failure"},
    {static_cast<std::uint32_t>(UpdateFlag::kNotInitialized), "not_initialized"},
    {static_cast<std::uint32_t>(UpdateFlag::kPositionDownweighted), "position_downweighted"},
    {static_cast<std::uint32_t>(UpdateFlag::kVelocityDownweighted), "velocity_downweighted"},
    {static_cast<std::uint32_t>(UpdateFlag::kImuAccelOutOfRange), "imu_accel_out_of_range"},
    {static_cast<std::uint32_t>(UpdateFlag::kImuGyroOutOfRange), "imu_gyro_out_of_range"},
    {static_cast<std::uint32_t>(UpdateFlag::kTimestampTooClose), "timestamp_too_close"},
    {static_cast<std::uint32_t>(UpdateFlag::kPositionImplausible), "position_implausible"},
    {static_cast<std::uint32_t>(UpdateFlag::kVelocityImplausible), "velocity_implausible"},
    {static_cast<std::uint32_t>(UpdateFlag::kCovarianceRejected), "covariance_rejected"},
    {static_cast<std::uint32_t>(UpdateFlag::kLeverArmRejected), "lever_arm_rejected"},
    {static_cast<std::uint32_t>(UpdateFlag::kOrientationReset), "orientation_reset"},
    {static_cast<std::uint32_t>(UpdateFlag::kAngularVelocityRejected), "angular_velocity_rejected"},
    {static_cast<std::uint32_t>(UpdateFlag::kClockRestarted), "clock_restarted"},
};
}  // namespace

bool UpdateStatus::anyRejected() const noexcept {
  constexpr std::uint32_t rejected =
      static_cast<std::uint32_t>(UpdateFlag::kTimestampNotIncreasing) |
      static_cast<std::uint32_t>(UpdateFlag::kTimestampInvalid) |
      static_cast<std::uint32_t>(UpdateFlag::kTimestampTooClose) |
      static_cast<std::uint32_t>(UpdateFlag::kImuAccelOutOfRange) |
      static_cast<std::uint32_t>(UpdateFlag::kImuGyroOutOfRange) |
      static_cast<std::uint32_t>(UpdateFlag::kPositionImplausible) |
      static_cast<std::uint32_t>(UpdateFlag::kVelocityImplausible) |
      static_cast<std::uint32_t>(UpdateFlag::kCovarianceRejected) |
      static_cast<std::uint32_t>(UpdateFlag::kLeverArmRejected) |
      static_cast<std::uint32_t>(UpdateFlag::kPositionNonFinite) |
      static_cast<std::uint32_t>(UpdateFlag::kVelocityNonFinite) |
      static_cast<std::uint32_t>(UpdateFlag::kPoseRotationRejected) |
      static_cast<std::uint32_t>(UpdateFlag::kImuAccelRejected) |
      static_cast<std::uint32_t>(UpdateFlag::kImuGyroRejected) |
      static_cast<std::uint32_t>(UpdateFlag::kImuOrientationRejected) |
      static_cast<std::uint32_t>(UpdateFlag::kPositionGated) |
      static_cast<std::uint32_t>(UpdateFlag::kVelocityGated) |
      static_cast<std::uint32_t>(UpdateFlag::kOrientationGated);
  return (bits() & rejected) != 0;
}

const char* toString(UpdateFlag f) noexcept {
  for (const FlagName& n : kUpdateFlagNames) {
    if (n.bit == static_cast<std::uint32_t>(f)) return n.name;
  }
  return "unknown";
}

const char* describe(UpdateStatus s, char* buf, int size) noexcept {
  return describeFlags(s.bits(), kUpdateFlagNames, buf, size);
}

const char* describeFlags(std::uint32_t bits, const FlagName* table, int n, char* buf,
                          int size) noexcept {
  if (size <= 0) return buf;
  buf[0] = '\0';
  int used = 0;
  for (int k = 0; k < n; ++k) {
    if ((bits & table[k].bit) == 0) continue;
    const char* name = table[k].name;
    const int len = static_cast<int>(std::strlen(name));
    const int need = len + (used > 0 ? 1 : 0);
    if (used + need >= size) break;
    if (used > 0) buf[used++] = ',';
    std::memcpy(buf + used, name, static_cast<std::size_t>(len));
    used += len;
    buf[used] = '\0';
  }
  if (used == 0 && size > 2) std::memcpy(buf, "ok", 3);
  return buf;
}

}  // namespace ow

#include "ow/estimator/status.hpp"

#include <cstring>

namespace ow {

namespace {
constexpr UpdateFlag kAllFlags[] = {
    UpdateFlag::kInitialized,
    UpdateFlag::kReset,
    UpdateFlag::kTimestampNotIncreasing,
    UpdateFlag::kTimestampInvalid,
    UpdateFlag::kTimestampJump,
    UpdateFlag::kPositionNonFinite,
    UpdateFlag::kVelocityNonFinite,
    UpdateFlag::kPoseRotationRejected,
    UpdateFlag::kImuAccelRejected,
    UpdateFlag::kImuGyroRejected,
    UpdateFlag::kImuOrientationRejected,
    UpdateFlag::kImuOrientationNormalized,
    UpdateFlag::kPositionGated,
    UpdateFlag::kVelocityGated,
    UpdateFlag::kOrientationGated,
    UpdateFlag::kDcmHeightFallback,
    UpdateFlag::kNumericalFailure,
    UpdateFlag::kNotInitialized,
    UpdateFlag::kPositionDownweighted,
    UpdateFlag::kVelocityDownweighted,
};
}  // namespace

bool UpdateStatus::anyRejected() const noexcept {
  constexpr std::uint32_t rejected =
      static_cast<std::uint32_t>(UpdateFlag::kTimestampNotIncreasing) |
      static_cast<std::uint32_t>(UpdateFlag::kTimestampInvalid) |
      static_cast<std::uint32_t>(UpdateFlag::kPositionNonFinite) |
      static_cast<std::uint32_t>(UpdateFlag::kVelocityNonFinite) |
      static_cast<std::uint32_t>(UpdateFlag::kPoseRotationRejected) |
      static_cast<std::uint32_t>(UpdateFlag::kImuAccelRejected) |
      static_cast<std::uint32_t>(UpdateFlag::kImuGyroRejected) |
      static_cast<std::uint32_t>(UpdateFlag::kImuOrientationRejected) |
      static_cast<std::uint32_t>(UpdateFlag::kPositionGated) |
      static_cast<std::uint32_t>(UpdateFlag::kVelocityGated) |
      static_cast<std::uint32_t>(UpdateFlag::kOrientationGated);
  return (bits_ & rejected) != 0;
}

const char* toString(UpdateFlag f) noexcept {
  switch (f) {
    case UpdateFlag::kInitialized:
      return "initialized";
    case UpdateFlag::kReset:
      return "reset";
    case UpdateFlag::kTimestampNotIncreasing:
      return "timestamp_not_increasing";
    case UpdateFlag::kTimestampInvalid:
      return "timestamp_invalid";
    case UpdateFlag::kTimestampJump:
      return "timestamp_jump";
    case UpdateFlag::kPositionNonFinite:
      return "position_non_finite";
    case UpdateFlag::kVelocityNonFinite:
      return "velocity_non_finite";
    case UpdateFlag::kPoseRotationRejected:
      return "pose_rotation_rejected";
    case UpdateFlag::kImuAccelRejected:
      return "imu_accel_rejected";
    case UpdateFlag::kImuGyroRejected:
      return "imu_gyro_rejected";
    case UpdateFlag::kImuOrientationRejected:
      return "imu_orientation_rejected";
    case UpdateFlag::kImuOrientationNormalized:
      return "imu_orientation_normalized";
    case UpdateFlag::kPositionGated:
      return "position_gated";
    case UpdateFlag::kVelocityGated:
      return "velocity_gated";
    case UpdateFlag::kOrientationGated:
      return "orientation_gated";
    case UpdateFlag::kDcmHeightFallback:
      return "dcm_height_fallback";
    case UpdateFlag::kNumericalFailure:
      return "numerical_failure";
    case UpdateFlag::kNotInitialized:
      return "not_initialized";
    case UpdateFlag::kPositionDownweighted:
      return "position_downweighted";
    case UpdateFlag::kVelocityDownweighted:
      return "velocity_downweighted";
  }
  return "unknown";
}

const char* describe(UpdateStatus s, char* buf, int size) noexcept {
  if (size <= 0) return buf;
  buf[0] = '\0';
  int used = 0;
  for (UpdateFlag f : kAllFlags) {
    if (!s.has(f)) continue;
    const char* name = toString(f);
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

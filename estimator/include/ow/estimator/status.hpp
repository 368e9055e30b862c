// What happened in one ComEstimator::update(): a set of flags, never silence (DESIGN.md table).
#pragma once

#include <cstddef>
#include <cstdint>

namespace ow {

/// One thing that happened during an update. Several can happen in one tick.
enum class UpdateFlag : std::uint32_t {
  kInitialized = 1u << 0,             ///< first valid tick: state set from the measurements
  kReset = 1u << 1,                   ///< state re-initialized (timeout or repeated rejections)
  kTimestampNotIncreasing = 1u << 2,  ///< stamp ≤ previous: the whole tick was rejected
  kTimestampInvalid = 1u << 3,        ///< stamp NaN/Inf: the whole tick was rejected
  kTimestampJump = 1u << 4,           ///< gap > max_period: predicted over the gap (flagged)
  kPositionNonFinite = 1u << 5,  ///< NaN/Inf in the kinematic CoM position: component(s) left out
  kVelocityNonFinite = 1u << 6,  ///< NaN/Inf in the kinematic CoM velocity: component(s) left out
  kPoseRotationRejected = 1u << 7,  ///< W_T_M rotation NaN or not orthonormal: not used
  kImuAccelRejected =
      1u << 8,  ///< NaN/Inf specific force: predicted with the last good acceleration
  kImuGyroRejected = 1u << 9,  ///< NaN/Inf angular velocity: propagated with the last good rate
  kImuOrientationRejected = 1u << 10,    ///< quaternion NaN or far from unit norm: not used
  kImuOrientationNormalized = 1u << 11,  ///< quaternion near unit norm: normalized and used
  kPositionGated = 1u << 12,      ///< kinematic position innovation beyond the χ² gate: not used
  kVelocityGated = 1u << 13,      ///< kinematic velocity innovation beyond the χ² gate: not used
  kOrientationGated = 1u << 14,   ///< an orientation measurement beyond the χ² gate: not used
  kDcmHeightFallback = 1u << 15,  ///< CoM height implausible: DCM used the nominal Δz
  kNumericalFailure = 1u << 16,   ///< a non-finite or singular result was discarded, state kept
  kNotInitialized = 1u << 17,     ///< no valid measurement yet: outputs are not meaningful
  kPositionDownweighted = 1u << 18,  ///< kinematic position beyond the gate: used, noise inflated
  kVelocityDownweighted = 1u << 19,  ///< kinematic velocity beyond the gate: used, noise inflated
  kImuAccelOutOfRange = 1u << 20,    ///< specific force at/beyond full scale: last good one used
  kImuGyroOutOfRange = 1u << 21,     ///< angular velocity at/beyond full scale: last good one used
  kTimestampTooClose = 1u << 22,     ///< stamp < min_period after the last: tick rejected
  kPositionImplausible = 1u << 23,   ///< kinematic CoM position beyond max_com_distance: left out
  kVelocityImplausible = 1u << 24,   ///< kinematic CoM velocity beyond max_com_speed: left out
  kCovarianceRejected = 1u << 25,    ///< input kinematic covariance not symmetric PD: config used
  kLeverArmRejected = 1u << 26,      ///< input lever arm not finite or too long: config used
  kOrientationReset = 1u << 27,      ///< orientation gated too long: restarted from a measurement
  kAngularVelocityRejected = 1u << 28,  ///< kinematic angular rate NaN/Inf or beyond the gyro's
                                        ///< full scale: the last good rate used where it is read
  kClockRestarted = 1u << 29,  ///< max_consecutive_rejections increasing stamps behind the last
                               ///< accepted one: the clock taken as restarted, state re-initialized
};

/// A set of the flags of the enum `Flag`, whose values are distinct bits of a 32-bit word (a
/// status of the estimator, of the robot pipeline).
template <typename Flag>
class FlagSet {
 public:
  constexpr FlagSet() = default;
  /// the set whose bits() these are (a status stored as its bits, e.g. in a record)
  constexpr explicit FlagSet(std::uint32_t bits) noexcept : bits_(bits) {}
  constexpr void set(Flag f) noexcept { bits_ |= static_cast<std::uint32_t>(f); }
  constexpr bool has(Flag f) const noexcept { return (bits_ & static_cast<std::uint32_t>(f)) != 0; }
  constexpr std::uint32_t bits() const noexcept { return bits_; }
  constexpr void merge(FlagSet o) noexcept { bits_ |= o.bits_; }

 private:
  std::uint32_t bits_ = 0;
};

/// Set of UpdateFlag returned by ComEstimator::update().
class UpdateStatus : public FlagSet<UpdateFlag> {
 public:
  using FlagSet<UpdateFlag>::FlagSet;
  /// true if the tick was processed (not rejected for its timestamp)
  constexpr bool accepted() const noexcept {
    return !has(UpdateFlag::kTimestampNotIncreasing) && !has(UpdateFlag::kTimestampInvalid) &&
           !has(UpdateFlag::kTimestampTooClose);
  }
  /// true if every input was used as given (no flag besides kInitialized)
  constexpr bool clean() const noexcept {
    return (bits() & ~static_cast<std::uint32_t>(UpdateFlag::kInitialized)) == 0;
  }
  /// true if any input was left out (rejected, gated or non-finite)
  bool anyRejected() const noexcept;
  /// true if the kinematic CoM position or velocity disagreed with the filter: gated, or used
  /// with its noise inflated
  constexpr bool kinematicsDoubted() const noexcept {
    return has(UpdateFlag::kPositionGated) || has(UpdateFlag::kVelocityGated) ||
           has(UpdateFlag::kPositionDownweighted) || has(UpdateFlag::kVelocityDownweighted);
  }
};

/// A flag's bit and its short name: one row of a flag table, from which the names and
/// descriptions of a flag set are derived.
struct FlagName {
  std::uint32_t bit;
  const char* name;
};

/// Writes the names of the bits set in `bits`, in the order of `table`, comma-separated into buf
/// (always NUL-terminated, truncated at a name boundary) and returns buf; "ok" when none is set.
/// No allocation.
template <std::size_t N>
const char* describeFlags(std::uint32_t bits, const FlagName (&table)[N], char* buf,
                          int size) noexcept {
  return describeFlags(bits, table, static_cast<int>(N), buf, size);
}
const char* describeFlags(std::uint32_t bits, const FlagName* table, int n, char* buf,
                          int size) noexcept;

/// Short name of a flag, e.g. "position_gated".
const char* toString(UpdateFlag f) noexcept;

/// Writes the comma-separated names of the flags in `s` into buf (always NUL-terminated) and
/// returns buf; "ok" when there are none. No allocation.
const char* describe(UpdateStatus s, char* buf, int size) noexcept;

}  // namespace ow

// Shared by the fuzz targets: a check that aborts with a sentence (libFuzzer then saves the
// input as a crash), the covariance checks, and the decoder of the tick targets' byte stream.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "ow/estimator/com_estimator.hpp"

namespace ow::fuzz {

/// Prints "fuzz check failed at tick N: WHAT" and aborts (libFuzzer keeps the input).
[[noreturn]] inline void fail(int tick, const char* what, const char* detail = "") {
  std::fprintf(stderr, "fuzz check failed at tick %d: %s %s\n", tick, what, detail);
  std::abort();
}

/// What the tick targets feed, from $OWCOMM_FUZZ_MODE: "full" (default) any value; "plausible"
/// every finite reading within its sensor's full scale, every covariance positive semi-definite,
/// a nominal start (NaN and Inf kept): everything but the screening of finite, implausible
/// readings (issue 17), which the estimator does not do yet; "nonfinite" only NaN and Inf in the
/// readings (a finite value leaves the field nominal), the stamps as in "plausible": the contract
/// the robot side states today (README, *What update() does with bad input*). For the loaders:
/// "load" only the loader's contract (a model or its documented exception), "full" also the
/// sanity of what it loaded.
enum class Mode { kFull, kPlausible, kNonFinite, kLoad };

inline Mode mode() {
  static const Mode m = [] {
    const char* v = std::getenv("OWCOMM_FUZZ_MODE");
    if (v != nullptr && std::strcmp(v, "plausible") == 0) return Mode::kPlausible;
    if (v != nullptr && std::strcmp(v, "nonfinite") == 0) return Mode::kNonFinite;
    if (v != nullptr && std::strcmp(v, "load") == 0) return Mode::kLoad;
    return Mode::kFull;
  }();
  return m;
}

/// true in the plausible and the nonfinite mode
inline bool plausibleOnly() {
  return mode() == Mode::kPlausible || mode() == Mode::kNonFinite;
}

/// true if a record's finite value is to be left out (the nonfinite mode, a reading's field)
inline bool leftNominal(double v, bool time_field) {
  return mode() == Mode::kNonFinite && std::isfinite(v) && !time_field;
}

/// `v` clamped to [−limit, limit] in the plausible mode (NaN and Inf kept), `v` otherwise.
inline double withinRange(double v, double limit) {
  if (!plausibleOnly() || !std::isfinite(v)) return v;
  return std::clamp(v, -limit, limit);
}

/// Aborts unless `ok`.
inline void check(bool ok, int tick, const char* what, const char* detail = "") {
  if (!ok) fail(tick, what, detail);
}

/// True if P is finite, symmetric and positive semi-definite, each to rounding relative to its
/// largest entry: asymmetry ≤ 1e-9·max|P|, smallest eigenvalue ≥ −1e-9·max|P| (the Joseph form
/// and the symmetrization keep both near 1e-16; 1e-9 leaves room for the conversions of the
/// outputs, e.g. the Euler-angle Jacobian of the pose covariance).
template <typename Matrix>
bool symmetricPsd(const Matrix& P) {
  // in one pass the figures of P.allFinite(), P.cwiseAbs().maxCoeff() and
  // (P - P.transpose()).cwiseAbs().maxCoeff() (a maximum does not depend on the order), and
  // below the factorization alone: the same verdicts, robot_tick 8 % faster (docs/fuzzing.md)
  double largest = 0.0, asymmetry = 0.0;
  for (Eigen::Index j = 0; j < P.cols(); ++j) {
    for (Eigen::Index i = 0; i < P.rows(); ++i) {
      if (!std::isfinite(P(i, j))) return false;
      largest = std::max(largest, std::abs(P(i, j)));
      asymmetry = std::max(asymmetry, std::abs(P(i, j) - P(j, i)));
    }
  }
  const double scale = std::max(1.0, largest);
  if (asymmetry > 1e-9 * scale) return false;
  // λ_min ≥ −ε ⟸ P + εI has a Cholesky factor: the cheap test first (the eigenvalues, the
  // targets' costliest check, only when it fails, e.g. for a covariance at the boundary): the
  // factorization Eigen::LLT::compute() runs, without the L1 norm it computes for rcond()
  Matrix shifted = P + Matrix::Identity(P.rows(), P.cols()) * (1e-9 * scale);
  if (Eigen::internal::llt_inplace<double, Eigen::Lower>::blocked(shifted) == -1) return true;
  const Eigen::SelfAdjointEigenSolver<Matrix> eig(P, Eigen::EigenvaluesOnly);
  return eig.info() == Eigen::Success && eig.eigenvalues().minCoeff() >= -1e-9 * scale;
}

/// Every output of one CoM estimate finite, every covariance symmetric PSD; aborts otherwise.
inline void checkEstimate(const ComEstimate& e, int tick, const char* robot) {
  check(e.pose.allFinite() && e.twist.allFinite() && e.acceleration.allFinite(), tick,
        "pose, twist or acceleration not finite:", robot);
  check(e.dcm.allFinite() && e.dcm_velocity.allFinite() && std::isfinite(e.dcm_time_constant), tick,
        "DCM, its velocity or b not finite:", robot);
  check(e.orientation.allFinite() && std::abs(e.orientation.norm() - 1.0) < 1e-6, tick,
        "orientation not a finite unit quaternion:", robot);
  check(e.accel_bias.allFinite() && e.gyro_bias.allFinite(), tick, "biases not finite:", robot);
  check(symmetricPsd(e.pose_covariance), tick, "pose covariance not finite symmetric PSD:", robot);
  check(symmetricPsd(e.twist_covariance), tick,
        "twist covariance not finite symmetric PSD:", robot);
  check(symmetricPsd(e.dcm_covariance), tick, "DCM covariance not finite symmetric PSD:", robot);
  check(symmetricPsd(e.dcm_velocity_covariance), tick,
        "DCM velocity covariance not finite symmetric PSD:", robot);
}

/// The filter state of one estimator: each axis's [c, ċ, b] covariance symmetric PSD.
inline void checkFilter(const ComEstimator& est, int tick, const char* robot) {
  for (int i = 0; i < 3; ++i) {
    check(symmetricPsd(est.axisCovariance(i)), tick,
          "axis state covariance not symmetric PSD:", robot);
  }
}

/// One record of a tick target's input, 10 bytes: which input field to spoil, for how many
/// ticks (1-8), and with what value. The value is the raw double of bytes 2-9, or, when bit 7 of
/// the field byte is set, one of the hostile values below picked by byte 2 (so a mutation that
/// sets one bit reaches them).
struct Record {
  int field = 0;
  int ticks = 1;
  double value = 0.0;
};

/// Values that broke or nearly broke estimators: bit flips, subnormals, sensor spikes.
inline constexpr double kHostile[] = {0.0,
                                      -0.0,
                                      1.0,
                                      -1.0,
                                      1.4e306,
                                      -1.4e306,
                                      1e300,
                                      -1e300,
                                      4.9e-324,
                                      2.2e-308,
                                      1e-300,
                                      1e-12,
                                      1e-6,
                                      50.0,
                                      1000.0,
                                      1e4,
                                      -1e4,
                                      1e6,
                                      1.5707963267948966,
                                      -1.5707963267948966,
                                      3.141592653589793,
                                      1e30,
                                      0.2,
                                      0.02,
                                      std::numeric_limits<double>::quiet_NaN(),
                                      std::numeric_limits<double>::infinity(),
                                      -std::numeric_limits<double>::infinity(),
                                      std::numeric_limits<double>::max(),
                                      std::numeric_limits<double>::lowest(),
                                      std::numeric_limits<double>::epsilon()};

/// Reads Records off the fuzz input, in order; a trailing partial record is ignored.
class RecordReader {
 public:
  RecordReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  /// the next record, false at the end of the input
  bool next(Record& r) {
    if (pos_ + 10 > size_) return false;
    const std::uint8_t* p = data_ + pos_;
    pos_ += 10;
    r.field = p[0] & 0x7f;
    r.ticks = (p[1] & 7) + 1;
    if ((p[0] & 0x80) != 0) {
      r.value = kHostile[p[2] % (sizeof(kHostile) / sizeof(kHostile[0]))];
    } else {
      std::memcpy(&r.value, p + 2, sizeof(double));
    }
    return true;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

}  // namespace ow::fuzz

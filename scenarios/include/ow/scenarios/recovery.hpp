// Recovery after a sensor fault (metric recovery_time_s, docs/scenarios.md): how long after a
// fault's end the DCM estimate's error is back near its fault-free level, from the error series
// of one run. Pure functions, no MuJoCo.
#pragma once

#include <string>
#include <vector>

namespace ow::scenarios {

/// How recovery is judged. Defaults: docs/scenarios.md, *Recovery*.
struct RecoveryCriterion {
  /// the error must stay below factor × nominal (1)
  double factor = 2.0;
  /// the nominal error is at least this (m): below it the threshold would be noise
  double nominal_floor_m = 0.001;
  /// length of the leading window whose RMS is compared with the threshold (s)
  double window_s = 0.1;
  /// a nominal window shorter than this gives no nominal (s)
  double min_nominal_s = 0.2;
};

/// What recoveryTime() found.
struct RecoveryResult {
  /// time from the fault's end to the first instant from which the windowed error stays below
  /// the threshold to the end of the observation (s); NaN if it never does
  double recovery_time_s = 0.0;
  /// RMS error over the fault-free window, before the floor (m; NaN without a window)
  double nominal_m = 0.0;
  /// factor × max(nominal, floor) (m)
  double threshold_m = 0.0;
  /// why recovery_time_s is NaN ("" when it is not)
  std::string reason;
};

/// The recovery of an error series `error` (m, one sample per time in `t`, uniformly sampled):
/// nominal = RMS of the samples with nominal_from <= t < nominal_to; from fault_end on, the RMS
/// of the error over the leading window [τ, τ + window_s) is compared with the threshold for every
/// τ up to observe_until − window_s; the recovery instant is the first τ >= fault_end from which
/// every later one is below it (a NaN error is never below). Throws std::invalid_argument if the
/// sizes differ.
RecoveryResult recoveryTime(const std::vector<double>& t, const std::vector<double>& error,
                            double nominal_from, double nominal_to, double fault_end,
                            double observe_until, const RecoveryCriterion& criterion = {});

}  // namespace ow::scenarios

#include "ow/scenarios/recovery.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace ow::scenarios {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// RMS of error[i] over the indices with from <= t[i] < to; NaN (and n = 0) if none.
double rmsBetween(const std::vector<double>& t, const std::vector<double>& error, double from,
                  double to, std::size_t& n) {
  double sum = 0.0;
  n = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < from || t[i] >= to) continue;
    sum += error[i] * error[i];
    ++n;
  }
  return n == 0 ? kNaN : std::sqrt(sum / static_cast<double>(n));
}

RecoveryResult never(RecoveryResult r, const std::string& reason) {
  r.recovery_time_s = kNaN;
  r.reason = reason;
  return r;
}

}  // namespace

RecoveryResult recoveryTime(const std::vector<double>& t, const std::vector<double>& error,
                            double nominal_from, double nominal_to, double fault_end,
                            double observe_until, const RecoveryCriterion& criterion) {
  if (t.size() != error.size()) {
    throw std::invalid_argument("recoveryTime: expected as many errors as times");
  }
  RecoveryResult r;
  // nominal: the fault-free window's RMS, floored
  std::size_t n_nominal = 0;
  r.nominal_m = rmsBetween(t, error, nominal_from, nominal_to, n_nominal);
  const double dt = t.size() > 1 ? t[1] - t[0] : 0.0;
  if (n_nominal == 0 || static_cast<double>(n_nominal) * dt < criterion.min_nominal_s - 0.5 * dt) {
    r.threshold_m = kNaN;
    return never(r, "no fault-free window before the fault");
  }
  r.threshold_m = criterion.factor * std::max(r.nominal_m, criterion.nominal_floor_m);
  // the leading windows [τ, τ + window) of w samples from the fault's end to the end of the
  // observation: walking back from the last one (a running sum), the earliest τ from which all
  // are below the threshold
  const auto w = static_cast<std::size_t>(
      std::max(1LL, dt > 0.0 ? std::llround(criterion.window_s / dt) : 1LL));
  double recovered_at = kNaN;
  std::size_t k = 0;
  while (k + w < t.size() && t[k + w] < observe_until - 0.5 * dt) ++k;
  if (k + w <= t.size() && t[k + w - 1] < observe_until - 0.5 * dt) {
    double sum = 0.0;
    for (std::size_t i = k; i < k + w; ++i) sum += error[i] * error[i];
    for (;; --k) {
      if (t[k] < fault_end - 0.5 * dt) break;
      const double rms = std::sqrt((sum < 0.0 ? 0.0 : sum) / static_cast<double>(w));  // NaN stays
      if (!(rms <= r.threshold_m)) break;
      recovered_at = t[k];
      if (k == 0) break;
      sum += error[k - 1] * error[k - 1] - error[k + w - 1] * error[k + w - 1];
    }
  }
  if (std::isnan(recovered_at)) {
    char why[160];
    std::snprintf(why, sizeof why,
                  "never recovers: the error's %.3g s RMS is above %.3g m at the end (t = %.3f s)",
                  criterion.window_s, r.threshold_m, observe_until);
    return never(r, why);
  }
  r.recovery_time_s = std::max(0.0, recovered_at - fault_end);
  return r;
}

}  // namespace ow::scenarios

#include "ow/scenarios/online_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace ow::scenarios {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The same expression as metrics.cpp's: ‖(a − b)_xy‖².
double horizontal2(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return (a - b).head<2>().squaredNorm();
}

/// The shift range of estimateLag for a sampling step dt.
int maxShiftOf(double max_lag_s, double dt) {
  return static_cast<int>(std::floor(max_lag_s / dt + 1e-9));
}

}  // namespace

OnlineHorizontalError::OnlineHorizontalError(double settle_s, double max_lag_s, double nominal_dt_s)
    : settle_s_(settle_s), max_lag_s_(max_lag_s), max_shift_(maxShiftOf(max_lag_s, nominal_dt_s)) {
  if (!(nominal_dt_s > 0.0) || max_shift_ < 0) {
    throw std::invalid_argument("OnlineHorizontalError: expected a step > 0 and max_lag_s >= 0");
  }
  const auto k = static_cast<std::size_t>(max_shift_);
  truth_ring_.resize(2 * k + 1);
  signal_ring_.resize(k + 1);
  shift_sums_.assign(2 * k + 1, 0.0);
  settle_index_ = 0;
}

void OnlineHorizontalError::add(double t, const Eigen::Vector3d& signal,
                                const Eigen::Vector3d& truth) {
  // sampling
  if (n_ == 0) {
    t_first_ = t;
  } else {
    const double step = t - t_last_;
    step_min_ = n_ == 1 ? step : std::min(step_min_, step);
    step_max_ = n_ == 1 ? step : std::max(step_max_, step);
  }
  t_last_ = t;
  if (!settled_ && t >= settle_s_) {
    settled_ = true;
    settle_index_ = n_;
  }

  // RMS and max over the settled samples
  if (t >= settle_s_) {
    const double e2 = horizontal2(signal, truth);
    sum_ += e2;
    ++n_settled_;
    worst_ = std::max(worst_, e2);
  }

  // the lag's sums, K samples late (signal[i] needs truth up to i + K)
  truth_ring_[n_ % truth_ring_.size()] = truth;
  signal_ring_[n_ % signal_ring_.size()] = signal;
  ++n_;
  accumulateDelayed();
}

void OnlineHorizontalError::accumulateDelayed() {
  const auto k = static_cast<std::size_t>(max_shift_);
  if (n_ < k + 1 || !settled_) return;
  const std::size_t i = n_ - 1 - k;
  if (i < settle_index_ + k) return;  // the window starts K samples after settling
  const Eigen::Vector3d& s = signal_ring_[i % signal_ring_.size()];
  // truth[i − K + m] for m = 0 … 2K is shift k = K − m; ring position (i − K + m) mod (2K + 1)
  const std::size_t ring = truth_ring_.size();
  std::size_t pos = (i - k) % ring;
  for (std::size_t m = 0; m < ring; ++m) {
    shift_sums_[2 * k - m] += horizontal2(s, truth_ring_[pos]);
    if (++pos == ring) pos = 0;
  }
  ++window_count_;
}

double OnlineHorizontalError::rms() const {
  return n_settled_ == 0 ? kNaN : std::sqrt(sum_ / static_cast<double>(n_settled_));
}

double OnlineHorizontalError::max() const {
  return worst_ < 0.0 ? kNaN : std::sqrt(worst_);
}

LagResult OnlineHorizontalError::lag(bool subsample) const {
  LagResult result{kNaN, kNaN, 0};
  if (n_ < 3) return result;

  // uniform sampling, as estimateLag checks it: every step within 1e-6 of the mean step
  const double dt = (t_last_ - t_first_) / static_cast<double>(n_ - 1);
  if (!(dt > 0.0)) throw std::invalid_argument("estimateLag: expected increasing time stamps");
  if (step_max_ - dt > 1e-6 * dt || dt - step_min_ > 1e-6 * dt) {
    throw std::invalid_argument("estimateLag: expected uniform sampling");
  }
  if (n_ < static_cast<std::size_t>(max_shift_) + 1 || window_count_ == 0) return result;

  std::vector<double> ms(shift_sums_.size());
  for (std::size_t j = 0; j < ms.size(); ++j) {
    ms[j] = shift_sums_[j] / static_cast<double>(window_count_);
  }
  return lagFromMeanSquares(ms, max_shift_, dt, subsample);
}

double OnlineErrorRms::rms() const {
  return n_ == 0 ? kNaN : std::sqrt(sum_ / static_cast<double>(n_));
}

double OnlineErrorRms::verticalRms() const {
  return n_ == 0 ? kNaN : std::sqrt(sum_z_ / static_cast<double>(n_));
}

}  // namespace ow::scenarios

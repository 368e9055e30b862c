// The error metrics of metrics.hpp computed while a run goes, in memory bounded by
// the configuration (max_lag_s / timestep_s samples), not by the run's duration: RMS, max and lag
// of one signal against the truth, each bit-for-bit the value horizontalErrorRms,
// horizontalErrorMax and estimateLag return on the whole series (the same sums in the same order;
// lag(): the shift range from the nominal step, see there); the CoM's 3-D and vertical RMS.
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <vector>

#include "ow/scenarios/metrics.hpp"

namespace ow::scenarios {

/// RMS, max and lag of ‖(signal − truth)_xy‖ over a stream of samples (W, m).
class OnlineHorizontalError {
 public:
  /// For samples every `nominal_dt_s` (s); settle_s and max_lag_s as in estimateLag. Sizes its
  /// buffers once: 2·max_lag_s/nominal_dt_s + 1 truth samples.
  OnlineHorizontalError(double settle_s, double max_lag_s, double nominal_dt_s);

  /// Adds the sample of time t (s, increasing).
  void add(double t, const Eigen::Vector3d& signal, const Eigen::Vector3d& truth);

  /// horizontalErrorRms of the samples so far (m).
  double rms() const;
  /// horizontalErrorMax of the samples so far (m).
  double max() const;
  /// estimateLag of the samples so far, with one difference: the shift range is
  /// floor(max_lag_s / nominal_dt_s + 1e-9), where estimateLag derives it from the mean step of
  /// the time stamps. Those are MuJoCo's accumulated time, whose mean step at 1 ms drifts with
  /// the run's length (600 s: 0.99999999998788 ms; 3600 s: 1.0000000000763 ms, which makes
  /// estimateLag's range ±99 instead of ±100 samples); the nominal step keeps ±max_lag_s.
  /// Throws std::invalid_argument for non-uniform sampling.
  LagResult lag(bool subsample = true) const;

 private:
  /// Adds signal sample i = n_ − 1 − K against truth[i − K … i + K] to the shift sums.
  void accumulateDelayed();

  double settle_s_, max_lag_s_;
  int max_shift_;  // K
  // RMS and max
  double sum_ = 0.0;
  std::size_t n_settled_ = 0;
  double worst_ = -1.0;
  // sampling: count, first and last time, smallest and largest step
  std::size_t n_ = 0;
  double t_first_ = 0.0, t_last_ = 0.0;
  double step_min_ = 0.0, step_max_ = 0.0;
  std::size_t settle_index_;  // first sample with t >= settle_s (n_ until seen)
  bool settled_ = false;
  // ring buffers: the last 2K + 1 truth samples, the last K + 1 signal samples
  std::vector<Eigen::Vector3d> truth_ring_, signal_ring_;
  // per shift k (index k + K): the sum over the window of ‖(signal[i] − truth[i − k])_xy‖²
  std::vector<double> shift_sums_;
  std::size_t window_count_ = 0;
};

/// errorRms and verticalErrorRms of a stream of samples, bit-for-bit (the same sums in the same
/// order), in constant memory.
class OnlineErrorRms {
 public:
  explicit OnlineErrorRms(double settle_s) : settle_s_(settle_s) {}

  /// Adds the sample of time t (s).
  void add(double t, const Eigen::Vector3d& signal, const Eigen::Vector3d& truth) {
    if (t < settle_s_) return;
    sum_ += (signal - truth).squaredNorm();
    const double e = signal.z() - truth.z();
    sum_z_ += e * e;
    ++n_;
  }
  /// errorRms of the samples so far (NaN before the first settled one).
  double rms() const;
  /// verticalErrorRms of the samples so far.
  double verticalRms() const;

 private:
  double settle_s_;
  double sum_ = 0.0, sum_z_ = 0.0;
  std::size_t n_ = 0;
};

}  // namespace ow::scenarios

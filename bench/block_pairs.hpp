// Harness steps and bare-MuJoCo steps timed in alternating blocks, for the harness/bare ratio
// (BM_HarnessVsMujocoInterleaved, `owcomm-profile-step interleaved`): a change of the host's
// speed (a shared virtual machine's CPU) lands on both halves of a pair, so the median of the
// pairs' ratios is steadier than the ratio of two separately timed runs.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ow::bench {

using Clock = std::chrono::steady_clock;

/// both loops restart (a fresh Harness, the keyframe) after this many steps, so that they time
/// the same state distribution whatever the run's length
constexpr int kResetPeriod = 5000;

inline double nsPerStep(Clock::duration elapsed, std::int64_t steps) {
  return std::chrono::duration<double, std::nano>(elapsed).count() / static_cast<double>(steps);
}

/// The p-quantile (0 … 1) of v by nearest rank; v non-empty.
inline double quantile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5)];
}

/// Per-step times of alternating blocks of kBlock harness steps and kBlock bare steps.
class BlockPairs {
 public:
  static constexpr int kBlock = 200;

  /// One pair: harness_step() kBlock times, then bare_step() kBlock times, each block timed.
  template <class HarnessStep, class BareStep>
  void run(HarnessStep&& harness_step, BareStep&& bare_step) {
    const auto t0 = Clock::now();
    for (int i = 0; i < kBlock; ++i) harness_step();
    const auto t1 = Clock::now();
    for (int i = 0; i < kBlock; ++i) bare_step();
    const auto t2 = Clock::now();
    harness_ns_.push_back(nsPerStep(t1 - t0, kBlock));
    mujoco_ns_.push_back(nsPerStep(t2 - t1, kBlock));
    ratio_.push_back(harness_ns_.back() / mujoco_ns_.back());
  }

  bool empty() const { return ratio_.empty(); }
  std::size_t size() const { return ratio_.size(); }
  const std::vector<double>& harnessNs() const { return harness_ns_; }
  const std::vector<double>& mujocoNs() const { return mujoco_ns_; }
  const std::vector<double>& ratio() const { return ratio_; }

 private:
  std::vector<double> harness_ns_, mujoco_ns_, ratio_;
};

}  // namespace ow::bench

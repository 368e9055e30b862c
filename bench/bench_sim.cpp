// The harness's cost per physics step against bare MuJoCo in the same run.
//   BM_MujocoStep: mj_step on the humanoid from "stand", torques of a joint PD on the true state
//     (19 multiply-adds, so the robot keeps standing and the contact set stays that of standing;
//     zero torques would collapse it and change the cost); reset to the keyframe every 5000 steps.
//   BM_HarnessStep: Harness::step() = physics + ground truth + IMU/encoder/F/T models + two FKMs +
//     both CoMMs + balance controller, same robot, same reset period (a fresh Harness).
// BM_HarnessStep reports ratio_vs_mujoco (target ≤ 1.15) and real_time_factor (target ≥ 20);
// BM_HarnessVsMujocoInterleaved measures the same ratio from alternating blocks (below).
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <vector>

#include "bare_mujoco_step.hpp"
#include "ow/sim/harness.hpp"

namespace {

using Clock = std::chrono::steady_clock;
constexpr int kResetPeriod = 5000;

double nsPerStep(Clock::duration elapsed, benchmark::IterationCount n) {
  return std::chrono::duration<double, std::nano>(elapsed).count() / static_cast<double>(n);
}
double g_mujoco_ns_per_step = 0.0;

void BM_MujocoStep(benchmark::State& state) {
  ow::bench::BareMujoco bare(OWCOMM_HUMANOID_MJCF);
  if (!bare.ok()) {
    state.SkipWithError(bare.error().c_str());
    return;
  }
  int k = 0;
  Clock::duration paused{};
  const auto start = Clock::now();
  for (auto _ : state) {
    bare.step();
    if (++k == kResetPeriod) {
      state.PauseTiming();
      const auto t0 = Clock::now();
      bare.reset();
      paused += Clock::now() - t0;
      k = 0;
      state.ResumeTiming();
    }
  }
  g_mujoco_ns_per_step = nsPerStep(Clock::now() - start - paused, state.iterations());
  state.counters["ns_per_step"] = g_mujoco_ns_per_step;
  state.counters["real_time_factor"] = bare.model()->opt.timestep * 1e9 / g_mujoco_ns_per_step;
}

void BM_HarnessStep(benchmark::State& state) {
  const ow::sim::HarnessConfig config =
      ow::sim::defaultHarnessConfig(OWCOMM_HUMANOID_MJCF, OWCOMM_HUMANOID_URDF);
  auto harness = std::make_unique<ow::sim::Harness>(config);
  int k = 0;
  Clock::duration paused{};
  const auto start = Clock::now();
  for (auto _ : state) {
    benchmark::DoNotOptimize(harness->step());
    if (++k == kResetPeriod) {
      state.PauseTiming();
      const auto t0 = Clock::now();
      harness = std::make_unique<ow::sim::Harness>(config);
      paused += Clock::now() - t0;
      k = 0;
      state.ResumeTiming();
    }
  }
  const double ns = nsPerStep(Clock::now() - start - paused, state.iterations());
  state.counters["ns_per_step"] = ns;
  state.counters["real_time_factor"] = config.timestep * 1e9 / ns;
  if (g_mujoco_ns_per_step > 0.0) state.counters["ratio_vs_mujoco"] = ns / g_mujoco_ns_per_step;
}

// The same two loops alternating in blocks of 200 steps inside one benchmark (both restarted
// every 5000 steps): a change of the host's speed lands on both halves of a block pair, so the
// median of the pairs' ratios (ratio_vs_mujoco) is steadier than BM_HarnessStep's ratio to a
// BM_MujocoStep timed seconds earlier; on a shared virtual machine that one moved by ±0.02.
// The benchmark's own time is that of one harness block plus one bare block.
void BM_HarnessVsMujocoInterleaved(benchmark::State& state) {
  const ow::sim::HarnessConfig config =
      ow::sim::defaultHarnessConfig(OWCOMM_HUMANOID_MJCF, OWCOMM_HUMANOID_URDF);
  auto harness = std::make_unique<ow::sim::Harness>(config);
  ow::bench::BareMujoco bare(OWCOMM_HUMANOID_MJCF);
  if (!bare.ok()) {
    state.SkipWithError(bare.error().c_str());
    return;
  }
  constexpr int kBlock = 200;
  std::vector<double> ratio, harness_ns, mujoco_ns;
  int k = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    for (int i = 0; i < kBlock; ++i) benchmark::DoNotOptimize(harness->step());
    const auto t1 = Clock::now();
    for (int i = 0; i < kBlock; ++i) bare.step();
    const auto t2 = Clock::now();
    harness_ns.push_back(nsPerStep(t1 - t0, kBlock));
    mujoco_ns.push_back(nsPerStep(t2 - t1, kBlock));
    ratio.push_back(harness_ns.back() / mujoco_ns.back());
    if ((k += kBlock) >= kResetPeriod) {
      state.PauseTiming();
      harness = std::make_unique<ow::sim::Harness>(config);
      bare.reset();
      k = 0;
      state.ResumeTiming();
    }
  }
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  if (!ratio.empty()) {
    state.counters["ratio_vs_mujoco"] = median(ratio);
    state.counters["harness_ns_per_step"] = median(harness_ns);
    state.counters["mujoco_ns_per_step"] = median(mujoco_ns);
    state.counters["real_time_factor"] = config.timestep * 1e9 / median(harness_ns);
  }
}

}  // namespace

BENCHMARK(BM_MujocoStep)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK(BM_HarnessStep)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK(BM_HarnessVsMujocoInterleaved)->Unit(benchmark::kMillisecond)->MinTime(6.0);

// The harness's cost per physics step against bare MuJoCo in the same run.
//   BM_MujocoStep: mj_step on the humanoid from "stand", torques of a joint PD on the true state
//     (19 multiply-adds, so the robot keeps standing and the contact set stays that of standing;
//     zero torques would collapse it and change the cost); reset to the keyframe every 5000 steps.
//   BM_HarnessStep: Harness::step() = physics + ground truth + IMU/encoder/F/T models + the robot
//     side (contacts, fused attitude, two leg odometries, both CoMMs) + balance controller, same
//     robot, same reset period (a fresh Harness).
// BM_HarnessStep reports ratio_vs_mujoco (target ≤ 1.15) and real_time_factor (target ≥ 20);
// BM_HarnessVsMujocoInterleaved measures the same ratio from alternating blocks (below).
// BM_GaussianZiggurat / BM_GaussianStdNormal: the sensors' normal draws against the plain ones.
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <chrono>
#include <cstdint>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "bare_mujoco_step.hpp"
#include "block_pairs.hpp"
#include "ow/sim/harness.hpp"
#include "ow/sim/sensors/rng.hpp"

namespace {

using ow::bench::Clock;
using ow::bench::kResetPeriod;
using ow::bench::nsPerStep;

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
  ow::bench::BlockPairs pairs;
  int k = 0;
  for (auto _ : state) {
    pairs.run([&] { benchmark::DoNotOptimize(harness->step()); }, [&] { bare.step(); });
    if ((k += ow::bench::BlockPairs::kBlock) >= kResetPeriod) {
      state.PauseTiming();
      harness = std::make_unique<ow::sim::Harness>(config);
      bare.reset();
      k = 0;
      state.ResumeTiming();
    }
  }
  if (!pairs.empty()) {
    const double harness_ns = ow::bench::quantile(pairs.harnessNs(), 0.5);
    state.counters["ratio_vs_mujoco"] = ow::bench::quantile(pairs.ratio(), 0.5);
    state.counters["harness_ns_per_step"] = harness_ns;
    state.counters["mujoco_ns_per_step"] = ow::bench::quantile(pairs.mujocoNs(), 0.5);
    state.counters["real_time_factor"] = config.timestep * 1e9 / harness_ns;
  }
}

}  // namespace

// The sensor models' Gaussian draws (≈ 28 per harness step): the ziggurat that sim/ keeps for
// speed, against the standard library's normal distribution (libstdc++: Marsaglia's polar
// method) on the same generator, the plain version it replaced.
void BM_GaussianZiggurat(benchmark::State& state) {
  ow::sim::Rng rng(7);
  for (auto _ : state) benchmark::DoNotOptimize(rng.gaussian());
}

/// ow::sim::Rng as a standard uniform random bit generator.
struct RngBits {
  using result_type = std::uint64_t;
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return std::numeric_limits<result_type>::max(); }
  result_type operator()() { return rng.next(); }
  ow::sim::Rng rng;
};

void BM_GaussianStdNormal(benchmark::State& state) {
  RngBits bits{ow::sim::Rng(7)};
  std::normal_distribution<double> normal(0.0, 1.0);
  for (auto _ : state) benchmark::DoNotOptimize(normal(bits));
}

BENCHMARK(BM_GaussianZiggurat);
BENCHMARK(BM_GaussianStdNormal);
BENCHMARK(BM_MujocoStep)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK(BM_HarnessStep)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK(BM_HarnessVsMujocoInterleaved)->Unit(benchmark::kMillisecond)->MinTime(6.0);

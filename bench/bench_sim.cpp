// The harness's cost per physics step against bare MuJoCo in the same run.
//   BM_MujocoStep: mj_step on the humanoid from "stand", torques of a joint PD on the true state
//     (19 multiply-adds, so the robot keeps standing and the contact set stays that of standing;
//     zero torques would collapse it and change the cost); reset to the keyframe every 5000 steps.
//   BM_HarnessStep: Harness::step() = physics + ground truth + IMU/encoder/F/T models + two FKMs +
//     both CoMMs + balance controller, same robot, same reset period (a fresh Harness).
// BM_HarnessStep reports ratio_vs_mujoco (target ≤ 1.15) and real_time_factor (target ≥ 20).
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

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
  char error[512] = "";
  mjModel* m = mj_loadXML(OWCOMM_HUMANOID_MJCF, nullptr, error, sizeof(error));
  if (m == nullptr) {
    state.SkipWithError(error);
    return;
  }
  mjData* d = mj_makeData(m);
  const int key = mj_name2id(m, mjOBJ_KEY, "stand");
  std::vector<double> q_key(m->key_qpos + key * m->nq, m->key_qpos + (key + 1) * m->nq);
  auto reset = [&] {
    mj_resetDataKeyframe(m, d, key);
    mj_forward(m, d);
  };
  reset();
  int k = 0;
  Clock::duration paused{};
  const auto start = Clock::now();
  for (auto _ : state) {
    ow::bench::bareMujocoStep(m, d, q_key);
    if (++k == kResetPeriod) {
      state.PauseTiming();
      const auto t0 = Clock::now();
      reset();
      paused += Clock::now() - t0;
      k = 0;
      state.ResumeTiming();
    }
  }
  g_mujoco_ns_per_step = nsPerStep(Clock::now() - start - paused, state.iterations());
  state.counters["ns_per_step"] = g_mujoco_ns_per_step;
  state.counters["real_time_factor"] = m->opt.timestep * 1e9 / g_mujoco_ns_per_step;
  mj_deleteData(d);
  mj_deleteModel(m);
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

}  // namespace

BENCHMARK(BM_MujocoStep)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK(BM_HarnessStep)->Unit(benchmark::kMicrosecond)->MinTime(2.0);

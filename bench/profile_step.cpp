// owcomm-profile-step: a fixed number of harness or bare-MuJoCo steps, for callgrind / perf, and a
// dump of every record for checking that an optimization leaves the results unchanged.
//
//   owcomm-profile-step harness|mujoco [STEPS] [--push] [--true-dcm] [--dump FILE]
//   owcomm-profile-step interleaved [STEPS]
//
// `harness` runs Harness::step() (default config, seed 1; --push adds a 20 N s forward pelvis push
// at 1 s, --true-dcm feeds the controller the true DCM instead of the estimate), `mujoco` the loop
// of BM_MujocoStep (joint PD on the true state + mj_step). Both call one noinline function per step
// (profiledHarnessStep / profiledMujocoStep), so
//   valgrind --tool=callgrind --toggle-collect='*profiledHarnessStep*' owcomm-profile-step harness
// counts the instructions of the steps only; each mode prints its wall time per step (the
// --dump writing included when given). --dump writes each record's doubles (truth, real
// and commanded CoMM, raw kinematics, controller; all as doubles, the support polygon padded to its
// capacity, so every record has the same size; native endianness).
#include <mujoco/mujoco.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "bare_mujoco_step.hpp"
#include "block_pairs.hpp"
#include "ow/sim/harness.hpp"

namespace {

[[gnu::noinline]] const ow::sim::StepRecord& profiledHarnessStep(ow::sim::Harness& h) {
  return h.step();
}

[[gnu::noinline]] void profiledMujocoStep(ow::bench::BareMujoco& bare) {
  bare.step();
}

using ow::bench::Clock;
using ow::bench::nsPerStep;

template <class T>
void put(std::FILE* f, const T& x) {
  std::fwrite(&x, sizeof(T), 1, f);
}

template <class Derived>
void putMatrix(std::FILE* f, const Eigen::MatrixBase<Derived>& x) {
  for (Eigen::Index i = 0; i < x.size(); ++i) put(f, x.derived().data()[i]);
}

void dump(std::FILE* f, const ow::sim::StepRecord& r) {
  put(f, r.t);
  const ow::sim::GroundTruth& g = r.truth;
  putMatrix(f, g.com);
  putMatrix(f, g.com_velocity);
  putMatrix(f, g.com_acceleration);
  putMatrix(f, g.angular_momentum);
  putMatrix(f, g.dcm);
  putMatrix(f, g.cop);
  putMatrix(f, g.ground_force);
  put(f, static_cast<double>(g.support_polygon.size));
  for (int i = 0; i < ow::sim::SupportPolygon::kCapacity; ++i) {
    putMatrix(f, i < g.support_polygon.size
                     ? g.support_polygon.vertices[static_cast<std::size_t>(i)]
                     : Eigen::Vector2d::Zero().eval());
  }
  put(f, g.left_normal_force);
  put(f, g.right_normal_force);
  putMatrix(f, g.pelvis_position);
  putMatrix(f, g.pelvis_quaternion);
  putMatrix(f, r.est_com);
  putMatrix(f, r.est_com_velocity);
  putMatrix(f, r.est_dcm);
  putMatrix(f, r.est_dcm_covariance);
  putMatrix(f, r.raw_com);
  putMatrix(f, r.raw_com_velocity);
  putMatrix(f, r.raw_dcm);
  putMatrix(f, r.cmd_com);
  putMatrix(f, r.cmd_dcm);
  putMatrix(f, r.cmd_dcm_covariance);
  put(f, static_cast<double>(r.real_status));
  put(f, static_cast<double>(r.commanded_status));
  putMatrix(f, r.controller_dcm);
  putMatrix(f, r.cop_desired);
  putMatrix(f, r.cop_clamped);
  putMatrix(f, r.push_force);
}

}  // namespace

// ow::bench::BlockPairs (block_pairs.hpp) over `steps` steps, both loops restarted every
// kResetPeriod steps like the benchmark; prints the medians and the ratio's quartiles.
int interleaved(long steps) {
  const ow::sim::HarnessConfig config =
      ow::sim::defaultHarnessConfig(OWCOMM_HUMANOID_MJCF, OWCOMM_HUMANOID_URDF);
  auto h = std::make_unique<ow::sim::Harness>(config);
  ow::bench::BareMujoco bare(OWCOMM_HUMANOID_MJCF);
  if (!bare.ok()) {
    std::fprintf(stderr, "%s\n", bare.error().c_str());
    return 1;
  }
  constexpr long kBlock = ow::bench::BlockPairs::kBlock;
  ow::bench::BlockPairs pairs;
  for (long done = 0; done < steps; done += kBlock) {
    if (done > 0 && done % ow::bench::kResetPeriod == 0) {
      h = std::make_unique<ow::sim::Harness>(config);
      bare.reset();
    }
    pairs.run([&] { profiledHarnessStep(*h); }, [&] { profiledMujocoStep(bare); });
  }
  using ow::bench::quantile;
  std::printf(
      "%zu block pairs of %ld steps: harness %.0f ns, bare MuJoCo %.0f ns per step (medians); "
      "ratio median %.4f, quartiles %.4f %.4f\n",
      pairs.size(), kBlock, quantile(pairs.harnessNs(), 0.5), quantile(pairs.mujocoNs(), 0.5),
      quantile(pairs.ratio(), 0.5), quantile(pairs.ratio(), 0.25), quantile(pairs.ratio(), 0.75));
  return 0;
}

int main(int argc, char** argv) {
  if (argc >= 2 && std::strcmp(argv[1], "interleaved") == 0) {
    return interleaved(argc >= 3 ? std::strtol(argv[2], nullptr, 10) : 100000);
  }
  if (argc < 2 || (std::strcmp(argv[1], "harness") != 0 && std::strcmp(argv[1], "mujoco") != 0)) {
    std::fprintf(stderr,
                 "usage: %s harness|mujoco [STEPS] [--push] [--true-dcm] [--dump FILE]\n"
                 "       %s interleaved [STEPS]\n",
                 argv[0], argv[0]);
    return 2;
  }
  const bool harness = std::strcmp(argv[1], "harness") == 0;
  long steps = 3000;
  bool push = false;
  bool true_dcm = false;
  const char* dump_path = nullptr;
  for (int i = 2; i < argc; ++i) {
    if (std::strcmp(argv[i], "--push") == 0) {
      push = true;
    } else if (std::strcmp(argv[i], "--true-dcm") == 0) {
      true_dcm = true;
    } else if (std::strcmp(argv[i], "--dump") == 0 && i + 1 < argc) {
      dump_path = argv[++i];
    } else {
      steps = std::strtol(argv[i], nullptr, 10);
    }
  }

  if (harness) {
    ow::sim::HarnessConfig config =
        ow::sim::defaultHarnessConfig(OWCOMM_HUMANOID_MJCF, OWCOMM_HUMANOID_URDF);
    if (true_dcm) config.dcm_source = ow::sim::DcmSource::kTrue;
    if (push) config.pushes = {ow::sim::Push::fromImpulse("pelvis", {20.0, 0.0, 0.0}, 1.0, 0.1)};
    ow::sim::Harness h(config);
    std::FILE* f = dump_path != nullptr ? std::fopen(dump_path, "wb") : nullptr;
    const auto start = Clock::now();
    for (long k = 0; k < steps; ++k) {
      const ow::sim::StepRecord& r = profiledHarnessStep(h);
      if (f != nullptr) dump(f, r);
    }
    const double ns = nsPerStep(Clock::now() - start, steps);
    if (f != nullptr) std::fclose(f);
    std::printf(
        "%ld harness steps, %.0f ns per step; FKM base-frame passes reused: real %lld, commanded "
        "%lld\n",
        steps, ns, static_cast<long long>(h.robotSide().realOdometry().reusedPasses()),
        static_cast<long long>(h.robotSide().commandedOdometry().reusedPasses()));
    return 0;
  }

  ow::bench::BareMujoco bare(OWCOMM_HUMANOID_MJCF);
  if (!bare.ok()) {
    std::fprintf(stderr, "%s\n", bare.error().c_str());
    return 1;
  }
  const auto start = Clock::now();
  for (long k = 0; k < steps; ++k) profiledMujocoStep(bare);
  std::printf("%ld bare MuJoCo steps, %.0f ns per step\n", steps,
              nsPerStep(Clock::now() - start, steps));
  return 0;
}

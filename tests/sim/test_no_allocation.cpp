// The per-step paths of every sensor model allocate nothing. Eigen allocates with malloc, not
// operator new, so this test interposes malloc itself (glibc's __libc_malloc does the work)
// and counts calls while the sensors step.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "ow/sim/sensors/encoder_model.hpp"
#include "ow/sim/sensors/force_torque_model.hpp"
#include "ow/sim/sensors/imu_presets.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define OW_TEST_COUNT_MALLOC 0  // the sanitizer owns malloc
#elif defined(__GLIBC__)
#define OW_TEST_COUNT_MALLOC 1
#else
#define OW_TEST_COUNT_MALLOC 0
#endif

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace

#if OW_TEST_COUNT_MALLOC
extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* malloc(std::size_t size) noexcept {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  return __libc_malloc(size);
}
#endif

namespace ow::sim {
namespace {

TEST(NoAllocation, SensorStepsAllocateNothing) {
  if (!OW_TEST_COUNT_MALLOC)
    GTEST_SKIP() << "malloc cannot be interposed in this build (AddressSanitizer owns it, or the C "
                    "library is not glibc): allocation counting is off";
  ImuConfig imu_config = imu_presets::bmi088();
  imu_config.latency_steps = 5;
  ImuModel imu(imu_config, 1e-3, 1);
  EncoderConfig enc_config = encoder_presets::icubAea12bit();
  enc_config.latency_steps = 3;
  enc_config.noise_sigma = 1e-4;
  enc_config.velocity_filter_cutoff_hz = 50.0;
  JointEncoders encoders(enc_config, 29, 1e-3, 2);
  ForceTorqueConfig ft_config = ft_presets::atiAxia80M20();
  ft_config.latency_steps = 2;
  ForceTorqueModel ft(ft_config, 1e-3, 3);
  const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(29, -1.0, 1.0);
  ImuTruth truth;
  truth.I_f = {0.0, 0.0, 9.81};
  const Wrench w = Wrench::Constant(1.0);

  // the counter must see both kinds of allocation, or a zero below would prove nothing
  g_allocations = 0;
  g_counting = true;
  {
    const Eigen::VectorXd eigen_probe = Eigen::VectorXd::Zero(100);
    const std::vector<int> std_probe(100, 1);
    EXPECT_EQ(eigen_probe.size() + static_cast<long>(std_probe.size()), 200);
  }
  g_counting = false;
  ASSERT_GE(g_allocations.load(), 2) << "the counting malloc is not in use";

  g_allocations = 0;
  g_counting = true;
  double sink = 0.0;
  for (int k = 0; k < 1000; ++k) {
    sink += imu.step(k * 1e-3, truth).I_f.z();
    sink += encoders.step(k * 1e-3, q).q[0];
    sink += ft.step(k * 1e-3, w).S_wrench[0];
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace ow::sim

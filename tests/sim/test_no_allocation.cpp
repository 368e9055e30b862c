// The per-step paths of every sensor model allocate nothing: every operator new and malloc /
// calloc / realloc of the executable is counted (tests/support/counting_allocator.cpp; Eigen
// allocates with malloc, not operator new) while the sensors step.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "counting_allocator.hpp"
#include "ow/sim/sensors/encoder_model.hpp"
#include "ow/sim/sensors/force_torque_model.hpp"
#include "ow/sim/sensors/imu_presets.hpp"

namespace ow::sim {
namespace {

TEST(NoAllocation, SensorStepsAllocateNothing) {
  if (!ow::test::countsMalloc())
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
  const auto allocations = [] { return ow::test::newCount() + ow::test::mallocCount(); };
  long before = allocations();
  {
    const Eigen::VectorXd eigen_probe = Eigen::VectorXd::Zero(100);
    const std::vector<int> std_probe(100, 1);
    ow::test::touch(eigen_probe.data());
    ow::test::touch(std_probe.data());
  }
  ASSERT_GE(allocations() - before, 2) << "the counting malloc is not in use";

  before = allocations();
  double sink = 0.0;
  for (int k = 0; k < 1000; ++k) {
    sink += imu.step(k * 1e-3, truth).I_f.z();
    sink += encoders.step(k * 1e-3, q).q[0];
    sink += ft.step(k * 1e-3, w).S_wrench[0];
  }
  EXPECT_EQ(allocations() - before, 0);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace ow::sim

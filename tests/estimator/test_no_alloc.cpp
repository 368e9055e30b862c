// update() allocates nothing after construction — the CoM estimator's, the module's and the whole
// robot-side pipeline's (contacts, attitude, leg odometry, both CoMMs). A counting global operator
// new in this executable (its own, so no other test runs with the replacement) and, under glibc,
// an interposed malloc (Eigen's dynamic matrices allocate with malloc, not operator new) see
// every heap allocation.
#include <gtest/gtest.h>

#include <limits>

#include "ow/estimator/com_module.hpp"
#include "synthetic_lipm.hpp"

#if defined(OWCOMM_TEST_ROBOT)
#include "biped.hpp"
#include "ow/robot/robot_pipeline.hpp"
#endif

#include "counting_allocator.hpp"

namespace {

// the counter itself must see allocations, or a zero below would prove nothing
TEST(NoAllocation, CounterSeesAllocations) {
  const long before = ow::test::newCount();
  auto* v = new std::vector<double>(100);
  ow::test::touch(v);  // escapes: neither allocation may be elided
  ow::test::touch(v->data());
  delete v;
  EXPECT_GE(ow::test::newCount() - before, 2);
  if (ow::test::countsMalloc()) {
    const long mallocs = ow::test::mallocCount();
    Eigen::VectorXd x = Eigen::VectorXd::Zero(50);  // Eigen: malloc, not operator new
    ow::test::touch(x.data());
    EXPECT_GT(ow::test::mallocCount(), mallocs);
  }
}

TEST(NoAllocation, EstimatorAndModuleUpdateAllocateNothing) {
  ow::synthetic::LipmScenario s;
  s.duration = 2.0;
  const auto run = ow::synthetic::simulate(s);  // allocates: before counting
  ow::ComModule module{ow::ComModuleConfig{}};
  const ow::ComEstimatorModel model{ow::ComEstimatorConfig{}};
  ow::ComEstimator est(model);
  // inputs prepared in advance, bad ones included, so every code path runs while counting
  std::vector<ow::ComInput> inputs;
  for (const auto& smp : run) inputs.push_back(smp.input);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  inputs[100].W_T_M(0, 3) = nan;
  inputs[200].imu.linear_acceleration.x() = nan;
  inputs[300].imu.orientation = ow::Quaternion(0, 0, 0, 0);
  inputs[400].W_T_M(1, 3) += 0.5;                                  // gated outlier
  inputs[500].stamp = inputs[499].stamp;                           // repeated stamp
  inputs[600].W_T_M(0, 0) = 3.0;                                   // non-orthonormal rotation
  for (int k = 1200; k < 1400; ++k) inputs[k].W_T_M(2, 3) += 0.3;  // outliers → reset
  // implausible but finite: a gyro bit flip, a covariance not positive definite, a lever arm
  // too long, a spike integrated that gates the orientation until it restarts
  inputs[700].imu.angular_velocity.x() = 1.4e306;
  inputs[710].kinematic_covariance = -Eigen::Matrix<double, 6, 6>::Identity();
  inputs[720].W_r_IM = Eigen::Vector3d(1e200, 0.0, 0.0);
  inputs[1500].imu.angular_velocity.x() += 30.0;

  const long before = ow::test::newCount();
  const long mallocs_before = ow::test::mallocCount();
  int rejected = 0;
  for (const ow::ComInput& in : inputs) {
    rejected += est.update(in).anyRejected() ? 1 : 0;
    module.update(in, in);
  }
  const long allocations = ow::test::newCount() - before;
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(ow::test::mallocCount() - mallocs_before, 0);
  EXPECT_GT(rejected, 200);  // the bad inputs did run through update()
}

#if defined(OWCOMM_TEST_ROBOT)
TEST(NoAllocation, RobotPipelineUpdateAllocatesNothing) {
  // a standing biped, then a swinging leg, a lifted and landed foot (re-anchoring, levelling) and
  // every kind of bad input, prepared in advance so every path of update() runs while counting
  ow::RobotPipelineConfig config;
  config.joint_angle_variance = 1e-7;
  config.joint_velocity_variance = 0.2;
  config.com_offset.enabled = true;  // its stage too (off by default)
  for (ow::BaseOrientationSource source :
       {ow::BaseOrientationSource::kFused, ow::BaseOrientationSource::kImu,
        ow::BaseOrientationSource::kStanceFoot}) {
    config.base_orientation = source;
    const ow::RobotPipelineModel model(ow::test::bipedModel(), ow::test::bipedDescription(),
                                       ow::test::bipedJoints(), config);
    ow::RobotPipeline pipeline(model);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double weight = ow::test::bipedMass() * 9.81;
    std::vector<ow::RobotInput> inputs(3000, model.makeInput());
    for (std::size_t k = 0; k < inputs.size(); ++k) {
      ow::RobotInput& in = inputs[k];
      in.stamp = 1e-3 * static_cast<double>(k + 1);
      const bool lifted = k >= 1000 && k < 1300;
      in.q[0] = lifted ? -0.1 : 0.0;
      in.ankle_wrench = {ow::test::ankleWrench(lifted ? weight : 0.5 * weight, 0.02),
                         ow::test::ankleWrench(lifted ? 0.0 : 0.5 * weight, 0.02)};
      in.q_cmd[2] = 0.01 * std::sin(0.01 * static_cast<double>(k));
    }
    inputs[400].q[3] = nan;
    inputs[500].dq[1] = nan;
    inputs[600].ankle_wrench[0][2] = nan;
    inputs[700].imu.angular_velocity.setConstant(nan);
    inputs[700].imu.orientation = ow::Quaternion(nan, nan, nan, nan);
    inputs[800].stamp = inputs[799].stamp;
    inputs[900].q_cmd[0] = nan;
    inputs[950].imu.angular_velocity.y() = 1.4e306;  // a gyro bit flip
    inputs[960].ankle_wrench[1][2] = -1e306;         // a wrench word corrupt
    for (int k = 1800; k < 1820; ++k)
      inputs[k].ankle_wrench = {ow::Wrench::Zero(), ow::Wrench::Zero()};
    for (int k = 2000; k < 2010; ++k) inputs[k].q[1] += 0.3;  // an encoder glitch

    const long before = ow::test::newCount();
    const long mallocs_before = ow::test::mallocCount();
    std::uint32_t flags = 0;
    for (const ow::RobotInput& in : inputs) flags |= pipeline.update(in).status.bits();
    EXPECT_EQ(ow::test::newCount() - before, 0);
    EXPECT_EQ(ow::test::mallocCount() - mallocs_before, 0);
    // the bad inputs and the landing did run through update()
    for (ow::RobotFlag f : {ow::RobotFlag::kJointPositionRejected, ow::RobotFlag::kWrenchRejected,
                            ow::RobotFlag::kTimestampRejected, ow::RobotFlag::kNoStanceFoot,
                            ow::RobotFlag::kComOffsetFrozen}) {
      EXPECT_NE(flags & static_cast<std::uint32_t>(f), 0u) << ow::toString(f);
    }
    if (source == ow::BaseOrientationSource::kFused) {
      EXPECT_NE(flags & static_cast<std::uint32_t>(ow::RobotFlag::kFootReanchored), 0u);
    }
  }
}
#endif

}  // namespace

// The real-time path allocates nothing: every operator new and malloc / calloc / realloc of the
// executable counted (tests/support/counting_allocator.cpp) around each call. AddressSanitizer
// owns malloc itself, so under -DOWCOMM_SANITIZE=ON malloc is not counted and the test skips,
// saying so (the Release build in CI runs it).
#include <gtest/gtest.h>

#include <array>

#include "counting_allocator.hpp"
#include "ow/estimator/kinematics/kinematics.hpp"
#include "test_models.hpp"

namespace ow {
namespace {

TEST(Allocation, NoAllocationPerCall) {
  if (!test::countsMalloc()) {
    GTEST_SKIP() << "malloc cannot be interposed in this build (AddressSanitizer owns it, or the C "
                    "library is not glibc): allocation counting is off";
  }
  const RobotModel model = loadUrdfString(test::kBranchingUrdf, "branching.urdf");
  KinematicsData data(model);
  std::mt19937 rng(1);
  const Eigen::VectorXd q = test::randomJointPositions(model, rng);
  const Eigen::VectorXd qdot = test::randomVector(model.nq(), 1.0, rng);
  const Eigen::Matrix4d W_T_B =
      test::pose(test::randomRotation(rng).toRotationMatrix(), Eigen::Vector3d(0.1, 0.2, 0.3));
  CartesianVelocity base_velocity;
  base_velocity << 0.1, 0.2, 0.3, 0.4, 0.5, 0.6;
  const std::array<StanceFoot, 2> feet{StanceFoot{model.linkIndex("tool"), {0, 0, 0}, 1.0},
                                       StanceFoot{model.linkIndex("wheel"), {0, 0.2, 0}, 1.0}};
  const Eigen::VectorXd source = q.reverse();
  const std::vector<std::string> names{"spin", "lift", "wrist", "shoulder"};
  const JointIndexMap map(model, names);
  Eigen::VectorXd q_mapped(model.nq());

  const long before = test::newCount() + test::mallocCount();
  forwardKinematics(model, data, W_T_B, q);
  centerOfMass(model, data, W_T_B, q);
  comJacobian(model, data, W_T_B, q);
  computeComState(model, data, W_T_B, base_velocity, q, qdot);
  anchoredCenterOfMass(model, data, feet, Eigen::Matrix3d::Identity(), q);
  map.toModel(source, q_mapped);
  EXPECT_EQ(test::newCount() + test::mallocCount() - before, 0);

  // the counter works: a VectorXd allocates
  const long probe = test::mallocCount();
  Eigen::VectorXd v(17);
  v.setZero();
  test::touch(v.data());
  EXPECT_GT(test::mallocCount() - probe, 0) << v.sum();
}

}  // namespace
}  // namespace ow

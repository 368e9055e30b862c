// Our kinematics against MuJoCo 2.2 on the same robots: total mass, CoM (subtree_com of the
// root), CoM velocity (subtree_linvel) and CoM Jacobian (mj_jacSubtreeCom) at random
// configurations with random base poses and velocities.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "mujoco_urdf.hpp"
#include "ow/estimator/kinematics/kinematics.hpp"
#include "ow/models/mjcf_compat.hpp"
#include "ow/models/urdf_import.hpp"
#include "test_models.hpp"

namespace ow {
namespace {

namespace fs = std::filesystem;
const fs::path kThirdParty = fs::path(OWCOMM_SHARED_DIR) / "models/third_party";
/// the copies the project ships (models/third_party): these tests never skip for them
const fs::path kShipped = fs::path(OWCOMM_SOURCE_DIR) / "models/third_party";

/// fails the running test on any MuJoCo warning (MuJoCo's own test-fixture habit)
std::vector<std::string> g_mujoco_warnings;
void recordWarning(const char* msg) {
  g_mujoco_warnings.emplace_back(msg);
}

/// one robot seen by both libraries, with the index maps between their coordinates
struct Pair {
  RobotModel model;
  models::MjModelPtr m;
  int root_body = -1;
  int free_qpos = -1;
  int free_dof = -1;
  std::vector<int> qpos_adr;  ///< MuJoCo qpos address of our q[i]
  std::vector<int> dof_adr;   ///< MuJoCo dof address of our q[i]
};

Pair makePair(RobotModel model, models::MjModelPtr m) {
  Pair p;
  p.model = std::move(model);
  p.m = std::move(m);
  p.root_body = mj_name2id(p.m.get(), mjOBJ_BODY, p.model.links[0].name.c_str());
  for (int j = 0; j < p.m->njnt; ++j) {
    if (p.m->jnt_type[j] == mjJNT_FREE) {
      p.free_qpos = p.m->jnt_qposadr[j];
      p.free_dof = p.m->jnt_dofadr[j];
    }
  }
  for (int i = 0; i < p.model.nq(); ++i) {
    const int j = mj_name2id(p.m.get(), mjOBJ_JOINT, p.model.jointName(i).c_str());
    p.qpos_adr.push_back(j >= 0 ? p.m->jnt_qposadr[j] : -1);
    p.dof_adr.push_back(j >= 0 ? p.m->jnt_dofadr[j] : -1);
  }
  return p;
}

/// loads a URDF both ways: our loader, and the simulation model the harness builds from it
/// (MuJoCo's URDF importer, ow::models::simulationMjcfFromUrdf); errors throw
Pair loadUrdfPair(const fs::path& urdf) {
  g_mujoco_warnings.clear();
  mju_user_warning = recordWarning;
  std::vector<std::string> notes;
  return makePair(loadUrdfFile(urdf.string()),
                  models::loadMjcfText(urdf, models::simulationMjcfFromUrdf(urdf, notes)));
}

/// checks that every joint and the root exist on both sides
void expectSameStructure(const Pair& p) {
  ASSERT_GE(p.root_body, 1) << "MuJoCo has no body named " << p.model.links[0].name;
  ASSERT_GE(p.free_qpos, 0) << "MuJoCo model has no free joint";
  EXPECT_EQ(p.m->nv, p.model.nq() + 6) << "joint counts differ";
  for (int i = 0; i < p.model.nq(); ++i) {
    ASSERT_GE(p.qpos_adr[i], 0) << "MuJoCo has no joint " << p.model.jointName(i);
  }
  EXPECT_TRUE(g_mujoco_warnings.empty()) << g_mujoco_warnings.front();
}

/// CoM, CoM velocity and CoM Jacobian at `n` random states; returns the largest errors
struct MaxErrors {
  double com = 0, velocity = 0, jacobian = 0;
};
MaxErrors compareRandomStates(const Pair& p, int n, unsigned seed) {
  std::mt19937 rng(seed);
  const mjModel* m = p.m.get();
  test::MjDataPtr d(mj_makeData(m));
  KinematicsData data(p.model);
  std::vector<mjtNum> jacp(3 * m->nv);
  MaxErrors max;
  for (int trial = 0; trial < n; ++trial) {
    // random state: base pose and twist (W), joints inside their limits, joint rates
    const Eigen::Quaterniond quat = test::randomRotation(rng);
    const Eigen::Matrix3d W_R_B = quat.toRotationMatrix();
    const Eigen::Vector3d W_p_B = test::randomVector(3, 1.0, rng);
    CartesianVelocity base_velocity;
    base_velocity << test::randomVector(3, 1.0, rng), test::randomVector(3, 2.0, rng);
    const Eigen::VectorXd q = test::randomJointPositions(p.model, rng);
    const Eigen::VectorXd qdot = test::randomVector(p.model.nq(), 2.0, rng);

    // MuJoCo: free joint qpos (p, quat w x y z), qvel (v in W, ω in the body frame)
    mj_resetData(m, d.get());
    for (int a = 0; a < 3; ++a) d->qpos[p.free_qpos + a] = W_p_B[a];
    d->qpos[p.free_qpos + 3] = quat.w();
    d->qpos[p.free_qpos + 4] = quat.x();
    d->qpos[p.free_qpos + 5] = quat.y();
    d->qpos[p.free_qpos + 6] = quat.z();
    const Eigen::Vector3d B_w = W_R_B.transpose() * base_velocity.tail<3>();
    for (int a = 0; a < 3; ++a) {
      d->qvel[p.free_dof + a] = base_velocity[a];
      d->qvel[p.free_dof + 3 + a] = B_w[a];
    }
    for (int i = 0; i < p.model.nq(); ++i) {
      d->qpos[p.qpos_adr[i]] = q[i];
      d->qvel[p.dof_adr[i]] = qdot[i];
    }
    mj_kinematics(m, d.get());
    mj_comPos(m, d.get());
    mj_comVel(m, d.get());
    mj_subtreeVel(m, d.get());
    mj_jacSubtreeCom(m, d.get(), jacp.data(), p.root_body);

    // ours
    computeComState(p.model, data, test::pose(W_R_B, W_p_B), base_velocity, q, qdot);
    const Eigen::Map<const Eigen::Vector3d> mj_com(d->subtree_com + 3 * p.root_body);
    const Eigen::Map<const Eigen::Vector3d> mj_vel(d->subtree_linvel + 3 * p.root_body);
    max.com = std::max(max.com, (data.W_p_M - mj_com).norm());
    max.velocity = std::max(max.velocity, (data.W_v_M - mj_vel).norm());
    for (int i = 0; i < p.model.nq(); ++i) {
      const Eigen::Vector3d col(jacp[p.dof_adr[i]], jacp[m->nv + p.dof_adr[i]],
                                jacp[2 * m->nv + p.dof_adr[i]]);
      max.jacobian = std::max(max.jacobian, (data.J_M_q.col(i) - col).norm());
    }
  }
  return max;
}

/// CoM in the root frame with the root at the origin and q = 0, both ways
void expectReadmeFacts(const Pair& p, double mass, const Eigen::Vector3d& com) {
  KinematicsData data(p.model);
  const Eigen::Vector3d ours =
      centerOfMass(p.model, data, Eigen::Matrix4d::Identity(), Eigen::VectorXd::Zero(p.model.nq()));
  test::MjDataPtr d(mj_makeData(p.m.get()));
  mj_kinematics(p.m.get(), d.get());
  mj_comPos(p.m.get(), d.get());
  const Eigen::Map<const Eigen::Vector3d> theirs(d->subtree_com + 3 * p.root_body);
  // the README prints 6 decimals of kg and 9 of m: half a unit of the last digit
  EXPECT_NEAR(p.model.total_mass, mass, 5e-7);
  EXPECT_NEAR(p.m->body_subtreemass[p.root_body], mass, 5e-7);
  EXPECT_LT((ours - com).cwiseAbs().maxCoeff(), 5e-10) << ours.transpose();
  EXPECT_LT((theirs - com).cwiseAbs().maxCoeff(), 5e-10) << theirs.transpose();
}

void runThirdParty(const fs::path& urdf, double mass, const Eigen::Vector3d& com) {
  if (!fs::exists(urdf)) GTEST_SKIP() << urdf << " is absent (a plain clone has no ../shared)";
  const Pair p = loadUrdfPair(urdf);
  expectSameStructure(p);
  // MuJoCo and we sum the same masses: equal to rounding
  EXPECT_NEAR(p.model.total_mass, p.m->body_subtreemass[p.root_body], 1e-12);
  expectReadmeFacts(p, mass, com);
  const MaxErrors e = compareRandomStates(p, 200, 17);
  std::printf("[ %s ] 200 random states: max |Δc| = %.2e m, |Δċ| = %.2e m/s, |ΔJ| = %.2e m\n",
              p.model.name.c_str(), e.com, e.velocity, e.jacobian);
  // the bar (1e-9 m); both sides are double and differ only in summation order
  // (observed ~1e-16): the simulation model keeps every number of MuJoCo's import
  EXPECT_LT(e.com, 1e-9);
  EXPECT_LT(e.velocity, 1e-9);
  EXPECT_LT(e.jacobian, 1e-9);
}

TEST(MujocoAgreement, UnitreeG1Urdf) {
  runThirdParty(kThirdParty / "unitree_g1/g1_29dof_rev_1_0.urdf", 33.341142,
                {0.020332084, 0.000082261, -0.088665939});
}

TEST(MujocoAgreement, Jvrc1Urdf) {
  runThirdParty(kShipped / "jvrc1/jvrc1.urdf", 62.4, {0.006554487, 0.0, 0.027365385});
}

TEST(MujocoAgreement, UnitreeG1UrdfAgainstItsMjcf) {
  // the robot's own MJCF (not an import of the URDF): the two descriptions must agree closely;
  // unitree's converter rounds numbers and merges fixed links, so the bar is looser
  const fs::path urdf = kThirdParty / "unitree_g1/g1_29dof_rev_1_0.urdf";
  const fs::path mjcf = kThirdParty / "unitree_g1/g1_29dof_rev_1_0.xml";
  if (!fs::exists(urdf) || !fs::exists(mjcf)) GTEST_SKIP() << "G1 files absent";
  g_mujoco_warnings.clear();
  mju_user_warning = recordWarning;
  std::vector<std::string> notes;
  const Pair p = makePair(loadUrdfFile(urdf.string()), models::loadMjcfCompatible(mjcf, notes));
  expectSameStructure(p);
  const double dm = p.model.total_mass - p.m->body_subtreemass[p.root_body];
  const MaxErrors e = compareRandomStates(p, 100, 23);
  std::printf("[ G1 URDF vs G1 MJCF ] mass %.6f vs %.6f kg; max |Δc| = %.2e m, |Δċ| = %.2e m/s\n",
              p.model.total_mass, p.m->body_subtreemass[p.root_body], e.com, e.velocity);
  // observed: equal masses, |Δc| ≈ 1e-6 m (6-digit quaternions in the MJCF over ~0.5 m levers);
  // 10× margins: a dropped link or a wrong frame would be ≥ 1e-3
  EXPECT_LT(std::abs(dm), 1e-6);
  EXPECT_LT(e.com, 1e-5);
  EXPECT_LT(e.velocity, 1e-4);
}

#if defined(OWCOMM_HUMANOID_MJCF) && defined(OWCOMM_HUMANOID_URDF)
TEST(MujocoAgreement, ProjectHumanoid) {
  if (!fs::exists(OWCOMM_HUMANOID_MJCF) || !fs::exists(OWCOMM_HUMANOID_URDF)) {
    GTEST_SKIP() << "project humanoid not built: " << OWCOMM_HUMANOID_MJCF << ", "
                 << OWCOMM_HUMANOID_URDF;
  }
  g_mujoco_warnings.clear();
  mju_user_warning = recordWarning;
  char error[1000] = "";
  models::MjModelPtr m(mj_loadXML(OWCOMM_HUMANOID_MJCF, nullptr, error, sizeof(error)));
  ASSERT_TRUE(m) << error;
  const Pair p = makePair(loadUrdfFile(OWCOMM_HUMANOID_URDF), std::move(m));
  expectSameStructure(p);
  EXPECT_NEAR(p.model.total_mass, p.m->body_subtreemass[p.root_body], 1e-9);
  const MaxErrors e = compareRandomStates(p, 200, 31);
  std::printf("[ project humanoid ] max |Δc| = %.2e m, |Δċ| = %.2e m/s, |ΔJ| = %.2e m\n", e.com,
              e.velocity, e.jacobian);
  // the bar for our own MJCF/URDF pair (generated from one source)
  EXPECT_LT(e.com, 1e-9);
  EXPECT_LT(e.velocity, 1e-9);
  EXPECT_LT(e.jacobian, 1e-9);
}
#else
TEST(MujocoAgreement, ProjectHumanoid) {
  GTEST_SKIP() << "OWCOMM_HUMANOID_MJCF/URDF not defined at configure time (models/ not built)";
}
#endif

}  // namespace
}  // namespace ow

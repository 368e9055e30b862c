// Leg IK (leg_ik.hpp): the closed form reaches reachable foot poses, checked by its own forward
// kinematics and independently by MuJoCo's on the project humanoid; the swing trajectory starts
// and ends at the planned poses with zero velocity and reaches its apex height mid-swing.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <random>

#include "ow/models/mjcf_compat.hpp"
#include "ow/sim/harness.hpp"
#include "ow/sim/leg_ik.hpp"

namespace ow::sim {
namespace {

// the project humanoid's left leg (models/owcomm_humanoid.xml)
LegGeometry leftLeg() {
  LegGeometry leg;
  leg.P_p_hip = Eigen::Vector3d(0.0, 0.1, -0.08);
  leg.thigh = 0.38;
  leg.shank = 0.38;
  return leg;
}

// random angles inside the model's joint ranges, knee bent at least 0.2 rad (away from the
// stretched singularity, where the IK is exact only in position)
LegAngles randomAngles(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  LegAngles q;
  q << 0.5 * u(rng), 0.3 * u(rng), -0.5 + 0.5 * u(rng), 1.0 + 0.7 * u(rng), -0.4 + 0.4 * u(rng),
      0.3 * u(rng);
  return q;
}

TEST(LegIk, ReachesEveryReachablePoseOfItsForwardKinematics) {
  const LegGeometry leg = leftLeg();
  std::mt19937 rng(7);
  for (int i = 0; i < 1000; ++i) {
    const LegAngles q = randomAngles(rng);
    Eigen::Vector3d p;
    Eigen::Matrix3d R;
    legForwardKinematics(leg, q, p, R);
    LegAngles solved;
    ASSERT_TRUE(legInverseKinematics(leg, p, R, solved));
    // the same angles (the knee-forward branch is unique within these ranges); 1e-9 rad is
    // rounding through acos/atan2 of O(1) values, far below any encoder's resolution
    EXPECT_LT((solved - q).cwiseAbs().maxCoeff(), 1e-9) << "sample " << i;
  }
}

TEST(LegIk, MatchesMujocoForwardKinematicsOfTheHumanoid) {
  char error[512] = "";
  mjModel* m = mj_loadXML(OWCOMM_HUMANOID_MJCF, nullptr, error, sizeof(error));
  ASSERT_NE(m, nullptr) << error;
  mjData* d = mj_makeData(m);
  const int pelvis = mj_name2id(m, mjOBJ_BODY, "pelvis");
  const int foot = mj_name2id(m, mjOBJ_BODY, "l_foot");
  const int first = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "l_hip_yaw")];
  std::mt19937 rng(11);
  for (int i = 0; i < 100; ++i) {
    // MuJoCo places the foot for random angles (pelvis at the origin, identity orientation)
    const LegAngles q = randomAngles(rng);
    mju_zero(d->qpos, m->nq);
    d->qpos[3] = 1.0;
    for (int j = 0; j < 6; ++j) d->qpos[first + j] = q[j];
    mj_kinematics(m, d);
    const Eigen::Vector3d p = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * foot) -
                              Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * pelvis);
    const Eigen::Matrix3d R =
        Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * foot);
    // the IK reaches that pose: MuJoCo's foot at the solved angles is the target to 1e-9 m
    LegAngles solved;
    ASSERT_TRUE(legInverseKinematics(leftLeg(), p, R, solved));
    for (int j = 0; j < 6; ++j) d->qpos[first + j] = solved[j];
    mj_kinematics(m, d);
    const Eigen::Vector3d reached = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * foot);
    const Eigen::Matrix3d R_reached =
        Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * foot);
    EXPECT_LT((reached - p).norm(), 1e-9) << "sample " << i;
    EXPECT_LT((R_reached - R).cwiseAbs().maxCoeff(), 1e-9) << "sample " << i;
  }
  mj_deleteData(d);
  mj_deleteModel(m);
}

/// MuJoCo's foot body pose relative to the pelvis (at the origin, identity orientation) for the
/// leg angles q of the six joints from `first` (their qpos addresses, in order).
void mujocoFoot(const mjModel* m, mjData* d, const std::array<int, 6>& qpos, int foot,
                const LegAngles& q, Eigen::Vector3d& p, Eigen::Matrix3d& R) {
  mju_zero(d->qpos, m->nq);
  d->qpos[3] = 1.0;
  for (std::size_t j = 0; j < 6; ++j) d->qpos[qpos[j]] = q[static_cast<Eigen::Index>(j)];
  mj_kinematics(m, d);
  p = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * foot);
  R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * foot);
}

// The chain read from the humanoid's model is the closed form's geometry: the same forward
// kinematics (to rounding), and its numerical IK lands where the closed form does.
TEST(LegChain, HumanoidChainAgreesWithTheClosedForm) {
  char error[512] = "";
  mjModel* m = mj_loadXML(OWCOMM_HUMANOID_MJCF, nullptr, error, sizeof(error));
  ASSERT_NE(m, nullptr) << error;
  const LegChain chain = legChain(m, mj_name2id(m, mjOBJ_BODY, "pelvis"),
                                  mj_name2id(m, mjOBJ_BODY, "l_foot"), "humanoid");
  std::mt19937 rng(5);
  for (int i = 0; i < 200; ++i) {
    const LegAngles q = randomAngles(rng);
    Eigen::Vector3d p_closed, p_chain;
    Eigen::Matrix3d R_closed, R_chain;
    legForwardKinematics(leftLeg(), q, p_closed, R_closed);
    legForwardKinematics(chain, q, p_chain, R_chain);
    EXPECT_LT((p_chain - p_closed).norm(), 1e-12) << i;
    EXPECT_LT((R_chain - R_closed).cwiseAbs().maxCoeff(), 1e-12) << i;
    // numerical IK from 0.1 rad off
    LegAngles solved = q + 0.1 * LegAngles::Ones();
    ASSERT_TRUE(legInverseKinematics(chain, p_closed, R_closed, solved)) << i;
    EXPECT_LT((solved - q).cwiseAbs().maxCoeff(), 1e-7) << i;
  }
  mj_deleteModel(m);
}

// The G1's legs (hip pitch-roll-yaw with offsets between the axes, tilted link frames): the
// chain's forward kinematics is MuJoCo's, and its IK, started 0.15 rad off, puts MuJoCo's foot on
// the target pose.
TEST(LegChain, MatchesMujocoOnTheG1AndItsIkReachesThePose) {
  // MuJoCo 2.2 reads the G1's MJCF through the project's compatibility edits (as the harness)
  std::vector<std::string> notes;
  const ow::models::MjModelPtr model = ow::models::loadMjcfCompatible(
      OWCOMM_SOURCE_DIR "/models/third_party/unitree_g1/g1_29dof_rev_1_0.xml", notes);
  const mjModel* m = model.get();
  mjData* d = mj_makeData(m);
  const int foot = mj_name2id(m, mjOBJ_BODY, "left_ankle_roll_link");
  const LegChain chain = legChain(m, mj_name2id(m, mjOBJ_BODY, "pelvis"), foot, "g1");
  std::array<int, 6> qpos{};
  const char* names[6] = {"left_hip_pitch_joint",   "left_hip_roll_joint",
                          "left_hip_yaw_joint",     "left_knee_joint",
                          "left_ankle_pitch_joint", "left_ankle_roll_joint"};
  for (std::size_t j = 0; j < 6; ++j) {
    qpos[j] = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, names[j])];
  }
  // at zero angles the sole is the identity (the neutral orientation taken out)
  Eigen::Vector3d p;
  Eigen::Matrix3d R, R_chain;
  legForwardKinematics(chain, LegAngles::Zero(), p, R_chain);
  EXPECT_LT((R_chain - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-12);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    // a walking leg: hip pitch back, knee bent, the rest within a few tenths
    LegAngles q;
    q << -0.4 + 0.3 * u(rng), 0.2 * u(rng), 0.3 * u(rng), 0.8 + 0.5 * u(rng), -0.4 + 0.3 * u(rng),
        0.2 * u(rng);
    mujocoFoot(m, d, qpos, foot, q, p, R);
    Eigen::Vector3d p_chain;
    legForwardKinematics(chain, q, p_chain, R_chain);
    EXPECT_LT((p_chain - p).norm(), 1e-12) << i;
    EXPECT_LT((R_chain * chain.foot_neutral - R).cwiseAbs().maxCoeff(), 1e-12) << i;
    LegAngles solved = q + 0.15 * LegAngles::Ones();
    ASSERT_TRUE(legInverseKinematics(chain, p, R * chain.foot_neutral.transpose(), solved)) << i;
    Eigen::Vector3d reached;
    Eigen::Matrix3d R_reached;
    mujocoFoot(m, d, qpos, foot, solved, reached, R_reached);
    EXPECT_LT((reached - p).norm(), 1e-9) << i;
    EXPECT_LT((R_reached - R).cwiseAbs().maxCoeff(), 1e-9) << i;
  }
  mj_deleteData(d);
}

TEST(LegIk, ReportsAnUnreachableAnkle) {
  LegAngles q;
  EXPECT_FALSE(legInverseKinematics(leftLeg(), Eigen::Vector3d(0.0, 0.1, -0.9),
                                    Eigen::Matrix3d::Identity(), q));
  // the nearest pose: the leg stretched straight down
  EXPECT_NEAR(q[3], 0.0, 1e-3);
}

TEST(SwingFoot, StartsAndEndsAtThePlannedPosesWithZeroVelocity) {
  const Eigen::Vector3d lift(0.0, 0.1, 0.0), land(0.3, 0.12, 0.0);
  const double h = 0.045, ds = 1e-6;
  const auto at = [&](double s) { return swingFoot(lift, 0.0, land, 0.4, h, s); };
  EXPECT_LT((at(0.0).position - lift).norm(), 1e-15);
  EXPECT_LT((at(1.0).position - land).norm(), 1e-15);
  EXPECT_EQ(at(0.0).yaw, 0.0);
  EXPECT_NEAR(at(1.0).yaw, 0.4, 1e-15);
  // one-sided differences at the ends: the velocity is O(s²), so ~1e-12 m per 1e-6 of s
  EXPECT_LT((at(ds).position - at(0.0).position).norm() / ds, 1e-9);
  EXPECT_LT((at(1.0).position - at(1.0 - ds).position).norm() / ds, 1e-9);
  EXPECT_LT(std::abs(at(ds).yaw - at(0.0).yaw) / ds, 1e-9);
  // apex mid-swing, halfway along
  EXPECT_NEAR(at(0.5).position.z(), h, 1e-15);
  EXPECT_NEAR(at(0.5).position.x(), 0.15, 1e-15);
  // clamped outside [0, 1]
  EXPECT_EQ(at(-1.0).position, at(0.0).position);
  EXPECT_EQ(at(2.0).position, at(1.0).position);
}

}  // namespace
}  // namespace ow::sim

// The converter's URDF read by the robot-side kinematics (ow::loadUrdfString) against MuJoCo on
// the MJCF itself: whole-body CoM (subtree_com of the root) and every body's world pose, at random
// joint angles and free-joint poses. Models: a hand-written one with hinges off the body origin,
// several hinges per rotated body and nonzero references; MuJoCo's sample humanoid.xml; the
// third-party Unitree G1 (MuJoCo 2.3 MJCF, loaded through the compatible copy).
#include <Eigen/Core>
#include <array>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model_test_util.hpp"
#include "ow/estimator/kinematics/kinematics.hpp"
#include "ow/models/mjcf_compat.hpp"
#include "ow/models/mjcf_to_urdf.hpp"

namespace ow::models::test {
namespace {

namespace fs = std::filesystem;

/// Hinges off the body origin: two per rotated body at different anchors (thigh), one off-origin
/// hinge with a reference (shin), an off-origin hinge followed by one at the origin (foot, no
/// extra link), a single hinge with a reference at the origin (arm); sites on moving bodies.
constexpr const char* kOffsetHinges = R"(
<mujoco model="offset_hinges">
  <compiler angle="radian" inertiafromgeom="false"/>
  <worldbody>
    <body name="base" pos="0 0 1">
      <freejoint name="root"/>
      <inertial pos="0.01 -0.02 0.03" mass="5" fullinertia="0.2 0.3 0.25 0.01 -0.02 0.015"/>
      <body name="thigh" pos="0.1 -0.08 -0.12" quat="0.8 0.3 -0.2 0.1">
        <joint name="t1" axis="0 0 1" pos="0.02 0.03 0.05" limited="true" range="-1 1"/>
        <joint name="t2" axis="1 0.5 0" pos="-0.04 0.01 0.09" limited="true" range="-1.5 0.7"/>
        <inertial pos="0.03 0 -0.15" quat="0.7 0.2 0.1 0.3" mass="2" diaginertia="0.03 0.02 0.015"/>
        <site name="thigh_site" pos="0 0.02 -0.3" quat="0 1 0 0"/>
        <body name="shin" pos="0 0.01 -0.35" euler="0.2 -0.1 0.4">
          <joint name="s1" axis="0 1 0.2" pos="0.01 -0.02 0.04" ref="0.3" limited="true"
                 range="-2 0.5"/>
          <inertial pos="0 0.01 -0.12" mass="1.5" diaginertia="0.02 0.02 0.004"/>
          <body name="foot" pos="0.02 0 -0.3" quat="0.9 0 0.1 -0.2">
            <joint name="f1" axis="0 1 0" pos="0.01 0 0.03"/>
            <joint name="f2" axis="1 0 0.3"/>
            <inertial pos="0.04 0 -0.02" mass="0.8" diaginertia="0.003 0.004 0.002"/>
            <site name="sole" pos="0.03 0 -0.05"/>
          </body>
        </body>
      </body>
      <body name="arm" pos="0 0.2 0.3" euler="-0.3 0.5 0.2">
        <joint name="a1" axis="0.3 -1 0.2" ref="-0.4" limited="true" range="-1.2 0.9"/>
        <inertial pos="0 0.1 -0.1" mass="0.9" diaginertia="0.004 0.003 0.002"/>
      </body>
    </body>
  </worldbody>
</mujoco>)";

/// Largest differences between the robot side and MuJoCo over the sampled configurations.
struct Agreement {
  double com = 0.0;       ///< whole-body CoM (m)
  double position = 0.0;  ///< body frame origins (m)
  double rotation = 0.0;  ///< body frame rotation matrix entries
};

/// The robot side's view of MuJoCo's model: coordinate and link maps by name.
struct RobotSide {
  RobotModel model;
  int root_body = -1;
  int free_qpos = -1;
  std::vector<int> qpos_adr;  ///< MuJoCo qpos address of q[i]
  std::vector<int> link_of;   ///< link index of each MuJoCo body of the robot, -1 otherwise
  std::vector<int> hinges;    ///< MuJoCo hinge joints
};

void makeRobotSide(const mjModel& m, const std::string& name, RobotSide& r) {
  r.model = loadUrdfString(mjcfToUrdf(m), name);
  r.root_body = mj_name2id(&m, mjOBJ_BODY, r.model.links[0].name.c_str());
  ASSERT_GE(r.root_body, 1) << "no MuJoCo body for the root link " << r.model.links[0].name;
  r.free_qpos = m.jnt_qposadr[m.body_jntadr[r.root_body]];
  for (int i = 0; i < r.model.nq(); ++i) {
    const int j = mj_name2id(&m, mjOBJ_JOINT, r.model.jointName(i).c_str());
    ASSERT_GE(j, 0) << "no MuJoCo joint " << r.model.jointName(i);
    r.qpos_adr.push_back(m.jnt_qposadr[j]);
  }
  for (int j = 0; j < m.njnt; ++j) {
    if (m.jnt_type[j] == mjJNT_HINGE) r.hinges.push_back(j);
  }
  ASSERT_EQ(static_cast<int>(r.hinges.size()), r.model.nq()) << "one URDF joint per hinge";
  r.link_of.assign(m.nbody, -1);
  for (int b = 1; b < m.nbody; ++b) {
    int top = b;
    while (m.body_parentid[top] != 0) top = m.body_parentid[top];
    if (top != r.root_body) continue;
    r.link_of[b] = r.model.linkIndex(mj_id2name(&m, mjOBJ_BODY, b));
    ASSERT_GE(r.link_of[b], 0) << "no URDF link for body " << mj_id2name(&m, mjOBJ_BODY, b);
  }
}

/// Draws a random free-joint pose and hinge angles into d.qpos and the matching q.
void drawConfiguration(const mjModel& m, const RobotSide& r, std::mt19937& rng, mjData& d,
                       Eigen::VectorXd& q) {
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  mjtNum* base = d.qpos + r.free_qpos;
  base[0] = uniform(rng);
  base[1] = uniform(rng);
  base[2] = 1.0 + uniform(rng);
  for (int i = 3; i < 7; ++i) base[i] = normal(rng);
  mju_normalize4(base + 3);
  for (int j : r.hinges) d.qpos[m.jnt_qposadr[j]] = drawHinge(m, j, rng);
  for (int i = 0; i < r.model.nq(); ++i) q[i] = d.qpos[r.qpos_adr[i]];
}

Eigen::Matrix3d rotationOf(const mjtNum* row_major) {
  Eigen::Matrix3d R;
  for (int i = 0; i < 9; ++i) R(i / 3, i % 3) = row_major[i];
  return R;
}

/// Converts m, loads the URDF on the robot side and compares it with mj_kinematics/mj_comPos at
/// `samples` random configurations; `out` gets the largest errors.
void compareWithRobotSide(const mjModel& m, const std::string& name, int samples, unsigned seed,
                          Agreement& out) {
  RobotSide r;
  ASSERT_NO_FATAL_FAILURE(makeRobotSide(m, name, r));
  KinematicsData kin(r.model);
  DataPtr d(mj_makeData(&m));
  Eigen::VectorXd q(r.model.nq());
  std::mt19937 rng(seed);
  for (int s = 0; s < samples; ++s) {
    drawConfiguration(m, r, rng, *d, q);
    mj_kinematics(&m, d.get());
    mj_comPos(&m, d.get());
    const mjtNum* base = d->qpos + r.free_qpos;
    mjtNum base_rotation[9];
    mju_quat2Mat(base_rotation, base + 3);
    const HomogeneousTransformation W_T_B =
        makeTransform(rotationOf(base_rotation), Eigen::Vector3d(base[0], base[1], base[2]));
    const Eigen::Vector3d com = centerOfMass(r.model, kin, W_T_B, q);
    const Eigen::Vector3d mujoco_com(d->subtree_com + 3 * r.root_body);
    out.com = std::max(out.com, (com - mujoco_com).cwiseAbs().maxCoeff());
    for (int b = 1; b < m.nbody; ++b) {
      const int link = r.link_of[b];
      if (link < 0) continue;
      const Eigen::Vector3d xpos(d->xpos + 3 * b);
      out.position = std::max(out.position, (kin.W_p_L[link] - xpos).cwiseAbs().maxCoeff());
      out.rotation = std::max(
          out.rotation, (kin.W_R_L[link] - rotationOf(d->xmat + 9 * b)).cwiseAbs().maxCoeff());
    }
  }
}

/// Runs compareWithRobotSide and expects every error within `tolerance`; records the errors.
void expectRobotSideAgrees(const mjModel& m, const std::string& name, int samples,
                           double tolerance) {
  Agreement a;
  ASSERT_NO_FATAL_FAILURE(compareWithRobotSide(m, name, samples, 11u, a));
  EXPECT_LE(a.com, tolerance) << name << ": whole-body CoM";
  EXPECT_LE(a.position, tolerance) << name << ": body positions";
  EXPECT_LE(a.rotation, tolerance) << name << ": body orientations";
  std::array<char, 96> text{};
  std::snprintf(text.data(), text.size(), "com %.3g m, position %.3g m, rotation %.3g", a.com,
                a.position, a.rotation);
  ::testing::Test::RecordProperty("worst_errors", text.data());
  std::printf("%s over %d configurations: %s\n", name.c_str(), samples, text.data());
}

TEST(ConvertedKinematics, OffsetHingesAndReferencesAgreeWithMujoco) {
  ModelPtr m = ow::test::loadXmlString(kOffsetHinges);
  ASSERT_TRUE(m);
  expectRobotSideAgrees(*m, "offset_hinges", 50, 1e-9);
}

TEST(ConvertedKinematics, OffsetHingesRoundTripThroughMujocosUrdfImporter) {
  ModelPtr m = ow::test::loadXmlString(kOffsetHinges);
  ASSERT_TRUE(m);
  const std::string urdf = mjcfToUrdf(*m);
  const auto path = writeTemp("offset_hinges.urdf", withFloatingBase(urdf, "base", true));
  Loaded loaded = loadXml(path);
  ASSERT_TRUE(loaded.model) << loaded.message << "\n" << urdf;
  // the importer's joints have no reference: its qpos is the URDF angle, as MuJoCo's qpos is
  expectSameKinematics(*m, *loaded.model, "base", 50, 5u, 1e-9);
}

TEST(ConvertedKinematics, OffsetHingesGetAnchorLinksAndAFixedJointBack) {
  ModelPtr m = ow::test::loadXmlString(kOffsetHinges);
  ASSERT_TRUE(m);
  const std::string urdf = mjcfToUrdf(*m);
  // thigh: both hinges off the origin -> two anchor links and a fixed joint back to the body
  EXPECT_NE(urdf.find("<link name=\"thigh__t1\"/>"), std::string::npos) << urdf;
  EXPECT_NE(urdf.find("<link name=\"thigh__t2\"/>"), std::string::npos);
  EXPECT_NE(urdf.find("name=\"thigh_fixed\" type=\"fixed\""), std::string::npos);
  // foot: the last hinge is on the origin and drives the body link itself
  EXPECT_NE(urdf.find("<link name=\"foot__f1\"/>"), std::string::npos);
  EXPECT_EQ(urdf.find("foot__f2"), std::string::npos);
  EXPECT_EQ(urdf.find("foot_fixed"), std::string::npos);
  // arm: a reference alone adds no link
  EXPECT_EQ(urdf.find("arm__a1"), std::string::npos);
  EXPECT_EQ(urdf.find("arm_fixed"), std::string::npos);
}

/// MuJoCo's sample humanoid (Debian: libmujoco-samples): hinges off the body origin everywhere.
TEST(ConvertedKinematics, MujocoSampleHumanoidAgreesWithMujoco) {
  const std::string path = OWCOMM_MUJOCO_SAMPLE_HUMANOID;
  if (path.empty() || !fs::exists(path)) {
    GTEST_SKIP() << "MuJoCo's sample humanoid.xml not found at configure time; it comes with "
                    "the Debian package libmujoco-samples (scripts/install-deps.sh), then "
                    "re-run cmake";
  }
  std::vector<std::string> notes;
  MjModelPtr m = loadMjcfCompatible(path, notes);
  EXPECT_TRUE(notes.empty()) << notes.front();
  expectRobotSideAgrees(*m, "humanoid.xml", 50, 1e-9);
}

/// Unitree G1 (MuJoCo 2.3 attributes, meshes not shipped): through the compatible copy.
TEST(ConvertedKinematics, UnitreeG1AgreesWithMujoco) {
  const fs::path path =
      fs::path(OWCOMM_SHARED_DIR) / "models/third_party/unitree_g1/g1_29dof_rev_1_0.xml";
  if (!fs::exists(path)) GTEST_SKIP() << path << " is absent";
  std::vector<std::string> notes;
  MjModelPtr m = loadMjcfCompatible(path, notes);
  EXPECT_FALSE(notes.empty()) << "MuJoCo 2.2 loaded the G1 MJCF as is";
  EXPECT_NEAR(mj_getTotalmass(m.get()), 33.341142, 1e-6);
  expectRobotSideAgrees(*m, "g1_29dof_rev_1_0", 50, 1e-9);
}

}  // namespace
}  // namespace ow::models::test

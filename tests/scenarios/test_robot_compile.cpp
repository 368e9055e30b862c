// compileRobot (ow/scenarios/robot_description.hpp) on JVRC-1, a robot described by a URDF alone:
// the posture becomes a keyframe with the soles on the floor, the box soles and the IMU site go
// where the description says.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "ow/scenarios/robot_description.hpp"

namespace ow::scenarios {
namespace {

namespace fs = std::filesystem;

TEST(RobotCompile, Jvrc1PostureIsAKeyframeStandingOnBothSoles) {
  const CompiledRobot c =
      compileRobot(loadRobotDescriptionFile(fs::path(OWCOMM_SOURCE_DIR) / "robots/jvrc1.yaml"));
  const mjModel& m = *c.model;
  ASSERT_EQ(c.file.spec.keyframe, ow::sim::kPostureKeyframe);
  const int key = mj_name2id(&m, mjOBJ_KEY, ow::sim::kPostureKeyframe);
  ASSERT_GE(key, 0);
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(&m), mj_deleteData);
  mj_resetDataKeyframe(&m, d.get(), key);
  mj_kinematics(&m, d.get());
  // the posture's angles, e.g. the knees
  for (const auto& [joint, angle] : c.file.spec.posture) {
    const int j = mj_name2id(&m, mjOBJ_JOINT, joint.c_str());
    ASSERT_GE(j, 0) << joint;
    EXPECT_DOUBLE_EQ(d->qpos[m.jnt_qposadr[j]], angle) << joint;
  }
  // the soles on the floor (z = 0), settled into MuJoCo's soft contact by its weight (0.59 mm
  // measured; 2 mm would be a sole sinking), both level (hip + knee + ankle pitch = 0 keeps the
  // feet flat; the settling may tilt them by 1e-5 m at most, measured < 1e-9)
  double bottom[2];
  for (int i = 0; i < 2; ++i) {
    const int g =
        mj_name2id(&m, mjOBJ_GEOM, c.file.spec.feet[static_cast<std::size_t>(i)].sole_geom.c_str());
    ASSERT_GE(g, 0);
    EXPECT_EQ(m.geom_type[g], mjGEOM_BOX);
    EXPECT_NEAR(m.geom_size[3 * g], 0.11, 1e-12);
    bottom[i] = soleBottom(m, d.get(), g);
  }
  EXPECT_LT(std::min(bottom[0], bottom[1]), 0.0);
  EXPECT_GT(std::min(bottom[0], bottom[1]), -0.002);
  EXPECT_NEAR(bottom[0], bottom[1], 1e-5);
  std::printf("sole bottoms %.3e %.3e m\n", bottom[0], bottom[1]);
  // the IMU site on the base, at its origin
  const int site = mj_name2id(&m, mjOBJ_SITE, "gyrometer");
  ASSERT_GE(site, 0);
  EXPECT_EQ(m.site_bodyid[site], mj_name2id(&m, mjOBJ_BODY, "base_link"));
  EXPECT_EQ(m.site_pos[3 * site] * m.site_pos[3 * site] +
                m.site_pos[3 * site + 2] * m.site_pos[3 * site + 2],
            0.0);
}

// A posture whose CoM is not over its soles would tip over while settling: it is left as placed,
// the lower sole's corner on the floor, and the note says why.
TEST(RobotCompile, APostureThatTipsOverIsLeftAsPlacedAndSaysSo) {
  std::ifstream in(fs::path(OWCOMM_SOURCE_DIR) / "robots/jvrc1.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const std::string lean = "  R_HIP_P: -0.2";
  yaml.replace(yaml.find(lean), lean.size(), "  R_HIP_P: -1.2\n  WAIST_P: 0.9");
  const std::string urdf = "../models/third_party/jvrc1/jvrc1.urdf";
  for (std::size_t at; (at = yaml.find(urdf)) != std::string::npos;) {
    yaml.replace(at, urdf.size(),
                 (fs::path(OWCOMM_SOURCE_DIR) / "models/third_party/jvrc1/jvrc1.urdf").string());
  }
  const fs::path file = fs::temp_directory_path() / "owcomm-robot-compile-tip.yaml";
  std::ofstream(file) << yaml;
  const CompiledRobot c = compileRobot(loadRobotDescriptionFile(file));
  fs::remove(file);
  bool said = false;
  for (const std::string& n : c.notes)
    said |= n.find("left as placed: settling tipped it") != std::string::npos;
  EXPECT_TRUE(said);
  const mjModel& m = *c.model;
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(&m), mj_deleteData);
  mj_resetDataKeyframe(&m, d.get(), mj_name2id(&m, mjOBJ_KEY, ow::sim::kPostureKeyframe));
  mj_kinematics(&m, d.get());
  double lowest = INFINITY;
  for (const auto& f : c.file.spec.feet) {
    lowest =
        std::min(lowest, soleBottom(m, d.get(), mj_name2id(&m, mjOBJ_GEOM, f.sole_geom.c_str())));
  }
  EXPECT_NEAR(lowest, 0.0, 1e-8);  // as placed, to the keyframe's 9 digits
}

// The links' inertia boxes collide with each other: the pairs touching in the posture are
// excluded (none left touching there), but an arm swung into the body meets it.
TEST(RobotCompile, Jvrc1LimbsCollideExceptWhereTheyTouchStanding) {
  const CompiledRobot c =
      compileRobot(loadRobotDescriptionFile(fs::path(OWCOMM_SOURCE_DIR) / "robots/jvrc1.yaml"));
  const mjModel& m = *c.model;
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(&m), mj_deleteData);
  const auto selfContacts = [&] {
    mj_forward(&m, d.get());
    int n = 0;
    for (int k = 0; k < d->ncon; ++k) {
      n += m.geom_bodyid[d->contact[k].geom1] != 0 && m.geom_bodyid[d->contact[k].geom2] != 0;
    }
    return n;
  };
  mj_resetDataKeyframe(&m, d.get(), mj_name2id(&m, mjOBJ_KEY, ow::sim::kPostureKeyframe));
  EXPECT_EQ(selfContacts(), 0);
  // the right arm rolled in across the body, to its joint limit
  const int roll = mj_name2id(&m, mjOBJ_JOINT, "R_SHOULDER_R");
  ASSERT_GE(roll, 0);
  const int at = m.jnt_qposadr[roll];
  d->qpos[at] = std::abs(m.jnt_range[2 * roll]) > std::abs(m.jnt_range[2 * roll + 1])
                    ? m.jnt_range[2 * roll]
                    : m.jnt_range[2 * roll + 1];
  EXPECT_GT(selfContacts(), 0) << "R_SHOULDER_R = " << d->qpos[at];
  bool excluded = false;
  for (const auto& e : c.edits) excluded |= e.kind == ow::models::MjcfEdit::Kind::kAddContact;
  EXPECT_TRUE(excluded);
}

}  // namespace
}  // namespace ow::scenarios

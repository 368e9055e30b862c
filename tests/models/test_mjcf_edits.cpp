// editedMjcf / loadMjcfText: what a robot description adds to a model (ow/models/mjcf_compat.hpp),
// each edit kind checked on the compiled result, an edit of a missing body named.
#include <gtest/gtest.h>

#include <string>

#include "ow/models/mjcf_compat.hpp"

namespace ow::models {
namespace {

constexpr const char* kFoot = R"(
<mujoco model="foot">
  <compiler autolimits="true"/>
  <worldbody>
    <geom name="floor" type="plane" size="1 1 0.1"/>
    <body name="base" pos="0 0 0.5">
      <freejoint/>
      <inertial pos="0 0 0" mass="2" diaginertia="0.1 0.1 0.1"/>
      <body name="foot" pos="0 0 -0.4">
        <joint name="ankle" axis="0 1 0" range="-1 1" armature="0.3"/>
        <joint name="toe" axis="1 0 0" range="-1 1"/>
        <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
        <geom name="ball" type="sphere" size="0.02" pos="0.1 0 -0.05"/>
      </body>
    </body>
  </worldbody>
</mujoco>)";

TEST(MjcfEdits, EachEditKindReachesTheCompiledModel) {
  using Kind = MjcfEdit::Kind;
  const std::vector<MjcfEdit> edits = {
      {Kind::kNoBodyCollisions, "foot", "", 0.0},
      {Kind::kAddToBody, "foot",
       "<geom name=\"sole\" type=\"box\" density=\"0\" size=\"0.1 0.05 0.005\"/>", 0.0},
      {Kind::kAddToBody, "foot", "<site name=\"ft\"/>", 0.0},
      {Kind::kAddSensor, "", "<force name=\"f\" site=\"ft\"/>", 0.0},
      {Kind::kJointArmature, "", "", 0.05},
      {Kind::kAddKeyframe, "", "<key name=\"k\" qpos=\"0 0 0.3 1 0 0 0 0.25 -0.5\"/>", 0.0},
  };
  const MjModelPtr m = loadMjcfText("foot.xml", editedMjcf("foot.xml", kFoot, edits));
  const int ball = mj_name2id(m.get(), mjOBJ_GEOM, "ball");
  const int sole = mj_name2id(m.get(), mjOBJ_GEOM, "sole");
  ASSERT_GE(ball, 0);
  ASSERT_GE(sole, 0);
  EXPECT_EQ(m->geom_contype[ball], 0);  // switched off before the sole was added
  EXPECT_EQ(m->geom_conaffinity[ball], 0);
  EXPECT_EQ(m->geom_contype[sole], 1);
  EXPECT_EQ(m->geom_bodyid[sole], mj_name2id(m.get(), mjOBJ_BODY, "foot"));
  EXPECT_DOUBLE_EQ(m->body_mass[m->geom_bodyid[sole]], 1.0);  // the sole adds no mass
  const int f = mj_name2id(m.get(), mjOBJ_SENSOR, "f");
  ASSERT_GE(f, 0);
  EXPECT_EQ(m->sensor_type[f], mjSENS_FORCE);
  EXPECT_EQ(m->sensor_objid[f], mj_name2id(m.get(), mjOBJ_SITE, "ft"));
  // the armature goes only where the model has none
  EXPECT_DOUBLE_EQ(m->dof_armature[m->jnt_dofadr[mj_name2id(m.get(), mjOBJ_JOINT, "ankle")]], 0.3);
  EXPECT_DOUBLE_EQ(m->dof_armature[m->jnt_dofadr[mj_name2id(m.get(), mjOBJ_JOINT, "toe")]], 0.05);
  const int k = mj_name2id(m.get(), mjOBJ_KEY, "k");
  ASSERT_GE(k, 0);
  EXPECT_DOUBLE_EQ(m->key_qpos[k * m->nq + 2], 0.3);
  EXPECT_DOUBLE_EQ(m->key_qpos[k * m->nq + 8], -0.5);
}

TEST(MjcfEdits, AnEditOfAMissingBodyOrABadElementIsNamed) {
  using Kind = MjcfEdit::Kind;
  try {
    editedMjcf("foot.xml", kFoot, {{Kind::kAddToBody, "heel", "<site name=\"s\"/>", 0.0}});
    ADD_FAILURE() << "a missing body was accepted";
  } catch (const MjcfLoadError& e) {
    EXPECT_NE(std::string(e.what()).find("foot.xml: the robot description edits body 'heel'"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(editedMjcf("foot.xml", kFoot, {{Kind::kAddSensor, "", "<force name=", 0.0}}),
               MjcfLoadError);
  EXPECT_THROW(loadMjcfText("foot.xml", "<mujoco><worldbody><body/></mujoco>"), MjcfLoadError);
}

}  // namespace
}  // namespace ow::models

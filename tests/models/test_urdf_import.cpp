// simulationMjcfFromUrdf (ow/models/urdf_import.hpp): a URDF alone becomes a standing simulation
// model, on an inline URDF with the traps of real ones (a massive root link, a fixed-joint chain,
// a continuous joint, meshes that are not there), the masses unchanged, and bad files named.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "ow/models/mjcf_compat.hpp"
#include "ow/models/urdf_import.hpp"

namespace ow::models {
namespace {

namespace fs = std::filesystem;

constexpr const char* kLeg = R"(<?xml version="1.0"?>
<robot name="leg">
  <link name="base">
    <inertial><origin xyz="0 0 0.1"/><mass value="5"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.15" iyz="0" izz="0.2"/></inertial>
    <visual><geometry><mesh filename="package://leg/base.dae"/></geometry></visual>
  </link>
  <link name="imu"/>
  <joint name="imu_fixed" type="fixed"><parent link="base"/><child link="imu"/></joint>
  <link name="thigh">
    <inertial><origin xyz="0 0 -0.2"/><mass value="2"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.004"/></inertial>
    <collision><geometry><mesh filename="package://leg/thigh.stl"/></geometry></collision>
  </link>
  <joint name="hip" type="revolute"><parent link="base"/><child link="thigh"/>
    <origin xyz="0 0.1 0"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="50" velocity="10"/></joint>
  <link name="wheel">
    <inertial><mass value="1"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="spin" type="continuous"><parent link="thigh"/><child link="wheel"/>
    <origin xyz="0 0 -0.4"/><axis xyz="1 0 0"/></joint>
</robot>)";

/// `text` written to a file of the test's own
fs::path writeFile(const std::string& name, const std::string& text) {
  const fs::path path = fs::temp_directory_path() / ("owcomm-urdf-import-" + name);
  std::ofstream(path) << text;
  return path;
}

TEST(UrdfImport, AUrdfBecomesAStandingModelWithItsMassesUnchanged) {
  const fs::path path = writeFile("leg.urdf", kLeg);
  std::vector<std::string> notes;
  const MjModelPtr m = loadMjcfText(path, simulationMjcfFromUrdf(path, notes));
  fs::remove(path);
  ASSERT_TRUE(m);
  // the root on a free joint, its own mass kept (not fused into the world); the imu link fused
  const int base = mj_name2id(m.get(), mjOBJ_BODY, "base");
  ASSERT_GE(base, 0);
  EXPECT_EQ(m->jnt_type[m->body_jntadr[base]], mjJNT_FREE);
  EXPECT_DOUBLE_EQ(m->body_mass[base], 5.0);
  EXPECT_DOUBLE_EQ(m->body_subtreemass[base], 8.0);
  EXPECT_LT(mj_name2id(m.get(), mjOBJ_BODY, "imu"), 0);
  // the floor, a plane in the world
  const int floor = mj_name2id(m.get(), mjOBJ_GEOM, kUrdfFloorGeom);
  ASSERT_GE(floor, 0);
  EXPECT_EQ(m->geom_type[floor], mjGEOM_PLANE);
  EXPECT_EQ(m->geom_bodyid[floor], 0);
  // a motor per hinge: the effort's ctrlrange where the URDF gives one
  ASSERT_EQ(m->nu, 2);
  const int hip = mj_name2id(m.get(), mjOBJ_ACTUATOR, "hip");
  const int spin = mj_name2id(m.get(), mjOBJ_ACTUATOR, "spin");
  ASSERT_GE(hip, 0);
  ASSERT_GE(spin, 0);
  EXPECT_EQ(m->actuator_ctrllimited[hip], 1);
  EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * hip + 1], 50.0);
  EXPECT_EQ(m->actuator_ctrllimited[spin], 0);
  EXPECT_EQ(m->jnt_limited[mj_name2id(m.get(), mjOBJ_JOINT, "spin")], 0);
  // one drawn box per body with mass, colliding with the other boxes (2) but not the floor (1)
  int boxes = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (g == floor) continue;
    EXPECT_EQ(m->geom_type[g], mjGEOM_BOX);
    EXPECT_EQ(m->geom_contype[g], 2);
    EXPECT_EQ(m->geom_conaffinity[g], 2);
    EXPECT_EQ(m->geom_contype[g] & m->geom_conaffinity[floor], 0);
    EXPECT_EQ(m->geom_contype[floor] & m->geom_conaffinity[g], 0);
    EXPECT_EQ(m->geom_group[g], 1);
    ++boxes;
  }
  EXPECT_EQ(boxes, 3);
  // the base's box has its principal inertia (in MuJoCo's principal frame): I_0 = m (h_1² + h_2²) /
  // 3
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != base) continue;
    const mjtNum* h = m->geom_size + 3 * g;
    const mjtNum* inertia = m->body_inertia + 3 * base;
    EXPECT_NEAR(5.0 * (h[1] * h[1] + h[2] * h[2]) / 3.0, inertia[0], 1e-9);
    EXPECT_NEAR(5.0 * (h[0] * h[0] + h[1] * h[1]) / 3.0, inertia[2], 1e-9);
  }
  ASSERT_EQ(notes.size(), 2u);
  EXPECT_NE(notes[0].find("2 <visual>/<collision>/<mujoco> elements removed"), std::string::npos)
      << notes[0];
  EXPECT_NE(notes[1].find("a motor per hinge (1 limited to the URDF's effort)"), std::string::npos)
      << notes[1];
}

TEST(UrdfImport, ABadUrdfIsNamedWithWhatIsWrong) {
  std::vector<std::string> notes;
  const fs::path broken =
      writeFile("broken.urdf", "<robot name=\"x\">\n<link name=\"a\">\n</robot>");
  try {
    simulationMjcfFromUrdf(broken, notes);
    ADD_FAILURE() << "no error";
  } catch (const MjcfLoadError& e) {
    EXPECT_NE(std::string(e.what()).find(broken.string() + ":"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("XML syntax error"), std::string::npos) << e.what();
  }
  const fs::path two =
      writeFile("two.urdf", R"(<robot name="x"><link name="a"/><link name="b"/></robot>)");
  try {
    simulationMjcfFromUrdf(two, notes);
    ADD_FAILURE() << "no error";
  } catch (const MjcfLoadError& e) {
    EXPECT_NE(std::string(e.what()).find("expected one root link (a link no joint has as child), "
                                         "found 2"),
              std::string::npos)
        << e.what();
  }
  fs::remove(broken);
  fs::remove(two);
}

}  // namespace
}  // namespace ow::models

// The MJCF -> URDF converter on small inline models: multi-hinge bodies, rotated frames and
// inertias, fixed bodies, and the constructs it must refuse.
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model_test_util.hpp"
#include "ow/models/mjcf_compat.hpp"
#include "ow/models/mjcf_to_urdf.hpp"

namespace ow::models::test {
namespace {

/// A free base with a 3-hinge body (rotated, off-axis, full inertia), a fixed child and a site.
constexpr const char* kThreeHingeBody = R"(
<mujoco model="three_hinge">
  <compiler angle="radian" inertiafromgeom="false"/>
  <worldbody>
    <body name="base" pos="0 0 1">
      <freejoint name="root"/>
      <inertial pos="0.01 -0.02 0.03" mass="5" fullinertia="0.2 0.3 0.25 0.01 -0.02 0.015"/>
      <body name="arm" pos="0.1 0.2 -0.3" quat="0.9 0.1 -0.3 0.2">
        <joint name="a1" type="hinge" axis="0 0 1" limited="true" range="-1 1"/>
        <joint name="a2" type="hinge" axis="1 1 0"/>
        <joint name="a3" type="hinge" axis="0.2 0.3 0.9" limited="true" range="-2 0.5"/>
        <inertial pos="0.05 0 -0.1" quat="0.7 0.2 0.1 0.3" mass="2" diaginertia="0.03 0.02 0.015"/>
        <site name="tip" pos="0 0 -0.2" quat="0 1 0 0"/>
        <body name="hand" pos="0 0.05 -0.25" euler="0.3 -0.2 1.1">
          <inertial pos="0 0 -0.02" mass="0.5" diaginertia="0.001 0.001 0.001"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="m1" joint="a1" ctrllimited="true" ctrlrange="-5 5" gear="2"/>
    <motor name="m3" joint="a3" forcelimited="true" forcerange="-7 3"/>
  </actuator>
</mujoco>)";

ModelPtr compile(const std::string& name, const std::string& mjcf) {
  const auto path = writeTemp(name + ".xml", mjcf);
  Loaded loaded = loadXml(path);
  EXPECT_TRUE(loaded.model) << loaded.message;
  return std::move(loaded.model);
}

/// Converts, wraps with a floating base and loads the URDF with MuJoCo's importer.
ModelPtr roundTrip(const std::string& name, const mjModel& m, const std::string& root) {
  const std::string urdf = mjcfToUrdf(m);
  const auto path = writeTemp(name + ".urdf", withFloatingBase(urdf, root, true));
  Loaded loaded = loadXml(path);
  EXPECT_TRUE(loaded.model) << loaded.message << "\n" << urdf;
  EXPECT_EQ(loaded.message, "");
  return std::move(loaded.model);
}

TEST(MjcfToUrdf, MultiHingeBodyRoundTripsThroughMujocosUrdfImporter) {
  ModelPtr mjcf = compile("three_hinge", kThreeHingeBody);
  ASSERT_TRUE(mjcf);
  ModelPtr urdf = roundTrip("three_hinge", *mjcf, "base");
  ASSERT_TRUE(urdf);
  // masses agree up to the importer's bound on the three massless links (two intermediate
  // links, one site frame: 3e-12 kg) plus rounding of the printed 17 digits
  EXPECT_NEAR(mj_getTotalmass(urdf.get()), mj_getTotalmass(mjcf.get()),
              3 * kImporterMassBound + 1e-14);
  // 1e-9 m: the URDF stores every number to 17 digits, so only rpy round-off (~1e-15) remains;
  // a wrong joint order, axis frame or offset shows up at the 1e-2 level
  expectSameKinematics(*mjcf, *urdf, "base", 100, 7u, 1e-9);
}

TEST(MjcfToUrdf, WritesIntermediateLinksLimitsAndEfforts) {
  ModelPtr mjcf = compile("three_hinge_text", kThreeHingeBody);
  ASSERT_TRUE(mjcf);
  const std::string urdf = mjcfToUrdf(*mjcf);
  // two massless intermediate links for the three hinges of "arm"
  EXPECT_NE(urdf.find("<link name=\"arm__a1\"/>"), std::string::npos) << urdf;
  EXPECT_NE(urdf.find("<link name=\"arm__a2\"/>"), std::string::npos);
  EXPECT_EQ(urdf.find("arm__a3"), std::string::npos) << "the last hinge drives the body itself";
  // unlimited hinge -> continuous; fixed body and site -> fixed joints; free joint not written
  EXPECT_NE(urdf.find("name=\"a2\" type=\"continuous\""), std::string::npos);
  EXPECT_NE(urdf.find("name=\"hand_fixed\" type=\"fixed\""), std::string::npos);
  EXPECT_NE(urdf.find("name=\"tip_fixed\" type=\"fixed\""), std::string::npos);
  EXPECT_EQ(urdf.find("\"root\""), std::string::npos);
  // effort: ctrlrange 5 times gear 2 = 10; forcerange max(|-7|, |3|) = 7
  EXPECT_NE(urdf.find("effort=\"10\""), std::string::npos);
  EXPECT_NE(urdf.find("effort=\"7\""), std::string::npos);
}

/// Expects mjcfToUrdf to refuse `mjcf` with a message containing `expected_text`.
void expectRefused(const std::string& name, const std::string& mjcf,
                   const std::string& expected_text) {
  ModelPtr m = compile(name, mjcf);
  ASSERT_TRUE(m);
  try {
    (void)mjcfToUrdf(*m);
    FAIL() << name << ": converted although it should have been refused";
  } catch (const MjcfToUrdfError& e) {
    EXPECT_NE(std::string(e.what()).find(expected_text), std::string::npos)
        << name << ": message was '" << e.what() << "'";
  }
}

std::string robotWith(const std::string& joint, const std::string& extra = "") {
  return R"(<mujoco><compiler angle="radian" inertiafromgeom="false"/><worldbody>
    <body name="base"><freejoint/><inertial pos="0 0 0" mass="1" diaginertia="1 1 1"/>
      <body name="link" pos="0 0 -0.5">)" +
         joint + R"(
        <inertial pos="0 0 0" mass="1" diaginertia="1 1 1"/></body></body></worldbody>)" +
         extra + "</mujoco>";
}

TEST(MjcfToUrdf, RefusesWhatAUrdfCannotExpress) {
  expectRefused("slide", robotWith(R"(<joint name="s" type="slide"/>)"), "slide");
  expectRefused("ball", robotWith(R"(<joint name="b" type="ball"/>)"), "ball");
  expectRefused("unlimited_motor",
                robotWith(R"(<joint name="h"/>)", R"(<actuator><motor joint="h"/></actuator>)"),
                "effort limit");
  expectRefused("fixed_base", R"(<mujoco><worldbody><body name="b">
      <joint name="h"/><inertial pos="0 0 0" mass="1" diaginertia="1 1 1"/></body></worldbody></mujoco>)",
                "no free joint");
  expectRefused("clash", robotWith(R"(<joint name="h"/><site name="base"/>)"), "duplicate");
}

TEST(MjcfToUrdf, FailedConversionLeavesTheOldFileAndNoTemporary) {
  const auto bad = writeTemp("bad_slide.xml", robotWith(R"(<joint name="s" type="slide"/>)"));
  const auto out = std::filesystem::path(::testing::TempDir()) / "atomic_out.urdf";
  std::filesystem::remove(out);
  { std::ofstream(out) << "previous"; }
  EXPECT_THROW(convertMjcfFileToUrdf(bad, out), MjcfToUrdfError);
  EXPECT_EQ(readText(out), "previous");
  for (const auto& entry : std::filesystem::directory_iterator(out.parent_path())) {
    EXPECT_EQ(entry.path().string().find("atomic_out.urdf.tmp"), std::string::npos)
        << "temporary left behind: " << entry.path();
  }
  // a missing MJCF names the file
  try {
    convertMjcfFileToUrdf("/nonexistent/robot.xml", out);
    FAIL() << "loaded a missing file";
  } catch (const MjcfToUrdfError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.xml"), std::string::npos);
  }
}

TEST(MjcfToUrdf, ToolExitsNonZeroOnBadInput) {
  const auto bad = writeTemp("tool_bad.xml", robotWith(R"(<joint name="b" type="ball"/>)"));
  const auto out = std::filesystem::path(::testing::TempDir()) / "tool_out.urdf";
  std::filesystem::remove(out);
  const std::string tool = OWCOMM_MJCF2URDF_EXE;
  EXPECT_NE(std::system((tool + " " + bad.string() + " " + out.string() + " 2>/dev/null").c_str()),
            0);
  EXPECT_FALSE(std::filesystem::exists(out));
  const auto good = writeTemp("tool_good.xml", kThreeHingeBody);
  EXPECT_EQ(std::system((tool + " " + good.string() + " " + out.string()).c_str()), 0);
  EXPECT_TRUE(std::filesystem::exists(out));
}

/// MuJoCo 2.3 MJCF: joint actuator force ranges, a mesh whose file is missing.
constexpr const char* kNewerMjcf = R"(<mujoco model="newer">
  <compiler angle="radian" meshdir="meshes"/>
  <asset><mesh name="shell" file="shell.stl"/></asset>
  <worldbody>
    <body name="base"><freejoint/><inertial pos="0 0 0" mass="1" diaginertia="1 1 1"/>
      <geom type="mesh" mesh="shell"/>
      <body name="link" pos="0 0 -0.5">
        <joint name="h" range="-1 1" actuatorfrcrange="-30 20"/>
        <inertial pos="0 0 -0.1" mass="2" diaginertia="0.1 0.1 0.1"/>
      </body>
    </body>
  </worldbody>
  <actuator><motor name="m" joint="h" gear="2"/></actuator>
</mujoco>)";

TEST(MjcfCompat, LoadsNewerMjcfThroughACompatibleCopy) {
  const auto path = writeTemp("newer.xml", kNewerMjcf);
  std::vector<std::string> notes;
  MjModelPtr m = loadMjcfCompatible(path, notes);
  ASSERT_TRUE(m);
  ASSERT_FALSE(notes.empty());
  EXPECT_NE(notes.front().find("could not load the file as is"), std::string::npos) << notes[0];
  EXPECT_EQ(m->nmesh, 0);
  EXPECT_EQ(m->ngeom, 0);
  EXPECT_EQ(m->jnt_limited[1], 1) << "autolimits";
  // the joint's actuatorfrcrange became the motor's forcerange, divided by the gear
  ASSERT_EQ(m->nu, 1);
  EXPECT_EQ(m->actuator_forcelimited[0], 1);
  EXPECT_DOUBLE_EQ(m->actuator_forcerange[0], -15.0);
  EXPECT_DOUBLE_EQ(m->actuator_forcerange[1], 10.0);
  // ... so the URDF's effort limit is the joint's: gear 2 times 15
  EXPECT_NE(mjcfToUrdf(*m).find("effort=\"30\""), std::string::npos) << mjcfToUrdf(*m);
  // a file MuJoCo 2.2 loads as is gets no notes
  notes.clear();
  EXPECT_TRUE(loadMjcfCompatible(writeTemp("plain.xml", kThreeHingeBody), notes));
  EXPECT_TRUE(notes.empty());
  EXPECT_THROW(loadMjcfCompatible("/nonexistent/robot.xml", notes), MjcfLoadError);
}

}  // namespace
}  // namespace ow::models::test

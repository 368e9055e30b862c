// URDF loading: structure, values, URDF traps, and one test per malformed-file error.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <fstream>
#include <string>

#include "ow/estimator/kinematics/urdf_loader.hpp"
#include "test_models.hpp"

namespace ow {
namespace {

// --- a well-formed branching tree ---------------------------------------------------------

TEST(UrdfLoader, BranchingTreeStructure) {
  const RobotModel model = loadUrdfString(test::kBranchingUrdf, "branching.urdf");
  EXPECT_EQ(model.name, "branching");
  ASSERT_EQ(model.nlinks(), 7);
  ASSERT_EQ(model.nq(), 4);  // shoulder, wrist, lift, spin; two fixed joints carry no coordinate
  EXPECT_EQ(model.links[0].name, "base");
  // topological order: a parent always precedes its children
  for (int k = 1; k < model.nlinks(); ++k) EXPECT_LT(model.links[k].parent, k);
  // depth-first, children in file order
  EXPECT_EQ(model.jointNames(), (std::vector<std::string>{"shoulder", "wrist", "lift", "spin"}));
  EXPECT_EQ(model.jointIndex("lift"), 2);
  EXPECT_EQ(model.jointIndex("tool_mount"), -1);  // fixed joints have no coordinate
  EXPECT_EQ(model.linkIndex("tool"), 3);
  EXPECT_EQ(model.linkIndex("nope"), -1);
}

TEST(UrdfLoader, ValuesTypesAndLimits) {
  const RobotModel model = loadUrdfString(test::kBranchingUrdf, "branching.urdf");
  // mass on the root link is kept; the massless link has mass 0
  EXPECT_DOUBLE_EQ(model.links[0].mass, 2.0);
  EXPECT_DOUBLE_EQ(model.total_mass, 2.0 + 1.0 + 0.3 + 0.2 + 0.5 + 0.4);
  EXPECT_EQ(model.links[model.linkIndex("sensor_frame")].mass, 0.0);
  EXPECT_FALSE(model.links[model.linkIndex("sensor_frame")].has_inertial);
  EXPECT_DOUBLE_EQ(model.links[model.linkIndex("slider")].subtree_mass, 0.9);

  const Link& wrist = model.links[model.linkIndex("hand")];
  EXPECT_EQ(wrist.joint_type, JointType::kRevolute);
  // the axis is normalized: (1, 1, 0)/√2
  EXPECT_NEAR(wrist.J_axis.x(), std::sqrt(0.5), 1e-15);
  EXPECT_TRUE(wrist.limits.has_position_limits);
  EXPECT_DOUBLE_EQ(wrist.limits.lower, -1.0);
  EXPECT_DOUBLE_EQ(wrist.limits.velocity, 6.0);

  const Link& spin = model.links[model.linkIndex("wheel")];
  EXPECT_EQ(spin.joint_type, JointType::kContinuous);
  EXPECT_FALSE(spin.limits.has_position_limits);
  EXPECT_TRUE(std::isinf(spin.limits.upper));
  EXPECT_EQ(model.links[model.linkIndex("slider")].joint_type, JointType::kPrismatic);
  EXPECT_EQ(model.links[model.linkIndex("tool")].joint_type, JointType::kFixed);

  // joint origin rpy (fixed-axis roll, pitch, yaw: R = Rz Ry Rx), exact to rounding
  const Link& arm = model.links[model.linkIndex("arm")];
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  EXPECT_LT((arm.P_R_J - R).norm(), 1e-14);
  EXPECT_TRUE(arm.has_origin_rotation);
  EXPECT_FALSE(wrist.has_origin_rotation);

  // inertial rpy rotates the inertia, not the CoM position
  const Link& base = model.links[0];
  EXPECT_EQ(base.L_p_C, Eigen::Vector3d(0.01, -0.02, 0.03));
  EXPECT_NEAR(base.L_I_C.trace(), 0.09, 1e-15);  // trace is rotation invariant
  EXPECT_GT(std::abs(base.L_I_C(0, 1)), 1e-4);   // rotated: no longer diagonal
}

TEST(UrdfLoader, NotesNameTheUrdfTraps) {
  const RobotModel model = loadUrdfString(test::kBranchingUrdf, "branching.urdf");
  std::string all;
  for (const std::string& n : model.notes) all += n + "\n";
  EXPECT_NE(all.find("root link 'base' carries 2 kg"), std::string::npos) << all;
  EXPECT_NE(all.find("2 fixed joints"), std::string::npos) << all;
  EXPECT_NE(all.find("<inertial><origin rpy>"), std::string::npos) << all;
  EXPECT_NE(all.find("no <inertial>"), std::string::npos) << all;
  EXPECT_NE(all.find("continuous joints have no position limits: spin"), std::string::npos) << all;
}

// --- malformed files: each error names the file and, where known, the line ----------------

/// the message of the ModelLoadError thrown by loading `xml`, and its line
std::pair<std::string, int> loadError(const std::string& xml) {
  try {
    loadUrdfString(xml, "bad.urdf");
  } catch (const ModelLoadError& e) {
    EXPECT_EQ(e.file(), "bad.urdf");
    EXPECT_EQ(std::string(e.what()).rfind("bad.urdf:", 0), 0u) << e.what();
    return {e.what(), e.line()};
  }
  ADD_FAILURE() << "no ModelLoadError for:\n" << xml;
  return {"", -1};
}

/// the branching model with `from` replaced by `to` (one edit per malformed case)
std::string edited(const std::string& from, const std::string& to) {
  std::string xml = test::kBranchingUrdf;
  const auto at = xml.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return xml.replace(at, from.size(), to);
}

/// 1-based line of the first occurrence of `text` in `xml`
int lineOf(const std::string& xml, const std::string& text) {
  const auto at = xml.find(text);
  return 1 + static_cast<int>(std::count(xml.begin(), xml.begin() + at, '\n'));
}

TEST(UrdfLoaderErrors, XmlSyntaxErrorGivesLine) {
  const std::string xml = edited("<link name=\"hand\">", "<link name=\"hand\"");
  const auto [msg, line] = loadError(xml);
  EXPECT_NE(msg.find("XML syntax error"), std::string::npos) << msg;
  // the parser notices the unclosed tag where the next element starts: this line or the next
  const int broken = lineOf(xml, "<link name=\"hand\"");
  EXPECT_GE(line, broken) << msg;
  EXPECT_LE(line, broken + 1) << msg;
}

TEST(UrdfLoaderErrors, MissingParentLink) {
  const std::string xml = edited("<parent link=\"arm\"/>", "<parent link=\"forearm\"/>");
  const auto [msg, line] = loadError(xml);
  EXPECT_NE(msg.find("joint 'wrist' names parent link 'forearm', which is not defined"),
            std::string::npos)
      << msg;
  EXPECT_EQ(line, lineOf(xml, "<joint name=\"wrist\"")) << msg;
}

TEST(UrdfLoaderErrors, MissingChildLink) {
  const auto [msg, line] = loadError(edited("<child link=\"wheel\"/>", "<child link=\"whel\"/>"));
  EXPECT_NE(msg.find("child link 'whel'"), std::string::npos) << msg;
  EXPECT_GT(line, 0);
}

TEST(UrdfLoaderErrors, LoopIsNamed) {
  // base → arm → hand, plus hand → base would give base a parent: no root at all
  const auto [msg, line] =
      loadError(edited("</robot>",
                       "<joint name=\"back\" type=\"fixed\"><parent link=\"tool\"/>"
                       "<child link=\"base\"/></joint></robot>"));
  EXPECT_NE(msg.find("loop"), std::string::npos) << msg;
  EXPECT_GT(line, 0);
}

TEST(UrdfLoaderErrors, LoopBesideATreeIsNamed) {
  // a root plus a detached cycle a → b → a: every cycle link has one parent, so only a
  // reachability check finds it
  const auto [msg, line] = loadError(edited(
      "</robot>",
      "<link name=\"a\"/><link name=\"b\"/>"
      "<joint name=\"ab\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n"
      "<joint name=\"ba\" type=\"fixed\"><parent link=\"b\"/><child link=\"a\"/></joint></robot>"));
  EXPECT_NE(msg.find("joints form a loop"), std::string::npos) << msg;
  EXPECT_NE(msg.find("a <- b <- a"), std::string::npos) << msg;
  EXPECT_GT(line, 0);
}

TEST(UrdfLoaderErrors, TwoParents) {
  const std::string xml = edited("</robot>",
                                 "<joint name=\"spin2\" type=\"fixed\"><parent link=\"hand\"/>"
                                 "<child link=\"wheel\"/></joint>\n</robot>");
  const auto [msg, line] = loadError(xml);
  EXPECT_NE(msg.find("link 'wheel' has two parent joints, 'spin'"), std::string::npos) << msg;
  EXPECT_EQ(line, lineOf(xml, "<joint name=\"spin2\""));
}

TEST(UrdfLoaderErrors, SeveralRoots) {
  const auto [msg, line] = loadError(edited("</robot>", "<link name=\"orphan\"/></robot>"));
  EXPECT_NE(msg.find("several root links ('base', 'orphan')"), std::string::npos) << msg;
  EXPECT_GT(line, 0);
}

TEST(UrdfLoaderErrors, ZeroTotalMass) {
  const auto [msg, line] = loadError(R"(<robot name="ghost">
  <link name="a"/>
  <link name="b"><inertial><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <joint name="j" type="continuous"><parent link="a"/><child link="b"/></joint>
</robot>)");
  EXPECT_NE(msg.find("total mass is zero"), std::string::npos) << msg;
  EXPECT_EQ(line, 0);  // a property of the whole file
}

TEST(UrdfLoaderErrors, BadMassValues) {
  const std::string xml = edited("<mass value=\"0.3\"/>", "<mass value=\"0.3kg\"/>");
  auto [msg, line] = loadError(xml);
  EXPECT_NE(msg.find("link 'hand' <inertial>: mass value '0.3kg' is not a finite number"),
            std::string::npos)
      << msg;
  EXPECT_EQ(line, lineOf(xml, "0.3kg"));
  std::tie(msg, line) = loadError(edited("<mass value=\"0.3\"/>", "<mass value=\"-0.3\"/>"));
  EXPECT_NE(msg.find("negative"), std::string::npos) << msg;
}

// Found by fuzz/urdf_loader (full mode): a link of 1e308 kg with its inertial origin at 1e308 m
// loaded, and the CoM at q = 0 was Inf. Masses, origins and inertias are now bounded
// (input_limits.hpp), each refusal naming the element's line.
TEST(UrdfLoaderErrors, MagnitudesNoRobotHasAreRefused) {
  auto [msg, line] = loadError(edited("<mass value=\"0.3\"/>", "<mass value=\"1e308\"/>"));
  EXPECT_NE(msg.find("link 'hand': expected a mass of at most"), std::string::npos) << msg;
  EXPECT_EQ(line, lineOf(test::kBranchingUrdf, "<link name=\"hand\">"));
  std::tie(msg, line) =
      loadError(edited("<origin xyz=\"0.02 0 0\"/>", "<origin xyz=\"1e308 0 0\"/>"));
  EXPECT_NE(msg.find("link 'hand' <inertial>: expected an origin within"), std::string::npos)
      << msg;
  std::tie(msg, line) = loadError(edited("ixx=\"0.001\"", "ixx=\"1e300\""));
  EXPECT_NE(msg.find("<inertial>: expected an origin within"), std::string::npos) << msg;
  const std::string far = edited("<origin xyz=\"0 0 -0.3\"/>", "<origin xyz=\"0 0 -3e4\"/>");
  std::tie(msg, line) = loadError(far);
  EXPECT_NE(msg.find("<origin xyz>: expected components within"), std::string::npos) << msg;
  EXPECT_GT(line, 0);
}

TEST(UrdfLoaderErrors, UnsupportedAndUnknownJointTypes) {
  auto [msg, line] = loadError(edited("type=\"prismatic\"", "type=\"floating\""));
  EXPECT_NE(msg.find("'floating' is not supported"), std::string::npos) << msg;
  std::tie(msg, line) = loadError(edited("type=\"prismatic\"", "type=\"prismatik\""));
  EXPECT_NE(msg.find("unknown type 'prismatik', expected revolute, continuous, prismatic or fixed"),
            std::string::npos)
      << msg;
}

TEST(UrdfLoaderErrors, BadRpyAndZeroAxis) {
  auto [msg, line] = loadError(edited("rpy=\"0 0.4 0\"", "rpy=\"0 0.4\""));
  EXPECT_NE(msg.find("expected three finite numbers"), std::string::npos) << msg;
  EXPECT_GT(line, 0);
  std::tie(msg, line) = loadError(edited("<axis xyz=\"0 0 -1\"/>", "<axis xyz=\"0 0 0\"/>"));
  EXPECT_NE(msg.find("joint 'spin': <axis xyz> must not be zero"), std::string::npos) << msg;
  EXPECT_GT(line, 0);
}

TEST(UrdfLoaderErrors, UrdfdomRejectionIsReported) {
  // a revolute joint without <limit> passes the structure check; urdfdom refuses it
  const auto [msg, line] =
      loadError(edited("<limit lower=\"-1\" upper=\"1\" effort=\"5\" velocity=\"6\"/>", ""));
  EXPECT_NE(msg.find("urdfdom rejected the file"), std::string::npos) << msg;
}

TEST(UrdfLoaderErrors, NotARobotAndMissingFile) {
  auto [msg, line] = loadError("<?xml version=\"1.0\"?>\n<mujoco/>");
  EXPECT_NE(msg.find("expected the root element <robot>, found <mujoco>"), std::string::npos)
      << msg;
  EXPECT_EQ(line, 2);
  try {
    loadUrdfFile("/nonexistent/robot.urdf");
    ADD_FAILURE() << "no error for a missing file";
  } catch (const ModelLoadError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "/nonexistent/robot.urdf: expected a URDF file, got no such file"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace ow

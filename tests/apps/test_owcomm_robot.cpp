// `owcomm robot check` and `owcomm robot new` end to end through the binary (issue 14): the
// shipped description passes, a broken one has all of its faults reported in one run, a
// description written by `robot new` from the project humanoid passes the check and runs, and
// MuJoCo's sample humanoid gets a description whose check says in plain words what is missing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "captured_command.hpp"
#include "scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path kSource = OWCOMM_SOURCE_DIR;

ow::test::CommandResult owcomm(const ow::test::ScratchDir& s, const std::string& args) {
  return ow::test::runCaptured(
      "exec timeout 120 '" + ow::test::owcommUnderTest(OWCOMM_BINARY) + "' " + args, s.path());
}

std::string readAll(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The project humanoid's description with `from` replaced by `to` (the model path absolute).
std::string humanoidWith(const std::vector<std::pair<std::string, std::string>>& edits) {
  std::string text = readAll(kSource / "robots/owcomm_humanoid.yaml");
  const std::string model = "../models/owcomm_humanoid.xml";
  text.replace(text.find(model), model.size(), (kSource / "models/owcomm_humanoid.xml").string());
  for (const auto& [from, to] : edits) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  return text;
}

TEST(OwcommRobot, TheShippedDescriptionPassesAndSaysWhatItFound) {
  const ow::test::ScratchDir s("owcomm-robot");
  const auto r =
      owcomm(s, "robot check '" + (kSource / "robots/owcomm_humanoid.yaml").string() + "'");
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("mass      74.2 kg, 19 hinge joints"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("sole 0.220 × 0.120 m (geom l_sole on l_foot)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ankle_roll: l_ankle_roll, r_ankle_roll"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("b from 0.8700 m"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("gains     × 1 (gain_scale)"), std::string::npos) << r.out;
}

// The G1's MJCF lacks soles, ankle F/T and an orientation sensor: its description has them added
// (a box around the four contact spheres of each foot: x -0.055..0.125, y ±0.035 m).
TEST(OwcommRobot, TheG1DescriptionPassesWithWhatTheHarnessAdds) {
  const ow::test::ScratchDir s("owcomm-robot-g1-check");
  const auto r = owcomm(s, "robot check '" + (kSource / "robots/unitree_g1.yaml").string() + "'");
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("mass      33.3411 kg, 29 hinge joints"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("sole 0.180 × 0.070 m (geom owcomm_left_sole on left_ankle_roll_link)"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.err.find("note: added the sensor <framequat name=\"owcomm_imu_quat\""),
            std::string::npos)
      << r.err;
  // gain_scale auto: 33.3411 kg · 0.7032 m / (74.2 kg · 0.870 m) = 0.3632
  EXPECT_NE(r.out.find("gains     × 0.3632 (auto: m h / (74.2 kg · 0.870 m))"), std::string::npos)
      << r.out;
}

// JVRC-1 from its URDF alone: the harness compiles it with MuJoCo's importer and adds the floor,
// motors, the description's box soles, the IMU site on the base and the posture's keyframe.
TEST(OwcommRobot, TheJvrc1DescriptionFromItsUrdfPasses) {
  const ow::test::ScratchDir s("owcomm-robot-jvrc1");
  const auto r = owcomm(s, "robot check '" + (kSource / "robots/jvrc1.yaml").string() + "'");
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("mass      62.4 kg, 44 hinge joints"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("sole 0.220 × 0.110 m (geom owcomm_left_sole on L_ANKLE_P_S)"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("(keyframe owcomm_posture)"), std::string::npos) << r.out;
  for (const char* note : {"note: compiled the URDF with MuJoCo's importer",
                           "a motor per hinge (44 limited to the URDF's effort)",
                           "note: added the IMU site 'gyrometer' to 'base_link'",
                           "note: added the keyframe 'owcomm_posture': 6 joint angles"}) {
    EXPECT_NE(r.err.find(note), std::string::npos) << note << "\n" << r.err;
  }
}

// robot new on a URDF: the guesses (the feet, ankles, torso, arms in the URDF's own capitals,
// the same URDF for the robot side, a posture); with the two things only a person knows filled
// in (where the soles are, which link the IMU is on), the check passes.
TEST(OwcommRobot, ANewDescriptionOfJvrc1FromItsUrdfPassesOnceSolesAndImuAreGiven) {
  const ow::test::ScratchDir s("owcomm-robot-new-jvrc1");
  const fs::path urdf = kSource / "models/third_party/jvrc1/jvrc1.urdf";
  const fs::path file = s.path() / "jvrc1.yaml";
  const auto made = owcomm(s, "robot new '" + urdf.string() + "' -o '" + file.string() + "'");
  ASSERT_EQ(made.code, 0) << made.out << made.err;
  std::string text = readAll(file);
  for (const char* line :
       {"base_body: base_link", "body: L_ANKLE_P_S", "ankle_pitch: [L_ANKLE_P, R_ANKLE_P]",
        "torso_pitch: WAIST_P", "arms: [\"*SHOULDER*\", \"*ELBOW*\", \"*WRIST*\"]", "posture: {}",
        "ft_site: \"\"", "sole_geom: TODO  # the foot body has no collision geom"}) {
    EXPECT_NE(text.find(line), std::string::npos) << line << "\n" << text;
  }
  // the robot side reads the same file, spelt as `model:` is (relative to the description
  // when that is shorter)
  const std::size_t model = text.find("\nmodel: ");
  ASSERT_NE(model, std::string::npos) << text;
  const std::string path = text.substr(model + 8, text.find('\n', model + 1) - model - 8);
  EXPECT_NE(text.find("\nurdf: " + path + "  #"), std::string::npos) << text;
  EXPECT_EQ(owcomm(s, "robot check '" + file.string() + "'").code, 3);  // the TODOs
  const std::string sole = "sole_geom: TODO";
  for (std::size_t at; (at = text.find(sole)) != std::string::npos;) {
    text.replace(at, text.find('\n', at) - at,
                 "sole_geom: \"\"\n    sole_center: [0.03, 0, -0.095]\n"
                 "    sole_half_size: [0.11, 0.055, 0.005]");
  }
  const std::string imu = "site: TODO";
  const std::size_t at = text.find(imu);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, text.find('\n', at) - at, "site: gyrometer\n  body: base_link");
  const auto check = owcomm(s, "robot check '" + s.file("filled.yaml", text).string() + "'");
  EXPECT_EQ(check.code, 0) << check.out << check.err;
  EXPECT_NE(check.out.find("mass      62.4 kg, 44 hinge joints"), std::string::npos) << check.out;
}

/// JVRC-1's description with `from` replaced by `to` (the URDF paths absolute).
std::string jvrcWith(const std::vector<std::pair<std::string, std::string>>& edits) {
  std::string text = readAll(kSource / "robots/jvrc1.yaml");
  const std::string urdf = "../models/third_party/jvrc1/jvrc1.urdf";
  for (std::size_t at; (at = text.find(urdf)) != std::string::npos;) {
    text.replace(at, urdf.size(), (kSource / "models/third_party/jvrc1/jvrc1.urdf").string());
  }
  for (const auto& [from, to] : edits) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  return text;
}

// A posture names joints the check holds against the model; a posture and a keyframe conflict.
TEST(OwcommRobot, APostureJointTheModelLacksIsNamedAndAKeyframeBesideAPostureRefused) {
  const ow::test::ScratchDir s("owcomm-robot-posture");
  const fs::path bad = s.file("bad.yaml", jvrcWith({{"  L_KNEE: 0.4", "  L_KNE: 0.4"}}));
  auto r = owcomm(s, "robot check '" + bad.string() + "'");
  EXPECT_EQ(r.code, 3) << r.out << r.err;
  EXPECT_NE(r.err.find("posture.L_KNE: expected a hinge joint, got 'L_KNE', which the model does "
                       "not have; the nearest: 'L_KNEE'"),
            std::string::npos)
      << r.err;
  const fs::path both = s.file("both.yaml", jvrcWith({{"joint_armature:",
                                                       "keyframe: stand\n"
                                                       "joint_armature:"}}));
  r = owcomm(s, "robot check '" + both.string() + "'");
  EXPECT_EQ(r.code, 3) << r.out << r.err;
  EXPECT_NE(r.err.find("keyframe: expected \"\" (the file gives a `posture`), got 'stand'"),
            std::string::npos)
      << r.err;
}

// Three deliberate faults, three lines, each at its key's line with the nearest names.
TEST(OwcommRobot, EveryFaultOfABrokenDescriptionIsReportedInOneRun) {
  const ow::test::ScratchDir s("owcomm-robot-broken");
  const fs::path file =
      s.file("broken.yaml",
             humanoidWith({{"sole_geom: l_sole", "sole_geom: l_sol"},
                           {"gyro: imu_gyro", "gyro: imu_acc"},
                           {"[l_ankle_roll, r_ankle_roll]", "[l_ankle_roll, r_ankle_rol]"}}));
  const auto r = owcomm(s, "robot check '" + file.string() + "'");
  EXPECT_EQ(r.code, 3) << r.out << r.err;
  const std::string f = file.string();
  EXPECT_NE(r.err.find(f + ":10:16: feet.left.sole_geom: expected a geom of the foot body, got "
                           "'l_sol', which the model does not have; it has 'l_sole'"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(f + ":23:9: imu.gyro: expected a gyro, got 'imu_acc', which is not one; "
                           "it has 'imu_gyro'"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(f + ":27:30: joints.ankle_roll[1]: expected a hinge joint, got "
                           "'r_ankle_rol', which the model does not have; the nearest: "
                           "'r_ankle_roll'"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("owcomm robot check: 3 problems in"), std::string::npos) << r.err;
  // owcomm run stops on the same problems before simulating
  const auto run = owcomm(s, "run '" + (kSource / "scenarios/standing.yaml").string() +
                                 "' --set robot='" + f + "' --set duration_s=1");
  EXPECT_EQ(run.code, 3) << run.out << run.err;
  EXPECT_NE(run.err.find("(3 problems; owcomm robot check)"), std::string::npos) << run.err;
}

// robot new writes what the check accepts, and a scenario runs on it with the same result as
// on the shipped description.
TEST(OwcommRobot, ANewDescriptionOfTheHumanoidPassesTheCheckAndRuns) {
  const ow::test::ScratchDir s("owcomm-robot-new");
  const fs::path file = s.path() / "h.yaml";
  const auto made = owcomm(s, "robot new '" + (kSource / "models/owcomm_humanoid.xml").string() +
                                  "' -o '" + file.string() + "'");
  ASSERT_EQ(made.code, 0) << made.out << made.err;
  EXPECT_NE(readAll(file).find("# guessed: the hinge about x nearest the foot"), std::string::npos);
  EXPECT_EQ(owcomm(s, "robot new '" + (kSource / "models/owcomm_humanoid.xml").string() + "' -o '" +
                          file.string() + "'")
                .code,
            2);  // never overwritten
  const auto check = owcomm(s, "robot check '" + file.string() + "'");
  EXPECT_EQ(check.code, 0) << check.out << check.err;
  std::string value[2];
  int i = 0;
  for (const std::string& robot :
       {file.string(), (kSource / "robots/owcomm_humanoid.yaml").string()}) {
    const auto run = owcomm(s, "run '" + (kSource / "scenarios/standing.yaml").string() +
                                   "' --set duration_s=1 --set estimator.nominal_com_height=0.87 "
                                   "--set robot='" +
                                   robot + "' --json");
    ASSERT_EQ(run.code, 0) << run.out << run.err;
    const std::size_t at = run.out.find("\"dcm_est_rmse_m\"");
    ASSERT_NE(at, std::string::npos) << run.out;
    value[i++] = run.out.substr(at, run.out.find(',', at) - at);
  }
  EXPECT_EQ(value[0], value[1]);
}

// MuJoCo's sample humanoid has capsule feet and no sensors: robot new marks them TODO, and the
// check says why the harness cannot stand it on capsules.
TEST(OwcommRobot, MujocosSampleHumanoidIsDescribedAndTheCheckSaysWhatIsMissing) {
  const fs::path sample = OWCOMM_MUJOCO_SAMPLE_HUMANOID;
  if (sample.empty() || !fs::exists(sample)) {
    GTEST_SKIP() << "MuJoCo's sample humanoid.xml is in Debian's libmujoco-samples";
  }
  const ow::test::ScratchDir s("owcomm-robot-sample");
  const fs::path file = s.path() / "humanoid.yaml";
  ASSERT_EQ(owcomm(s, "robot new '" + sample.string() + "' -o '" + file.string() + "'").code, 0);
  const std::string text = readAll(file);
  EXPECT_NE(text.find("base_body: torso"), std::string::npos) << text;
  EXPECT_NE(text.find("body: left_foot"), std::string::npos) << text;
  EXPECT_NE(text.find("sole_geom: TODO  # the foot has no box geom"), std::string::npos) << text;
  // point the soles at the capsules: the check explains
  std::string edited = text;
  const std::string todo = "sole_geom: TODO";
  edited.replace(edited.find(todo), todo.size(), "sole_geom: left_left_foot");
  const auto r = owcomm(s, "robot check '" + s.file("edited.yaml", edited).string() + "'");
  EXPECT_EQ(r.code, 3) << r.out << r.err;
  EXPECT_NE(r.err.find("feet.left.sole_geom: expected a box geom, got a capsule 'left_left_foot': "
                       "the harness stands the robot on a rectangular sole"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("imu.site: expected a site"), std::string::npos) << r.err;
}

// The Unitree G1's MJCF is written for MuJoCo 2.3 and ships without its meshes: robot new loads
// its MuJoCo 2.2 copy, says what it changed, and finds the base, the feet, the ankles and the IMU.
TEST(OwcommRobot, TheG1LoadsThroughItsMujoco22CopyAndItsPartsAreFound) {
  // the project's copy (models/third_party), so the test never skips
  const fs::path g1 = kSource / "models/third_party/unitree_g1/g1_29dof_rev_1_0.xml";
  const ow::test::ScratchDir s("owcomm-robot-g1");
  const auto r = owcomm(s, "robot new '" + g1.string() + "'");
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.err.find("note: compatible copy: moved the actuatorfrcrange of 29 joints"),
            std::string::npos)
      << r.err;
  for (const char* line :
       {"base_body: pelvis", "body: left_ankle_roll_link", "body: right_ankle_roll_link",
        "site: imu_in_torso", "ankle_pitch: [left_ankle_pitch_joint, right_ankle_pitch_joint]",
        "ankle_roll: [left_ankle_roll_joint, right_ankle_roll_joint]",
        "sole_geom: TODO  # the foot has no box geom"}) {
    EXPECT_NE(r.out.find(line), std::string::npos) << line << "\n" << r.out;
  }
}

}  // namespace

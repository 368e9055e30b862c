// Robot description files (robots/<name>.yaml): which model a robot is simulated with, which
// URDF its robot side reads, and which of the model's bodies, geoms, sites, sensors and joints
// play which part (ow::sim::RobotSpec). A scenario names one with its `robot:` key; the project
// humanoid is robots/owcomm_humanoid.yaml. The keys are robotSchema(), shown in docs/robots.md.
//
// Two levels of checking: loadRobotDescriptionFile() reads the YAML and stops at the first
// malformed key (FILE:LINE:COLUMN: KEY: expected …, got …), as scenario files do;
// checkRobotDescription() then holds every name against the compiled model and reports every
// problem at once, each at its key's line, with the nearest names the model has.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "ow/estimator/kinematics/robot_model.hpp"
#include "ow/models/mjcf_compat.hpp"
#include "ow/scenarios/scenario_schema.hpp"
#include "ow/sim/robot_spec.hpp"

namespace ow::scenarios {

/// largest robot description file (bytes), checked before reading
inline constexpr std::uintmax_t kMaxRobotFileBytes = 64 * 1024;

/// A robot description as read, with where each key came from.
struct RobotDescriptionFile {
  /// the names (and the posture, the CoM height) the harness needs
  ow::sim::RobotSpec spec;
  /// the simulation model (MJCF) and the robot-side URDF as written ("" = converted from the
  /// model at load time, as the build does for the project humanoid)
  std::string model;
  std::string urdf;
  /// the description file
  std::filesystem::path source_path;
  /// key path → "FILE:LINE:COLUMN" of its value, for every key the file sets
  std::map<std::string, std::string> locations;

  /// "FILE:LINE:COLUMN" of `key`, or "FILE" when the file leaves it at its default
  std::string where(const std::string& key) const;
  /// the model and URDF files: relative paths are relative to the description file
  std::filesystem::path modelPath() const;
  std::filesystem::path urdfPath() const;
};

/// Reads the description at `path` (size-checked before reading); throws ScenarioError at the
/// first malformed key.
RobotDescriptionFile loadRobotDescriptionFile(const std::filesystem::path& path);

/// A description's model as the harness runs it.
struct CompiledRobot {
  /// the description with every name it left empty filled with what was added
  RobotDescriptionFile file;
  /// what was added to the model (the harness's World applies the same edits)
  std::vector<ow::models::MjcfEdit> edits;
  /// the model with the edits
  ow::models::MjModelPtr model;
  /// how the model was loaded (its MuJoCo 2.2 copy) and what was added, one sentence each
  std::vector<std::string> notes;
};

/// Loads the description's model (through its MuJoCo 2.2 copy if it needs one) and adds what the
/// description leaves to the harness: a box sole around a foot's collision geoms where
/// `sole_geom` is "", an F/T site at the foot's origin where `ft_site` is "", each sensor whose
/// name is "", rotor inertia when `joint_armature` > 0. Throws ScenarioError at the model key.
CompiledRobot compileRobot(const RobotDescriptionFile& file);

/// One problem of a description against its model.
struct RobotProblem {
  /// "FILE:LINE:COLUMN" of the key (or the file)
  std::string where;
  /// the key path, e.g. "feet.left.sole_geom"
  std::string key;
  /// what is wrong and what would fix it, in plain words
  std::string message;
  /// "FILE:LINE:COLUMN: KEY: MESSAGE"
  std::string text() const;
};

/// What `owcomm robot check` prints of a robot that passed.
struct RobotFacts {
  double mass = 0.0;
  /// CoM height above the soles in the nominal posture (m), and the one b is taken from
  double measured_com_height = 0.0;
  double com_height = 0.0;
  /// sole rectangles (length x, width y; m) of the left and right foot
  std::array<std::array<double, 2>, 2> sole_size{};
  int hinge_count = 0;
  /// the factor on the controller's gains: the description's, or ow::sim::autoGainScale of the
  /// mass and the CoM height above when it says `auto`
  double gain_scale = 1.0;
  /// the joints of each group, resolved (arms: every joint matching a pattern)
  std::map<std::string, std::vector<std::string>> groups;
};

/// Every problem of `file` against the compiled `model` (empty: the harness can run it); fills
/// `facts` when there is none. The model is left unchanged (a copy of its data is stepped).
std::vector<RobotProblem> checkRobotDescription(const RobotDescriptionFile& file,
                                                const mjModel& model, RobotFacts* facts = nullptr);

/// The robot side's model of `file`: its URDF, or the conversion of the compiled `model` when it
/// has none; throws ScenarioError (ow::ModelLoadError's file:line, or the conversion's reason).
ow::RobotModel loadRobotSideModel(const RobotDescriptionFile& file, const mjModel& model);

/// Every problem of the robot-side model against the description: the root link is base_body,
/// each foot body and the IMU site are links of it.
std::vector<RobotProblem> checkRobotSideModel(const RobotDescriptionFile& file,
                                              const ow::RobotModel& robot);

/// true if geom `g` can collide with the floor geom `floor` (MuJoCo's contype/conaffinity rule;
/// with the default bits 1 when `floor` < 0): a foot's collision geoms, not the drawn ones nor a
/// URDF import's limb boxes.
bool canTouchFloor(const mjModel& m, int g, int floor) noexcept;

/// Height (W z, m) of the bottom face of the box geom `g` in the state `d` (its lowest corner).
double soleBottom(const mjModel& m, const mjData* d, int g);

/// The CoM height above the soles of `spec`'s robot in its nominal posture (m): the CoM of the
/// whole model at the keyframe minus the mean height of the two soles' bottom faces.
double standingComHeight(const mjModel& model, const ow::sim::RobotSpec& spec);

/// The schema of robot description files (docs/robots.md's tables).
std::vector<SectionDoc> robotSchema();

}  // namespace ow::scenarios

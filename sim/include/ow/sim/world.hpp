// The MuJoCo world: owns mjModel/mjData, loads the MJCF, resets to a keyframe and steps at a fixed
// rate; any MuJoCo warning (instability, contact or constraint overflow) is an error, never
// silence.
#pragma once

#include <mujoco/mujoco.h>

#include "ow/models/mjcf_compat.hpp"

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace ow::sim {

/// A model that could not be loaded: what() reads "FILE: MuJoCo's message".
class WorldLoadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// MuJoCo raised a warning during a step: what() names it (e.g. "mjWARN_BADQACC"), the time and
/// MuJoCo's info field; the data is left as MuJoCo left it (often reset).
class MujocoWarningError : public std::runtime_error {
 public:
  MujocoWarningError(int warning, double time, int info, const std::string& message)
      : std::runtime_error(message), warning_(warning), time_(time), info_(info) {}
  /// the mjtWarning index
  int warning() const noexcept { return warning_; }
  /// simulation time of the step that raised it (s)
  double time() const noexcept { return time_; }
  /// MuJoCo's warning info (e.g. the offending dof)
  int info() const noexcept { return info_; }

 private:
  int warning_;
  double time_;
  int info_;
};

/// The text of the simulation model file `path`, size and nesting checked before parsing
/// (ow::readRobotXmlFile): an MJCF (<mujoco>) or a URDF (<robot>, compiled through MuJoCo's URDF
/// importer, ow::models::simulationMjcfFromUrdf). Throws ow::InputFileError.
std::string readSimulationModelFile(const std::filesystem::path& path);

/// Name of a MuJoCo warning index, "mjWARN_BADQACC" etc.; "mjWARN_?" when out of range.
const char* warningName(int warning) noexcept;

/// What the world loads and how it steps.
struct WorldConfig {
  /// MJCF file (e.g. OWCOMM_HUMANOID_MJCF)
  std::string model_path;
  /// physics time step (s); replaces the model's opt.timestep. 1 kHz by default
  double timestep = 1e-3;
  /// keyframe reset() starts from; "" = qpos0
  std::string keyframe = "stand";
  /// what the robot description adds to the model (ow::scenarios::compileRobot)
  std::vector<ow::models::MjcfEdit> edits;
};

/// Owns one mjModel and one mjData (RAII). Deterministic: the same calls give bit-identical data.
class World {
 public:
  /// Loads `config.model_path`, sets the time step and resets; throws WorldLoadError naming the
  /// file and MuJoCo's message, or naming a keyframe the model lacks.
  explicit World(const WorldConfig& config);
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Resets mjData to the keyframe (time 0, zero ctrl and applied forces) and runs mj_forward.
  void reset();

  /// Stage one of a step (mj_step1): positions, velocities, contacts and the position/velocity
  /// sensors at the current time; throws MujocoWarningError on a new warning.
  void stepPositionsVelocities();

  /// Stage two of a step (mj_step2): actuation, accelerations, constraint forces, acceleration and
  /// force sensors for the current time, then integration to time + timestep; throws
  /// MujocoWarningError on a new warning. After it the derived fields of data() (xpos,
  /// sensordata, contacts, cacc, cfrc_ext) still describe the state *before* integration.
  void stepAccelerationsIntegrate();

  /// A whole step: stepPositionsVelocities() then stepAccelerationsIntegrate().
  void step();

  /// Throws MujocoWarningError if any warning counter grew since the last check.
  void checkWarnings();

  const mjModel* model() const noexcept { return model_.get(); }
  mjModel* model() noexcept { return model_.get(); }
  const mjData* data() const noexcept { return data_.get(); }
  mjData* data() noexcept { return data_.get(); }
  const WorldConfig& config() const noexcept { return config_; }
  /// physics time step (s)
  double timestep() const noexcept { return model_->opt.timestep; }
  /// why the MJCF did not load as is and what its MuJoCo 2.2 copy changed (empty: loaded as is)
  const std::vector<std::string>& loadNotes() const noexcept { return load_notes_; }
  /// The MJCF text the model was compiled from (ow::models::simulationText of the config): what
  /// a renderer of the run loads, standing for model_path.
  const std::string& modelText() const noexcept { return model_text_; }

  /// Body id of `name`; throws std::invalid_argument naming the model and the missing body.
  int bodyId(const std::string& name) const;
  /// Site id of `name`; throws std::invalid_argument if missing.
  int siteId(const std::string& name) const;
  /// Geom id of `name`; throws std::invalid_argument if missing.
  int geomId(const std::string& name) const;
  /// Address in sensordata of the sensor `name`; throws std::invalid_argument if missing.
  int sensorAddress(const std::string& name) const;

 private:
  struct ModelDeleter {
    void operator()(mjModel* m) const noexcept { mj_deleteModel(m); }
  };
  struct DataDeleter {
    void operator()(mjData* d) const noexcept { mj_deleteData(d); }
  };

  int objectId(int type, const std::string& name, const char* what) const;

  WorldConfig config_;
  std::unique_ptr<mjModel, ModelDeleter> model_;
  std::unique_ptr<mjData, DataDeleter> data_;
  int keyframe_ = -1;
  int warning_seen_[mjNWARNING] = {};
  std::vector<std::string> load_notes_;
  std::string model_text_;
};

/// Names of the hinge joints of a MuJoCo model in qpos order (the harness's joint order, in which
/// it hands the robot side its joint vectors).
std::vector<std::string> hingeJointNames(const mjModel* m);

}  // namespace ow::sim

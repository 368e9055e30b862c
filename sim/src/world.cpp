#include "ow/sim/world.hpp"

#include <array>
#include <cstdio>

#include "ow/estimator/input_limits.hpp"
#include "ow/models/mjcf_compat.hpp"

namespace ow::sim {

const char* warningName(int warning) noexcept {
  static constexpr std::array<const char*, mjNWARNING> kNames = {
      "mjWARN_INERTIA", "mjWARN_CONTACTFULL", "mjWARN_CNSTRFULL", "mjWARN_VGEOMFULL",
      "mjWARN_BADQPOS", "mjWARN_BADQVEL",     "mjWARN_BADQACC",   "mjWARN_BADCTRL",
  };
  if (warning < 0 || warning >= mjNWARNING) return "mjWARN_?";
  return kNames[static_cast<std::size_t>(warning)];
}

std::string readSimulationModelFile(const std::filesystem::path& path) {
  return ow::readRobotXmlFile(path, "an MJCF or URDF file", {"mujoco", "robot"});
}

std::vector<std::string> hingeJointNames(const mjModel* m) {
  std::vector<std::string> names;
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] == mjJNT_HINGE) names.emplace_back(mj_id2name(m, mjOBJ_JOINT, j));
  }
  return names;
}

World::World(const WorldConfig& config) : config_(config) {
  // size, nesting and root element first (MuJoCo's parser recurses once per level)
  try {
    readSimulationModelFile(config_.model_path);
  } catch (const ow::InputFileError& e) {
    throw WorldLoadError(e.what());
  }
  // load the MJCF (one written for a newer MuJoCo or shipped without its meshes through its
  // MuJoCo 2.2 copy) or the URDF (through MuJoCo's importer), with the description's edits;
  // every change in load_notes_
  try {
    model_text_ = ow::models::simulationText(config_.model_path, config_.edits, load_notes_);
    model_.reset(ow::models::loadMjcfText(config_.model_path, model_text_).release());
  } catch (const ow::models::MjcfLoadError& e) {
    throw WorldLoadError(std::string("MuJoCo could not load the model: ") + e.what());
  }
  if (!(config_.timestep > 0.0)) {
    throw WorldLoadError(config_.model_path + ": WorldConfig.timestep must be > 0, got " +
                         std::to_string(config_.timestep));
  }
  model_->opt.timestep = config_.timestep;
  if (!config_.keyframe.empty()) {
    keyframe_ = mj_name2id(model_.get(), mjOBJ_KEY, config_.keyframe.c_str());
    if (keyframe_ < 0) {
      throw WorldLoadError(config_.model_path + ": expected a keyframe named '" + config_.keyframe +
                           "', the model has none");
    }
  }
  data_.reset(mj_makeData(model_.get()));
  if (!data_) throw WorldLoadError(config_.model_path + ": mj_makeData failed (out of memory?)");
  reset();
}

void World::reset() {
  mjModel* m = model_.get();
  mjData* d = data_.get();
  if (keyframe_ >= 0) {
    mj_resetDataKeyframe(m, d, keyframe_);
  } else {
    mj_resetData(m, d);
  }
  mj_forward(m, d);
  // warnings raised before (or by) the reset are not this run's: start counting afresh
  for (int i = 0; i < mjNWARNING; ++i) warning_seen_[i] = d->warning[i].number;
}

void World::checkWarnings() {
  const mjData* d = data_.get();
  for (int i = 0; i < mjNWARNING; ++i) {
    if (d->warning[i].number > warning_seen_[i]) {
      warning_seen_[i] = d->warning[i].number;
      char message[256];
      std::snprintf(message, sizeof(message),
                    "%s: MuJoCo warning %s at t = %.6f s (info %d, %d so far)",
                    config_.model_path.c_str(), warningName(i), d->time, d->warning[i].lastinfo,
                    d->warning[i].number);
      throw MujocoWarningError(i, d->time, d->warning[i].lastinfo, message);
    }
  }
}

void World::stepPositionsVelocities() {
  mj_step1(model_.get(), data_.get());
  checkWarnings();
}

void World::stepAccelerationsIntegrate() {
  mj_step2(model_.get(), data_.get());
  checkWarnings();
}

void World::step() {
  stepPositionsVelocities();
  stepAccelerationsIntegrate();
}

int World::objectId(int type, const std::string& name, const char* what) const {
  const int id = mj_name2id(model_.get(), type, name.c_str());
  if (id < 0) {
    throw std::invalid_argument(config_.model_path + ": expected a " + what + " named '" + name +
                                "', the model has none");
  }
  return id;
}

int World::bodyId(const std::string& name) const {
  return objectId(mjOBJ_BODY, name, "body");
}
int World::siteId(const std::string& name) const {
  return objectId(mjOBJ_SITE, name, "site");
}
int World::geomId(const std::string& name) const {
  return objectId(mjOBJ_GEOM, name, "geom");
}
int World::sensorAddress(const std::string& name) const {
  return model_->sensor_adr[objectId(mjOBJ_SENSOR, name, "sensor")];
}

}  // namespace ow::sim

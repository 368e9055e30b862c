#include "ow/scenarios/scenario_spec.hpp"

#include "ow/scenarios/scenario_loader.hpp"

namespace ow::scenarios {

void setImpulse(Push& push, const Eigen::Vector3d& impulse_ns) {
  push.force = impulse_ns / push.duration;
}

ow::RobotPipelineConfig defaultRobotConfig() {
  ow::RobotPipelineConfig c;
  c.comm.estimator.nominal_com_height = kHumanoidComHeight;
  return c;
}

ComEstimatorConfig toEstimatorConfig(const ScenarioSpec& spec) {
  ComEstimatorConfig c = spec.robot.comm.estimator;
  c.nominal_period = spec.control_period_s;
  const std::string error = c.validate();
  if (!error.empty()) {
    throw ScenarioError((spec.source_path.empty() ? spec.name : spec.source_path.string()) +
                        ": estimator: " + error);
  }
  return c;
}

ComEstimatorConfig toCommandedEstimatorConfig(const ScenarioSpec& spec) {
  ComEstimatorConfig c = toEstimatorConfig(spec);
  c.use_imu = spec.robot.comm.commanded_uses_imu;
  return c;
}

namespace {

/// `written` (a path of the scenario's `key`): as is when absolute, else next to the scenario
/// file if it exists there, else under `repo_root`; throws ScenarioError at `location`.
std::filesystem::path resolveFile(const ScenarioSpec& spec, const std::string& written,
                                  const std::string& key, const std::string& location,
                                  const char* what, const std::filesystem::path& repo_root) {
  namespace fs = std::filesystem;
  const fs::path file(written);
  std::vector<fs::path> tried;
  if (file.is_absolute()) {
    tried.push_back(file);
  } else {
    // next to the scenario file first, then the repository root
    if (!spec.source_path.empty()) tried.push_back(spec.source_path.parent_path() / file);
    tried.push_back(repo_root / file);
  }
  for (const fs::path& p : tried) {
    if (fs::is_regular_file(p)) return p;
  }
  std::string list;
  for (const fs::path& p : tried) list += (list.empty() ? "" : ", ") + p.string();
  throw ScenarioError(location + ": " + key + ": expected an existing " + what + ", got " +
                      written + " (tried " + list + ")");
}

}  // namespace

RobotDescriptionFile resolveRobot(const ScenarioSpec& spec,
                                  const std::filesystem::path& repo_root) {
  RobotDescriptionFile robot = loadRobotDescriptionFile(resolveFile(
      spec, spec.robot_file, "robot", spec.robot_location, "robot description file", repo_root));
  if (!spec.model.empty()) {
    // the scenario's model replaces the description's: absolute, so modelPath() keeps it
    robot.model =
        std::filesystem::absolute(
            resolveFile(spec, spec.model, "model", spec.model_location, "MJCF file", repo_root))
            .string();
    robot.locations["model"] = spec.model_location;
  }
  if (!std::filesystem::is_regular_file(robot.modelPath())) {
    throw ScenarioError(robot.where("model") + ": model: expected an existing MJCF file, got " +
                        robot.modelPath().string());
  }
  return robot;
}

std::filesystem::path resolveModelPath(const ScenarioSpec& spec,
                                       const std::filesystem::path& repo_root) {
  return resolveRobot(spec, repo_root).modelPath();
}

const std::vector<std::pair<std::string, FaultType>>& faultTypeNames() {
  static const std::vector<std::pair<std::string, FaultType>> names = {
      {"imu_dropout", FaultType::kImuDropout},
      {"gyro_bias_step", FaultType::kGyroBiasStep},
      {"encoder_glitch", FaultType::kEncoderGlitch},
      {"gyro_spike", FaultType::kGyroSpike},
      {"accel_spike", FaultType::kAccelSpike},
      {"accel_clipping", FaultType::kAccelClipping},
      {"accel_bit_flip", FaultType::kAccelBitFlip},
      {"gyro_bit_flip", FaultType::kGyroBitFlip},
      {"quat_bit_flip", FaultType::kQuatBitFlip},
      {"encoder_stuck", FaultType::kEncoderStuck},
      {"ft_dropout", FaultType::kFtDropout},
      {"ft_saturation", FaultType::kFtSaturation},
      {"stamp_jitter", FaultType::kStampJitter},
      {"stamp_repeat", FaultType::kStampRepeat},
      {"stamp_jump", FaultType::kStampJump},
      {"kinematics_late", FaultType::kKinematicsLate}};
  return names;
}

const char* toString(FaultType type) {
  for (const auto& [name, t] : faultTypeNames()) {
    if (t == type) return name.c_str();
  }
  return "?";
}

const char* toString(ExpectOp op) {
  switch (op) {
    case ExpectOp::kMax:
      return "max";
    case ExpectOp::kMin:
      return "min";
    case ExpectOp::kEquals:
      return "eq";
    case ExpectOp::kMeanMax:
      return "mean_max";
    case ExpectOp::kMeanMin:
      return "mean_min";
  }
  return "?";
}

const char* toString(BaseOrientation source) {
  switch (source) {
    case BaseOrientation::kImu:
      return "imu";
    case BaseOrientation::kFused:
      return "fused";
    case BaseOrientation::kStanceFoot:
      break;
  }
  return "stance_foot";
}

}  // namespace ow::scenarios

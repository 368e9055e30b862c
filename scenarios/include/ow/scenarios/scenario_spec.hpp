// A push-recovery scenario as plain data: what the YAML file says, defaults filled in, SI units.
// Where a section maps onto a configuration of the harness or the robot side, the spec holds that
// struct itself (ow::sim::ControllerConfig, ow::sim::Push, the sensor configs, SensorFault,
// ow::RobotPipelineConfig), so toHarnessConfig() (runner.hpp) only assembles; the rest is
// scenario-level (metric windows, expectations, sweep, model mismatch, provenance). The schema
// (every key, type, default and range) is the loader's tables, scenario_schema.hpp, which
// docs/scenarios.md shows. Body, joint and link names are checked later by the harness.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ow/estimator/com_estimator_config.hpp"
#include "ow/robot/robot_pipeline.hpp"
#include "ow/scenarios/footsteps.hpp"
#include "ow/scenarios/robot_description.hpp"
#include "ow/scenarios/step_recovery.hpp"
#include "ow/sim/controller.hpp"
#include "ow/sim/harness.hpp"
#include "ow/sim/push.hpp"
#include "ow/sim/sensors/encoder_model.hpp"
#include "ow/sim/sensors/force_torque_model.hpp"
#include "ow/sim/sensors/imu_presets.hpp"
#include "ow/sim/walking_controller.hpp"

namespace ow::scenarios {

/// Which DCM the balancer is fed with: the harness's own type (true, estimated, raw); its names
/// come from ow::sim::toString.
using DcmSource = ow::sim::DcmSource;

/// Initial state of the robot: a keyframe of the MJCF, then joint overrides.
struct InitialPosture {
  /// keyframe name in the MJCF; "" = the robot description's nominal posture
  std::string keyframe;
  /// joint name → angle (rad), applied on top of the keyframe
  std::map<std::string, double> joints;
};

/// One external push (YAML pushes[i]): a constant force in W on a body during [start, start +
/// duration); impulse_ns gives the force as impulse / duration (setImpulse).
using Push = ow::sim::Push;

/// Sets the force of `push` to J / push.duration for the impulse J in W (N·s): how the loader
/// reads impulse_ns and how a sweep varies a push.
void setImpulse(Push& push, const Eigen::Vector3d& impulse_ns);

/// IMU (YAML sensors.imu): a preset of sim/sensors/imu_presets.hpp with the scenario's overrides
/// written into its configuration.
struct ImuSpec {
  /// bmi088 | mpu6050 | ideal
  std::string preset = "bmi088";
  /// what the harness gets: the preset's values, then the scenario's overrides
  ow::sim::ImuConfig config = ow::sim::imu_presets::bmi088();
};

/// Joint encoders (YAML sensors.encoders): a preset of sim/sensors/encoder_model.hpp with the
/// scenario's overrides.
struct EncoderSpec {
  /// icub_aea_12bit | absolute_19bit | ideal
  std::string preset = "icub_aea_12bit";
  ow::sim::EncoderConfig config = ow::sim::encoder_presets::icubAea12bit();
};

/// Ankle force/torque sensors (YAML sensors.ft): a preset of sim/sensors/force_torque_model.hpp.
struct ForceTorqueSpec {
  /// ati_axia80_m20 | ideal
  std::string preset = "ati_axia80_m20";
  ow::sim::ForceTorqueConfig config = ow::sim::ft_presets::atiAxia80M20();
};

/// Kinds of injected sensor fault (YAML imu_dropout, gyro_bias_step, encoder_glitch, …).
using FaultType = ow::sim::SensorFault::Type;

/// Sensor models of the run.
struct SensorsSpec {
  ImuSpec imu;
  EncoderSpec encoders;
  ForceTorqueSpec ft;
  /// injected faults (YAML sensors.faults[i]); a gyro_bias_step or stamp_jump without duration_s
  /// lasts to the end (duration infinity), a spike or bit flip one tick (duration 0)
  std::vector<ow::sim::SensorFault> faults;
};

/// The project humanoid's standing CoM height (m, models/README.md): what a ScenarioSpec holds
/// in estimator.nominal_com_height before toHarnessConfig() replaces it with the robot
/// description's (unless the scenario sets it); the library's 0.85 m default is a generic
/// humanoid's.
inline constexpr double kHumanoidComHeight = 0.870;

/// Where the real robot's leg odometry takes the base orientation from (YAML: stance_foot, imu,
/// fused).
using BaseOrientation = ow::BaseOrientationSource;

/// The robot side's settings of a scenario before the YAML: the library's, with the estimators'
/// nominal_com_height = kHumanoidComHeight.
ow::RobotPipelineConfig defaultRobotConfig();

/// What the robot-side model (the estimator's kinematics) gets wrong; the world is unchanged.
struct ModelMismatchSpec {
  /// link name → mass factor, applied first
  std::map<std::string, double> link_mass_scale;
  /// relative standard deviation of a Gaussian factor 1 + N(0, σ²) on every link mass, second
  double mass_noise_rel = 0.0;
  /// the robot-side model's whole-body CoM moved by this vector (m, in com_shift_link's frame)
  /// by moving that link's CoM by com_shift · M / m_link, applied last
  Eigen::Vector3d com_shift = Eigen::Vector3d::Zero();
  std::string com_shift_link = "torso";
  /// seed of that noise (default: the scenario seed)
  std::uint64_t seed = 1;
};

/// Comparison of an expectation. kMax, kMin and kEquals gate every run (in `owcomm check`: every
/// seed, so the worst); kMeanMax and kMeanMin gate the mean over the seeds `owcomm check` runs,
/// and a single run (`owcomm run`, a sweep point) leaves them out.
enum class ExpectOp {
  kMax,      ///< pass iff value <= threshold
  kMin,      ///< pass iff value >= threshold
  kEquals,   ///< pass iff value == threshold (booleans as 0/1, e.g. fell)
  kMeanMax,  ///< pass iff the mean over the seeds <= threshold
  kMeanMin,  ///< pass iff the mean over the seeds >= threshold
};

/// true for the comparisons of the mean over seeds (kMeanMax, kMeanMin).
constexpr bool isMeanOp(ExpectOp op) noexcept {
  return op == ExpectOp::kMeanMax || op == ExpectOp::kMeanMin;
}

/// One threshold on a metric of summary.json.
struct Expectation {
  /// metric name (one of metricNames() in metrics.hpp)
  std::string metric;
  ExpectOp op = ExpectOp::kMax;
  double threshold = 0.0;
};

/// A sweep: bisect the largest recoverable impulse of one push along a fixed direction.
struct SweepSpec {
  /// index into pushes of the push whose impulse is swept
  int push = 0;
  /// direction of the impulse in W (normalized by the loader)
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
  /// bracket of the impulse magnitude (N·s): min_ns must be recovered, max_ns need not be
  double min_ns = 0.0;
  double max_ns = 100.0;
  /// stop when the bracket is narrower than this (N·s)
  double resolution_ns = 1.0;
};

/// A walk (YAML walk): footsteps of a WalkGenerator from the keyframe's stance, their DCM plan,
/// and the walking controller's gains (HarnessConfig: Harness::setWalk).
struct WalkSpec {
  /// steps, stride, width, step_time, double_support_time, initial_double_support_time, turn,
  /// lateral (docs/walking.md)
  ow::walking::WalkGenerator generator;
  /// simulation time the plan starts (s)
  double start_s = 0.5;
  /// double support after the last footstep (s)
  double final_double_support_s = 0.6;
  /// the walking controller's gains
  ow::sim::WalkingConfig controller;
};

/// A whole scenario.
struct ScenarioSpec {
  /// short name (default: the file name without extension)
  std::string name;
  /// one sentence for reports
  std::string description;
  /// robot description file as written (robots/*.yaml); see resolveRobot()
  std::string robot_file = "robots/owcomm_humanoid.yaml";
  /// MJCF path as written, replacing the robot description's model ("" = the description's);
  /// see resolveModelPath()
  std::string model;
  /// run length (s)
  double duration_s = 5.0;
  /// physics step (s)
  double timestep_s = 0.001;
  /// control (estimator and balancer) period (s); the harness runs control at the physics rate, so
  /// it must equal the timestep (the key exists so a scenario can say so explicitly)
  double control_period_s = 0.001;
  /// metrics (RMS, max, lag) use samples with t >= settle_s (s)
  double settle_s = 0.5;
  /// lag search range ±max_lag_s (s)
  double max_lag_s = 0.1;
  InitialPosture initial;
  /// YAML controller.dcm_source: the DCM fed back to the balancer (HarnessConfig::dcm_source)
  DcmSource dcm_source = DcmSource::kEstimated;
  /// the rest of YAML controller: the balancer's gains (dcm_time_constant is the harness's)
  ow::sim::ControllerConfig controller;
  std::vector<Push> pushes;
  SensorsSpec sensors;
  /// the robot side: YAML fkm sets base_orientation, attitude and contacts, YAML estimator sets
  /// comm (comm.estimator.nominal_period is set from the control period by toEstimatorConfig)
  ow::RobotPipelineConfig robot = defaultRobotConfig();
  ModelMismatchSpec model_mismatch;
  /// cut-off of the low-pass baseline's Butterworth filter (Hz)
  double lpf_cutoff_hz = 5.0;
  /// order of that filter (only 2 is implemented)
  int lpf_order = 2;
  /// master seed of every random stream of the run
  std::uint64_t seed = 1;
  /// thresholds checked after the run, in file order
  std::vector<Expectation> expect;
  /// `owcomm check` runs the scenario on seeds 1..check_seeds when it is above 1 (every seed's
  /// expectations must hold), else once at `seed`
  int check_seeds = 1;
  /// present iff the scenario is a sweep
  std::optional<SweepSpec> sweep;
  /// present iff the robot walks (walking controller instead of the balancer)
  std::optional<WalkSpec> walk;
  /// present iff the standing robot steps when the ICP leaves its support (step_recovery.hpp)
  std::optional<ow::walking::SteppingSpec> stepping;

  // provenance (filled by the loader)
  /// the scenario file, empty for a string
  std::filesystem::path source_path;
  /// "FILE:LINE:COLUMN" of the robot and model keys (or the source name when the default is used)
  std::string robot_location;
  std::string model_location;
  /// the scenario sets estimator.nominal_com_height (else the robot description's CoM height)
  bool nominal_com_height_given = false;
  /// the --set overrides applied, in order
  std::vector<std::string> overrides;
};

/// The real-robot estimator settings of `spec`: spec.robot.comm.estimator with nominal_period set
/// to the control period; throws ScenarioError (scenario_loader.hpp) if
/// ComEstimatorConfig::validate() complains.
ComEstimatorConfig toEstimatorConfig(const ScenarioSpec& spec);

/// The commanded-robot estimator settings: as toEstimatorConfig() with use_imu =
/// robot.comm.commanded_uses_imu.
ComEstimatorConfig toCommandedEstimatorConfig(const ScenarioSpec& spec);

/// The robot description of `spec`: the `robot` file (an absolute path as is; a relative one next
/// to the scenario file if that file exists, otherwise under `repo_root`), loaded, with its model
/// replaced by the scenario's `model` when set (resolved the same way). Throws ScenarioError at
/// the robot or model key if a file does not exist, or at the description's malformed key.
RobotDescriptionFile resolveRobot(const ScenarioSpec& spec, const std::filesystem::path& repo_root);

/// The MJCF file of `spec`: resolveRobot(spec, repo_root).modelPath().
std::filesystem::path resolveModelPath(const ScenarioSpec& spec,
                                       const std::filesystem::path& repo_root);

/// Every fault type with its YAML spelling ("imu_dropout", "gyro_bias_step", …), in the order
/// the docs and the errors list them.
const std::vector<std::pair<std::string, FaultType>>& faultTypeNames();
/// YAML spelling of a fault type ("imu_dropout", "gyro_bias_step", "encoder_glitch", …).
const char* toString(FaultType type);
/// Spelling of an expectation op in summary.json ("max", "min", "eq").
const char* toString(ExpectOp op);
/// YAML spelling of a base-orientation source ("stance_foot", "imu").
const char* toString(BaseOrientation source);

}  // namespace ow::scenarios

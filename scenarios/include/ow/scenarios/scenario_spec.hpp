// A push-recovery scenario as plain data: what the YAML file says, defaults filled in, SI units.
// docs/scenarios.md is the schema (every key, type, default and range); the loader is in
// scenario_loader.hpp. Nothing here knows MuJoCo: body, joint and link names are checked later by
// the harness against the model.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ow/estimator/com_estimator_config.hpp"
#include "ow/robot/robot_pipeline.hpp"
#include "ow/sim/controller.hpp"

namespace ow::scenarios {

/// Which DCM the balancer is fed with: the harness's own type (true, estimated, raw); its names
/// come from ow::sim::toString.
using DcmSource = ow::sim::DcmSource;

/// Joint PD gains of one limb group, torque = kp (q_ref − q) − kd q̇.
struct JointGains {
  /// stiffness (N·m/rad)
  double kp = 0.0;
  /// damping (N·m·s/rad)
  double kd = 0.0;
};

/// Initial state of the robot: a keyframe of the MJCF, then joint overrides.
struct InitialPosture {
  /// keyframe name in the MJCF
  std::string keyframe = "stand";
  /// joint name → angle (rad), applied on top of the keyframe
  std::map<std::string, double> joints;
};

/// The balance controller (DCM feedback plus joint PD), the fields of ow::sim::ControllerConfig
/// a scenario may set (defaults: the harness's).
struct ControllerSpec {
  /// DCM fed back to the balancer
  DcmSource dcm_source = DcmSource::kEstimated;
  /// DCM feedback gain k (1/s): the DCM error decays as ξ̇ = −k (ξ − ξ_ref); 0 = posture PD only
  double dcm_gain = 3.0;
  /// hip strategy: torso pitch torque per N·m of CoP demand beyond the feet (1); 0 = ankle only
  double hip_gain = 0.0;
  /// the desired CoP is kept this far inside the feet's rectangle (m)
  double cop_margin = 0.015;
  /// first-order low-pass on the encoder velocities of the D terms (Hz)
  double velocity_cutoff_hz = 20.0;
  /// posture PD gains of the hip, knee and torso joints
  JointGains legs{3000.0, 50.0};
  /// posture PD gains of the ankle joints
  JointGains ankles{3000.0, 50.0};
  /// posture PD gains of the arm joints
  JointGains arms{100.0, 2.0};
};

/// One external push: a constant force on a body during [start_s, start_s + duration_s).
struct PushSpec {
  /// body the force acts on (MJCF body name, checked by the harness)
  std::string body = "pelvis";
  /// point of application in the body frame (m)
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  /// start time (s)
  double start_s = 0.0;
  /// duration (s)
  double duration_s = 0.1;
  /// force in the world frame W (N); from impulse_ns / duration_s when the file gave an impulse
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();
  /// true if the file gave impulse_ns (reports print the impulse then)
  bool given_as_impulse = false;

  /// Impulse J = F·duration in W (N·s).
  Eigen::Vector3d impulse() const { return force_n * duration_s; }
  /// Sets the force to J / duration_s (for sweeps); J in W (N·s).
  void setImpulse(const Eigen::Vector3d& impulse_ns) {
    force_n = impulse_ns / duration_s;
    given_as_impulse = true;
  }
};

/// IMU: a preset of sim/sensors/imu_presets.hpp plus optional overrides (unset = preset value).
struct ImuSpec {
  /// bmi088 | mpu6050 | ideal
  std::string preset = "bmi088";
  /// accelerometer white-noise density (m/s²/√Hz)
  std::optional<double> accel_noise_density;
  /// accelerometer bias random walk (m/s³/√Hz)
  std::optional<double> accel_bias_random_walk;
  /// gyro white-noise density (rad/s/√Hz)
  std::optional<double> gyro_noise_density;
  /// gyro bias random walk (rad/s²/√Hz)
  std::optional<double> gyro_bias_random_walk;
  /// known accelerometer bias added to the drawn one, in the IMU frame I (m/s²)
  std::optional<Eigen::Vector3d> accel_constant_bias;
  /// known gyro bias added to the drawn one, in I (rad/s)
  std::optional<Eigen::Vector3d> gyro_constant_bias;
  /// output data rate (Hz), at most the physics rate
  std::optional<double> rate_hz;
  /// delivery delay (physics steps)
  std::optional<int> latency_steps;
};

/// Joint encoders: a preset of sim/sensors/encoder_model.hpp plus optional overrides.
struct EncoderSpec {
  /// icub_aea_12bit | absolute_19bit | ideal
  std::string preset = "icub_aea_12bit";
  /// resolution (bits per revolution; 0 = no quantization)
  std::optional<int> bits;
  /// additive white noise on the angle (rad)
  std::optional<double> noise_rad;
  /// first-order low-pass on the finite-difference velocity (Hz; 0 = off)
  std::optional<double> velocity_filter_cutoff_hz;
  /// output rate (Hz), at most the physics rate
  std::optional<double> rate_hz;
  /// delivery delay (physics steps)
  std::optional<int> latency_steps;
};

/// Ankle force/torque sensors: a preset of sim/sensors/force_torque_model.hpp.
struct ForceTorqueSpec {
  /// ati_axia80_m20 | ideal
  std::string preset = "ati_axia80_m20";
};

/// Kinds of injected sensor fault.
enum class FaultType {
  kImuDropout,     ///< the IMU delivers no fresh sample during the window
  kGyroBiasStep,   ///< a gyro bias of `magnitude` (rad/s) on `axis` appears at start_s
  kEncoderGlitch,  ///< `magnitude` (rad) is added to the reading of `joint` during the window
};

/// One injected sensor fault, active during [start_s, start_s + duration_s).
struct FaultSpec {
  FaultType type = FaultType::kImuDropout;
  /// start time (s)
  double start_s = 0.0;
  /// duration (s); infinity = until the end of the run (default of gyro_bias_step, others 0.1)
  double duration_s = 0.1;
  /// size of the fault: rad/s for gyro_bias_step, rad for encoder_glitch, unused for imu_dropout
  double magnitude = 0.0;
  /// IMU-frame axis of a gyro_bias_step: 0 = x, 1 = y, 2 = z
  int axis = 0;
  /// joint of an encoder_glitch (MJCF joint name, checked by the harness)
  std::string joint;
};

/// Sensor models of the run.
struct SensorsSpec {
  ImuSpec imu;
  EncoderSpec encoders;
  ForceTorqueSpec ft;
  std::vector<FaultSpec> faults;
};

/// The project humanoid's standing CoM height (m, models/README.md): the scenario default of
/// estimator.nominal_com_height, so b = √(Δz/g) matches the default model (the library's 0.85 m
/// default is a generic humanoid's).
inline constexpr double kHumanoidComHeight = 0.870;

/// Estimator settings: the YAML keys are the member names of ow::ComEstimatorConfig.
struct EstimatorSpec {
  /// the real-robot estimator's settings; nominal_period is set from the control period, and
  /// nominal_com_height defaults to kHumanoidComHeight
  ComEstimatorConfig config = [] {
    ComEstimatorConfig c;
    c.nominal_com_height = kHumanoidComHeight;
    return c;
  }();
  /// does the commanded-robot instance use the IMU too (default: kinematics only)
  bool commanded_uses_imu = false;
};

/// Where the real robot's leg odometry takes the base orientation from (YAML: stance_foot, imu,
/// fused).
using BaseOrientation = ow::BaseOrientationSource;

/// Robot-side forward kinematics settings.
struct FkmSpec {
  BaseOrientation base_orientation = BaseOrientation::kFused;
  /// kFused: standard deviation of the stance foot's orientation as the attitude filter takes it
  /// (rad) and how far inside the sole its CoP must be for the foot to count as flat (m)
  double kinematic_orientation_stddev = ow::BaseAttitudeConfig{}.kinematic_orientation_stddev;
  double cop_edge_margin = ow::ContactConfig{}.cop_edge_margin;
  /// kFused: sole compliance about the foot's x and y axes (rad/(N·m)) and the time constant (s)
  /// its tilt settles with
  Eigen::Vector2d sole_compliance = ow::ContactConfig{}.sole_compliance;
  double sole_time_constant_s = ow::ContactConfig{}.sole_time_constant;
};

/// What the robot-side model (the estimator's kinematics) gets wrong; the world is unchanged.
struct ModelMismatchSpec {
  /// link name → mass factor, applied first
  std::map<std::string, double> link_mass_scale;
  /// relative standard deviation of a Gaussian factor 1 + N(0, σ²) on every link mass, second
  double mass_noise_rel = 0.0;
  /// seed of that noise (default: the scenario seed)
  std::uint64_t seed = 1;
};

/// Comparison of an expectation.
enum class ExpectOp {
  kMax,     ///< pass iff value <= threshold
  kMin,     ///< pass iff value >= threshold
  kEquals,  ///< pass iff value == threshold (booleans as 0/1, e.g. fell)
};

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

/// A whole scenario.
struct ScenarioSpec {
  /// short name (default: the file name without extension)
  std::string name;
  /// one sentence for reports
  std::string description;
  /// MJCF path as written; see resolveModelPath()
  std::string model = "models/owcomm_humanoid.xml";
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
  ControllerSpec controller;
  std::vector<PushSpec> pushes;
  SensorsSpec sensors;
  EstimatorSpec estimator;
  FkmSpec fkm;
  ModelMismatchSpec model_mismatch;
  /// cut-off of the low-pass baseline's Butterworth filter (Hz)
  double lpf_cutoff_hz = 5.0;
  /// order of that filter (only 2 is implemented)
  int lpf_order = 2;
  /// master seed of every random stream of the run
  std::uint64_t seed = 1;
  /// thresholds checked after the run, in file order
  std::vector<Expectation> expect;
  /// present iff the scenario is a sweep
  std::optional<SweepSpec> sweep;

  // provenance (filled by the loader)
  /// the scenario file, empty for a string
  std::filesystem::path source_path;
  /// "FILE:LINE:COLUMN" of the model key (or the source name when the default is used)
  std::string model_location;
  /// the --set overrides applied, in order
  std::vector<std::string> overrides;
};

/// The real-robot estimator settings of `spec`: spec.estimator.config with nominal_period set to
/// the control period; throws ScenarioError (scenario_loader.hpp) if ComEstimatorConfig::validate()
/// complains.
ComEstimatorConfig toEstimatorConfig(const ScenarioSpec& spec);

/// The commanded-robot estimator settings: as toEstimatorConfig() with use_imu =
/// estimator.commanded_uses_imu.
ComEstimatorConfig toCommandedEstimatorConfig(const ScenarioSpec& spec);

/// The MJCF file of `spec`: an absolute model path as is; a relative one next to the scenario file
/// if that file exists, otherwise under `repo_root`; throws ScenarioError (at the model key) if the
/// result does not exist.
std::filesystem::path resolveModelPath(const ScenarioSpec& spec,
                                       const std::filesystem::path& repo_root);

/// YAML spelling of a fault type ("imu_dropout", "gyro_bias_step", "encoder_glitch").
const char* toString(FaultType type);
/// Spelling of an expectation op in summary.json ("max", "min", "eq").
const char* toString(ExpectOp op);
/// YAML spelling of a base-orientation source ("stance_foot", "imu").
const char* toString(BaseOrientation source);

}  // namespace ow::scenarios

// The harness: MuJoCo world + ground truth + synthetic sensors + the robot side (ow::robot:
// contacts, attitude, leg odometry, both CoMMs) + balance controller + pushes, stepped one physics
// tick at a time. It only wires them: every estimation policy lives in the robot side. No I/O:
// results go to the caller.
//
// One tick at time t (physics rate = control rate):
//   mj_step1 (positions/velocities at t) → pushes at t → mj_step2 (accelerations at t with the
//   torques computed on the previous tick, integration to t + dt) → ground truth at t → IMU,
//   encoders, ankle F/T sample at t (faults injected) → RobotPipeline (real: encoders, IMU, F/T;
//   commanded: q_cmd) → controller → torques for the next tick.
// The controller therefore acts with one physics step (1 ms) of latency, like a real control loop.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ow/estimator/kinematics/kinematics.hpp"
#include "ow/robot/robot_pipeline.hpp"
#include "ow/sim/controller.hpp"
#include "ow/sim/fault_injector.hpp"
#include "ow/sim/gravity_feedforward.hpp"
#include "ow/sim/ground_truth.hpp"
#include "ow/sim/push.hpp"
#include "ow/sim/robot_spec.hpp"
#include "ow/sim/sensors/sensors.hpp"
#include "ow/sim/walking_controller.hpp"
#include "ow/sim/world.hpp"

namespace ow::sim {

/// Everything that defines a run. defaultHarnessConfig() fills the project humanoid's values.
struct HarnessConfig {
  /// MJCF of the world (OWCOMM_HUMANOID_MJCF) and URDF of the robot side (OWCOMM_HUMANOID_URDF)
  std::string model_path;
  std::string urdf_path;
  /// which bodies, geoms, sites, sensors and joints of the model play which part
  RobotSpec robot_spec;
  /// what the robot description adds to the model before it is compiled
  std::vector<ow::models::MjcfEdit> model_edits;
  /// physics and control period (s)
  double timestep = 1e-3;
  /// run length for run() (s)
  double duration = 10.0;
  /// scenario seed; every sensor's noise stream derives from it (streamSeed)
  std::uint64_t seed = 1;
  /// DCM fed to the balance controller
  DcmSource dcm_source = DcmSource::kEstimated;
  /// controller gains; dcm_time_constant is overwritten with the estimator's b
  ControllerConfig controller;
  /// pushes of the run
  std::vector<Push> pushes;
  /// sensor models
  ImuConfig imu = imu_presets::bmi088();
  EncoderConfig encoders = encoder_presets::icubAea12bit();
  ForceTorqueConfig force_torque = ft_presets::atiAxia80M20();
  /// the robot side: base orientation source, fused attitude, contacts, both CoMMs
  /// (robot.comm.estimator.nominal_com_height sets b = √(Δz/g) for the truth DCM too). The
  /// joint noise variances are derived from `encoders` (the sensor model is the truth of it)
  ow::RobotPipelineConfig robot;
  /// sensor faults of the real robot
  std::vector<SensorFault> faults;
  /// the robot-side model; when set it replaces loading urdf_path (e.g. with perturbed masses)
  std::shared_ptr<const ow::RobotModel> robot_model;
  /// the robot-side model is not the world's (masses or CoMs changed): record its CoM error at the
  /// true state every tick (StepRecord::model_com_offset; a kinematics pass per tick, so only
  /// then: the world's own URDF agrees with MuJoCo to rounding, MujocoAgreement)
  bool model_differs = false;
  /// MJCF keyframe the world starts from, then joint angles (rad) set on top of it by joint name
  std::string keyframe = "stand";
  std::map<std::string, double> initial_joints;
  /// fall: pelvis below this height (m) or tilted more than fall_tilt (rad)
  double fall_height = 0.5;
  double fall_tilt = 0.7853981633974483;
  /// run() stops at the first fallen step
  bool stop_on_fall = true;
  /// RunSummary::max_com_drift is measured from the true CoM at this time (s): the first
  /// ~0.5 s the soft contact and the PD settle under the robot's weight by ~4 mm
  double drift_reference_time = 1.0;
};

/// Project defaults: the given model files, BMI088 / 12-bit encoders / Axia80, estimator b from
/// the standing CoM height 0.870 m.
HarnessConfig defaultHarnessConfig(const std::string& mjcf_path, const std::string& urdf_path);

/// What the harness records at each tick. Frames W; units SI.
struct StepRecord {
  /// time of the state (s)
  double t = 0.0;
  /// ground truth at t
  GroundTruth truth;
  /// real-robot CoMM: CoM position, velocity, DCM (m, m/s, m), CoM position and DCM covariances
  /// (m²)
  Eigen::Vector3d est_com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d est_com_covariance = Eigen::Matrix3d::Zero();
  /// {left, right} foot link origins: the robot side's (its kinematics, so its odometry's drift)
  /// and MuJoCo's (m, W), and the robot side's F/T normal loads (N, 0 while unloaded)
  std::array<Eigen::Vector3d, 2> est_feet{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::array<Eigen::Vector3d, 2> true_feet{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::array<double, 2> foot_load{};
  Eigen::Vector3d est_com_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d est_dcm = Eigen::Vector3d::Zero();
  Eigen::Matrix3d est_dcm_covariance = Eigen::Matrix3d::Zero();
  /// raw kinematics (FKM with finite-difference encoder velocities): CoM, velocity, DCM
  Eigen::Vector3d raw_com = Eigen::Vector3d::Zero();
  Eigen::Vector3d raw_com_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d raw_dcm = Eigen::Vector3d::Zero();
  /// commanded-robot CoMM: CoM, velocity, DCM and DCM covariance
  Eigen::Vector3d cmd_com = Eigen::Vector3d::Zero();
  Eigen::Vector3d cmd_com_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d cmd_dcm = Eigen::Vector3d::Zero();
  Eigen::Matrix3d cmd_dcm_covariance = Eigen::Matrix3d::Zero();
  /// CoMM update status bits (ow::UpdateStatus::bits()) of the real and commanded estimators
  std::uint32_t real_status = 0;
  std::uint32_t commanded_status = 0;
  /// robot-side pipeline status bits (ow::RobotStatus::bits())
  std::uint32_t robot_status = 0;
  /// the real robot's CoM offset: estimated by the robot side (δ̂, m) with its variances (m²), and
  /// the true one, what the robot-side model gets wrong at the true state: the true CoM minus the
  /// robot-side model's CoM at the true joint angles and pelvis pose (x, y in W; 0 unless
  /// HarnessConfig::model_differs)
  Eigen::Vector2d est_com_offset = Eigen::Vector2d::Zero();
  Eigen::Vector2d est_com_offset_variance = Eigen::Vector2d::Zero();
  Eigen::Vector2d model_com_offset = Eigen::Vector2d::Zero();
  /// DCM the controller used (m) and its desired / clamped CoP (x, y, m)
  Eigen::Vector3d controller_dcm = Eigen::Vector3d::Zero();
  Eigen::Vector2d cop_desired = Eigen::Vector2d::Zero();
  Eigen::Vector2d cop_clamped = Eigen::Vector2d::Zero();
  /// the walking controller's reference DCM ξ_ref (m, W): the walk's plan or the recovery step's;
  /// NaN while the balancer stands (no walk tracked)
  Eigen::Vector3d plan_dcm = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  /// total push force applied during this tick (N, W)
  Eigen::Vector3d push_force = Eigen::Vector3d::Zero();
  /// fused attitude: the stance foot's orientation corrected it this tick (foot loaded, its CoP
  /// away from the sole's edges)
  bool stance_foot_flat = false;
  /// true once the robot has fallen (pelvis too low or too tilted)
  bool fell = false;
};

/// The leg of `model` from body `base` to body `foot` as a LegChain (leg_ik.hpp): each body's
/// offset from its parent, a hinge about its axis through its position. Throws
/// std::invalid_argument (naming `model_path` and the body) for a body with more than one joint
/// or a joint that is not a hinge, or more than 6 hinges.
LegChain legChain(const mjModel* model, int base, int foot, const std::string& model_path);

/// Summary of run().
struct RunSummary {
  /// ticks executed
  std::int64_t steps = 0;
  /// simulated time at the end (s)
  double end_time = 0.0;
  /// the robot fell (and at what time, s)
  bool fell = false;
  double fall_time = 0.0;
  /// largest horizontal distance of the true CoM from where it was at drift_reference_time (m)
  double max_com_drift = 0.0;
  /// horizontal distance the true CoM moved between t = 0 and drift_reference_time (m)
  double settling_shift = 0.0;
};

/// The harness of one run; build a new one per run (every random stream starts from the seed).
class Harness {
 public:
  /// Loads both models and builds every component; throws WorldLoadError, ow::ModelLoadError or
  /// std::invalid_argument naming what is wrong.
  explicit Harness(const HarnessConfig& config);
  ~Harness();
  Harness(const Harness&) = delete;
  Harness& operator=(const Harness&) = delete;

  /// One tick (see the file comment); returns the record of time t. Throws MujocoWarningError.
  const StepRecord& step();

  /// Steps until config.duration (or a fall, if stop_on_fall), handing each record to `on_step`
  /// (may be empty). Throws MujocoWarningError.
  RunSummary run(const std::function<void(const StepRecord&)>& on_step = {});

  /// latest record
  const StepRecord& record() const noexcept { return record_; }
  const HarnessConfig& config() const noexcept { return config_; }
  World& world() noexcept { return world_; }
  const World& world() const noexcept { return world_; }
  const BalanceController& controller() const noexcept { return *controller_; }
  /// Walks: from now on the walking controller tracks `source` (sampled at every tick's time)
  /// instead of the balancer holding the posture. Throws std::invalid_argument if the legs are
  /// not 6-DoF chains with intersecting hip and ankle axes (leg_ik.hpp).
  void setWalk(std::shared_ptr<const WalkReferenceSource> source, const WalkingConfig& config);
  /// The DCM and CoM the controllers are given: the configured source's (truth, estimate, raw)
  /// in the latest record; valid while the harness lives.
  struct ControllerFeedback {
    const Eigen::Vector3d* dcm;
    const Eigen::Vector3d* com;
  };
  ControllerFeedback controllerFeedback() const noexcept;
  /// the walking controller (null unless setWalk) and the reference of the latest tick
  const WalkingController* walkingController() const noexcept { return walking_.get(); }
  const WalkReference& walkReference() const noexcept { return walk_reference_; }
  /// the robot side: leg odometries (real, commanded), fused attitude, both CoMMs
  const ow::RobotPipeline& robotSide() const noexcept { return *pipeline_; }
  const ow::ComModule& comm() const noexcept { return pipeline_->comm(); }
  /// nominal DCM time constant b = √(nominal_com_height/g) (s): the controller's and the raw
  /// and low-pass baselines'; the truth and the estimate take theirs from the CoM height
  double dcmTimeConstant() const noexcept { return b_; }
  /// number of hinge joints (= actuators)
  int jointCount() const noexcept { return n_joints_; }

 private:
  // construction stages
  void applyInitialJoints();
  void mapJoints(Eigen::VectorXd& posture, Eigen::VectorXd& limits);
  void buildRobotSide();
  void mapFaults();
  // stages of step()
  void stepPhysics(double t);
  void sense(double t);
  void senseImu();
  void senseAnkles();
  void commandJoints(double dt);
  void recordRobotSide(const ow::RobotOutput& robot);
  void recordModelComOffset();
  void control(double dt);
  void controlWalking(double dt);
  // a controller's output into the actuators, the commanded joints and the record
  void actuate(const ControllerOutput& u);
  LegChains legChains() const;
  void detectFall();

  HarnessConfig config_;
  World world_;
  double b_ = 0.0;
  double cos_fall_tilt_ = 1.0;  // cos(config.fall_tilt), once
  int n_joints_ = 0;
  std::vector<std::string> joint_names_;
  std::vector<int> qpos_adr_;     // hinge i → qpos address
  std::vector<int> actuator_of_;  // hinge i → actuator id
  std::vector<double> gear_;      // hinge i → its motor's gear (ctrl = torque / gear)
  int imu_acc_ = -1, imu_gyro_ = -1, imu_quat_ = -1;
  std::array<int, 2> ft_force_{-1, -1}, ft_torque_{-1, -1};
  GroundTruthComputer truth_;
  PushSchedule pushes_;
  ImuModel imu_;
  JointEncoders encoders_;
  ForceTorqueModel ft_left_, ft_right_;
  std::shared_ptr<const ow::RobotModel> robot_;
  // the robot-side model at the true state, for StepRecord::model_com_offset
  std::unique_ptr<ow::JointIndexMap> model_joints_;
  std::unique_ptr<ow::KinematicsData> model_kinematics_;
  Eigen::VectorXd q_model_;
  std::unique_ptr<ow::RobotPipelineModel> robot_model_;
  std::unique_ptr<ow::RobotPipeline> pipeline_;
  ow::RobotInput input_;  // the robot side's input, sized once, refilled every tick
  std::unique_ptr<BalanceController> controller_;
  std::shared_ptr<const WalkReferenceSource> walk_source_;
  std::unique_ptr<WalkingController> walking_;
  WalkReference walk_reference_;
  std::unique_ptr<GravityFeedForward> gravity_;
  Eigen::VectorXd feedforward_;
  Eigen::VectorXd posture_, limits_;  // the hinges' start posture (rad) and torque limits (N m)
  Eigen::VectorXd q_true_, q_cmd_, q_cmd_prev_;
  std::array<Eigen::Vector3d, 2> ankle_anchor_{};
  std::array<int, 2> foot_body_{-1, -1};    // the feet's MuJoCo body ids
  std::unique_ptr<FaultInjector> faults_;   // the configured sensor faults
  Eigen::VectorXd q_sensed_;                // true angles with glitched / stuck joints
  Eigen::VectorXd q_control_, dq_control_;  // the encoders as the joint controllers read them
  bool first_tick_ = true;
  StepRecord record_;
};

}  // namespace ow::sim

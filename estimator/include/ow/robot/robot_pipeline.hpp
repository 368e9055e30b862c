// The robot side of the CoMM as one pipeline: what a humanoid's controller links to get its CoM,
// DCM and their covariances from its own sensors — joint encoders, an IMU, two ankle F/T sensors.
// It knows no simulator.
//
// Model/Data split (as Pinocchio's): a RobotPipelineModel is built once from the URDF model, a
// small robot description (feet, soles, F/T sensors, IMU link) and the settings; a RobotPipeline
// is the per-robot workspace, sized in its constructor. One tick, RobotPipeline::update():
//
//   screen      the stamp (not after the last one: the whole tick is rejected), the IMU channels,
//               the joints and the wrenches (non-finite: left out, flagged)
//   contacts    each foot's load, CoP, flat / rolling / unloaded from its ankle wrench, the sole's
//               compliance tilt, the stance weights
//   anchors     a foot that lands again is re-anchored where the kinematics put it (once the CoMM
//               accepted the last tick's kinematics), and levelled at its first flat tick
//   attitude    the fused base attitude propagated by the gyro (the legs' rate without one)
//   odometry    the real robot's base pose and CoM state anchored on the stance feet
//   correction  the fused attitude corrected by the flat stance foot and the IMU attitude
//   commanded   the commanded robot's CoM state from the commanded joints
//   CoMM        both CoM estimators (ow::ComModule): filtered CoM, DCM, covariances
//   offset      the real robot's CoM offset from the ankle CoP (ComOffsetEstimator), added to its
//               CoM and DCM
//
// update() is noexcept, allocates nothing and runs in bounded time; it returns a RobotStatus and
// never lets a NaN into its state.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ow/estimator/com_module.hpp"
#include "ow/estimator/kinematics/joint_index_map.hpp"
#include "ow/estimator/kinematics/robot_model.hpp"
#include "ow/robot/base_attitude.hpp"
#include "ow/robot/com_offset.hpp"
#include "ow/robot/contacts.hpp"
#include "ow/robot/leg_odometry.hpp"

namespace ow {

/// One foot of the robot description. Frames: F the foot link's frame (URDF), S the ankle F/T
/// sensor's frame, whose axes are F's.
struct FootDescription {
  /// URDF link of the foot
  std::string link;
  /// sole rectangle in F (m): x forward from x_min to x_max, y left from y_min to y_max, and the
  /// height z of the sole's bottom face
  double x_min = -0.09, x_max = 0.13, y_min = -0.06, y_max = 0.06, z = -0.08;
  /// origin of the F/T sensor frame S in F (m)
  Eigen::Vector3d F_p_S = Eigen::Vector3d(0.0, 0.0, -0.04);

  /// the sole rectangle in S and the sensor's height above the sole, as footContact() takes it
  SoleGeometry soleGeometry() const noexcept;
  /// the centre of the sole's bottom face in F (m)
  Eigen::Vector3d soleCentre() const noexcept {
    return {0.5 * (x_min + x_max), 0.5 * (y_min + y_max), z};
  }
};

/// What the robot side needs to know about the robot beyond its URDF. Defaults: the project
/// humanoid (models/owcomm_humanoid.xml and its generated URDF).
struct RobotDescription {
  /// {left, right}
  std::array<FootDescription, 2> feet{FootDescription{"l_foot"}, FootDescription{"r_foot"}};
  /// URDF link the IMU is mounted on (its frame I is this link's; the mounting rotation M_q_I is
  /// ComEstimatorConfig's)
  std::string imu_link = "imu";
  /// full-scale range of the ankle F/T sensors per axis [f (N); τ (N·m)]: a torque reading at
  /// ≥ 99 % of it is taken as saturated (the CoP lies on that edge or beyond)
  Wrench wrench_range = Wrench::Constant(std::numeric_limits<double>::infinity());
};

/// How the ankle wrenches are turned into contacts.
struct ContactConfig {
  /// a foot carries weight in the anchoring when its normal load exceeds this (N); also the least
  /// normal force for a CoP
  double stance_load_threshold = 30.0;
  /// a loaded foot counts as flat while its CoP is at least this far inside the sole (m)
  double cop_edge_margin = 0.01;
  /// sole compliance (rad per N·m) about the foot's x (roll) and y (pitch) axes: a flat foot
  /// loaded off its sole's centre tilts by c·M, M the ground reaction's moment about the centre
  /// (the soft contact of the simulation, the rubber sole of a real robot). The stance foot's
  /// orientation that corrects the attitude is the anchored one tilted by this much. Default:
  /// identified for models/owcomm_humanoid.xml's MuJoCo contact by a least-squares fit of foot
  /// tilt on moment over four push scenarios (FootCop.SoleTiltFromComplianceMatchesMujoco checks
  /// it); the ratio roll/pitch ≈ (length/width)², as for a bed of springs. 0 = rigid
  Eigen::Vector2d sole_compliance = Eigen::Vector2d(2.7e-4, 7.5e-5);
  /// the sole is viscoelastic: its tilt follows c·M through a first-order lag of this time
  /// constant (s); identified with the compliance (residual tilt 0.16 → 0.09 mrad in pitch, 0.37 →
  /// 0.16 mrad in roll against a static model), and MuJoCo's contact time constant (solref) is
  /// 0.02 s too
  double sole_time_constant = 0.02;
};

/// Where the real robot's leg odometry takes the base orientation from.
enum class BaseOrientationSource {
  kStanceFoot,  ///< leg odometry alone: the heavier stance foot, flat where it started
  kImu,         ///< the IMU's attitude output (OpenWalker's FKM; its error tilts the CoM)
  kFused,       ///< BaseAttitudeFilter: gyro, the flat stance foot, weakly the IMU attitude
};

/// Settings of the pipeline.
struct RobotPipelineConfig {
  BaseOrientationSource base_orientation = BaseOrientationSource::kFused;
  /// the fused attitude's settings; its gyro noise figures are taken from comm.estimator's
  BaseAttitudeConfig attitude;
  ContactConfig contacts;
  /// both CoM estimators (the IMU mounting M_q_I and the tick period are read from here too)
  ComModuleConfig comm;
  /// encoder noise of the measured joints: per-joint angle variance (rad²), e.g. LSB²/12, and
  /// velocity variance ((rad/s)²), e.g. 2·LSB²/12/T² for finite differences; both > 0 give the
  /// kinematic CoM covariance from the CoM Jacobian, else the CoMM's configured standard
  /// deviations are used
  double joint_angle_variance = 0.0;
  double joint_velocity_variance = 0.0;
  /// a measured angle further than this beyond its URDF position limits (rad or m) is no
  /// measurement (a corrupt encoder word, a wrong offset): the tick's kinematics are rejected.
  /// MuJoCo's soft limits and a real joint's compliance stay well within it
  double joint_limit_margin = 0.1;
  /// the floor is one level plane at the height the soles stood at on the first tick (0 after
  /// placeFeet, the given soles' mean after setFootPoses): a re-anchored foot levelled on its first
  /// flat tick is also put on it, its sole centre at that height. Leg odometry has no height
  /// reference of its own: a foot re-anchored after a hop or a step carries the error of the
  /// kinematics it was anchored through (push_forward_large: 14 mm). false for stairs, slopes or
  /// uneven ground, where the re-anchored height is kept
  bool level_floor = true;
  /// the real robot's CoM offset from the ankle CoP (com_offset.hpp)
  ComOffsetConfig com_offset;
};

/// One tick's input. Vectors in the joint order given to the model
/// (RobotPipelineModel::jointNames); make one with RobotPipelineModel::makeInput() and fill it
/// every tick (no allocation).
struct RobotInput {
  /// time of the measurements (s); must increase from tick to tick
  double stamp = 0.0;
  /// measured joint angles (rad) and velocities (rad/s)
  Eigen::VectorXd q, dq;
  /// commanded joint angles (rad) and velocities (rad/s), for the commanded robot
  Eigen::VectorXd q_cmd, dq_cmd;
  /// the IMU sample (specific force and rate in I, attitude W_q_I); NaN in a channel = no sample
  ImuSensor imu;
  /// the {left, right} ankle F/T readings [f; τ] in their sensor frames S (N, N·m): the wrench the
  /// leg exerts on the foot, so a foot carrying weight reads f_z < 0
  std::array<Wrench, 2> ankle_wrench{Wrench::Zero(), Wrench::Zero()};
};

/// One thing that happened in a pipeline tick (the CoM estimators report theirs separately).
enum class RobotFlag : std::uint32_t {
  kTimestampRejected = 1u << 0,      ///< stamp not after the last one, or not finite: tick rejected
  kJointPositionRejected = 1u << 1,  ///< a measured angle not finite: no kinematics this tick
  kJointVelocityRejected = 1u << 2,  ///< a measured velocity not finite: no CoM velocity
  kCommandedRejected = 1u << 3,      ///< a commanded angle or velocity not finite
  kWrenchRejected = 1u << 4,  ///< an ankle wrench not finite or beyond its range: last contact kept
  kNoStanceFoot = 1u << 5,    ///< no foot above the load threshold: both anchors used
  kGyroMissing = 1u << 6,  ///< no usable gyro sample (NaN, at/beyond full scale): legs' rate used
  kImuAttitudeMissing = 1u << 7,   ///< no usable IMU attitude this tick
  kAttitudeInitialized = 1u << 8,  ///< the fused attitude started from the stance foot
  kAttitudeRestarted = 1u << 9,    ///< the fused attitude restarted from a flat stance foot
  kFootReanchored = 1u << 10,      ///< a foot that landed again was re-anchored
  kFootLevelled = 1u << 11,        ///< a re-anchored foot lying flat again was levelled
  kFeetPlaced = 1u << 12,          ///< first tick without setFootPoses(): feet put on the floor
  kTimestampGap = 1u << 13,        ///< gap beyond the CoMM's reset_timeout: not propagated over it
  kClockRestarted = 1u << 14,  ///< the CoMM's max_consecutive_rejections increasing stamps behind
                               ///< the last accepted one: a new clock, the CoM estimators restarted
  kJointPositionImplausible = 1u << 15,  ///< a measured angle beyond its URDF limits by more than
                                         ///< joint_limit_margin: no kinematics this tick
  kComOffsetFrozen = 1u << 16,   ///< the CoM offset was not observable (a foot rolling, the weight
                                 ///< not on the feet, the CoMM doubting its input) or is held
  kComOffsetGated = 1u << 17,    ///< the CoP observation of the offset failed its gate (a push)
  kComOffsetClamped = 1u << 18,  ///< the CoM offset estimate reached its bound (max_offset)
};

/// Set of RobotFlag returned by RobotPipeline::update().
class RobotStatus : public FlagSet<RobotFlag> {
 public:
  using FlagSet<RobotFlag>::FlagSet;
  /// true if the tick was processed (not rejected for its stamp)
  constexpr bool accepted() const noexcept { return !has(RobotFlag::kTimestampRejected); }
};

/// Short name of a flag, e.g. "wrench_rejected".
const char* toString(RobotFlag f) noexcept;
/// Comma-separated names of the flags in `s` into buf (NUL-terminated), "ok" if none; returns buf.
const char* describe(RobotStatus s, char* buf, int size) noexcept;

/// One foot's contact as the pipeline sees it.
struct FootState {
  /// normal load from the ankle F/T (N, ≥ 0) and the foot's stance weight in the anchoring
  double load = 0.0;
  double weight = 0.0;
  /// a CoP exists (normal force above the threshold); the foot lies flat (CoP inside the edge
  /// margin, no torque saturated); rolling = loaded and not flat
  bool loaded = false;
  bool flat = false;
  /// the foot link's origin in W through this tick's kinematics (the leg odometry's base pose and
  /// the leg joints), loaded or not (m)
  Eigen::Vector3d W_p = Eigen::Vector3d::Zero();
  /// CoP on the sole in the foot frame F and in W (m); zero while unloaded
  Eigen::Vector3d F_p_cop = Eigen::Vector3d::Zero();
  Eigen::Vector3d W_p_cop = Eigen::Vector3d::Zero();
  /// the sole's compliance tilt (rotation vector in F, rad), through its time constant
  Eigen::Vector3d F_tilt = Eigen::Vector3d::Zero();
};

/// One tick's output. Frames: W; the commanded robot's values from the commanded joints.
struct RobotOutput {
  /// stamp of the last accepted tick (s)
  double stamp = 0.0;
  RobotStatus status;
  /// {left, right} contacts and the heavier stance foot (0 left, 1 right)
  std::array<FootState, 2> feet{};
  int stance_foot = 0;
  /// the fused attitude was corrected by the flat stance foot this tick
  bool stance_foot_flat = false;
  /// real robot: base pose W_T_B and twist [W_v_B; ω_B] from the leg odometry
  HomogeneousTransformation W_T_B = HomogeneousTransformation::Identity();
  CartesianVelocity W_v_B = CartesianVelocity::Zero();
  /// real robot: CoM pose W_T_M, twist W_v_M (the CoMM's kinematic inputs), their covariance
  /// ([W_c; W_ċ], 6×6, NaN without joint variances) and the IMU-to-CoM lever arm W_r_IM (m)
  HomogeneousTransformation W_T_M = HomogeneousTransformation::Identity();
  CartesianVelocity W_v_M = CartesianVelocity::Zero();
  Eigen::Matrix<double, 6, 6> kinematic_covariance =
      Eigen::Matrix<double, 6, 6>::Constant(std::numeric_limits<double>::quiet_NaN());
  Eigen::Vector3d W_r_IM = Eigen::Vector3d::Zero();
  /// real robot: the horizontal offset δ of the robot-side mass model (true CoM − model CoM, W,
  /// m) and its covariance (m²), estimated from the ankle CoPs (ComOffsetEstimator), and the
  /// measured ZMP it used (W, m; the last one while no foot is loaded). δ is already added to
  /// *real's CoM and DCM. The commanded robot has no offset: its CoM is the model's by
  /// construction (what the controller commands, computed with the same URDF)
  Eigen::Vector2d com_offset = Eigen::Vector2d::Zero();
  Eigen::Matrix2d com_offset_covariance = Eigen::Matrix2d::Zero();
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();
  /// commanded robot: CoM pose and twist
  HomogeneousTransformation W_T_Mc = HomogeneousTransformation::Identity();
  CartesianVelocity W_v_Mc = CartesianVelocity::Zero();
  /// the CoMM outputs for the real robot (with the CoM offset added to its CoM and DCM and their
  /// covariances; comm().real().estimate() is the CoMM's own) and for the commanded robot, and
  /// their statuses; the estimates live in the pipeline: valid while the pipeline lives, so a
  /// copy of this output that outlives it must copy *real / *commanded too. Never null: before
  /// the estimators start (statuses not_initialized) they hold default values
  const ComEstimate* real = nullptr;
  const ComEstimate* commanded = nullptr;
  UpdateStatus real_status;
  UpdateStatus commanded_status;
};

/// Immutable: the URDF model, the description and the settings, validated. Build once; several
/// RobotPipeline workspaces may share one.
class RobotPipelineModel {
 public:
  /// `joint_names`: the order of the joint vectors of RobotInput (a driver's, a simulator's);
  /// every movable URDF joint must be among them. Throws std::invalid_argument naming what is
  /// wrong (unknown link or joint, a bad setting).
  RobotPipelineModel(std::shared_ptr<const RobotModel> robot, RobotDescription description,
                     std::vector<std::string> joint_names, RobotPipelineConfig config);

  const RobotModel& robot() const noexcept { return *robot_; }
  const RobotDescription& description() const noexcept { return description_; }
  const std::vector<std::string>& jointNames() const noexcept { return joint_names_; }
  const RobotPipelineConfig& config() const noexcept { return config_; }
  /// foot i's sole in its sensor frame (0 left, 1 right)
  const SoleGeometry& sole(int i) const noexcept { return soles_[static_cast<std::size_t>(i & 1)]; }
  /// the fused attitude's settings with the CoMM's gyro figures
  const BaseAttitudeConfig& attitudeConfig() const noexcept { return attitude_; }
  /// IMU mounting: B_R_I (rotation of I in the base) and its transpose
  const Eigen::Matrix3d& B_R_I() const noexcept { return B_R_I_; }
  const Eigen::Matrix3d& I_R_B() const noexcept { return I_R_B_; }
  /// An input sized for this model (joints zero, IMU at rest, feet unloaded).
  RobotInput makeInput() const;
  /// true if every measured angle (in the joint order given) is within its URDF position limits
  /// widened by joint_limit_margin (joints without limits: any finite value)
  bool jointsPlausible(const Eigen::VectorXd& q) const noexcept {
    return (q.array() >= q_lower_.array()).all() && (q.array() <= q_upper_.array()).all();
  }

 private:
  // the plausible range of each measured angle (joint_limit_margin beyond the URDF's limits)
  void plausibleAngles(const JointIndexMap& map);

  std::shared_ptr<const RobotModel> robot_;
  RobotDescription description_;
  std::vector<std::string> joint_names_;
  RobotPipelineConfig config_;
  std::array<SoleGeometry, 2> soles_{};
  BaseAttitudeConfig attitude_;
  Eigen::Matrix3d B_R_I_ = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d I_R_B_ = Eigen::Matrix3d::Identity();
  Eigen::VectorXd q_lower_, q_upper_;  // the plausible angles, in the joint order given
};

/// The per-robot workspace: both leg odometries, the fused attitude, the contacts, both CoMMs.
class RobotPipeline {
 public:
  /// Workspace for `model` (must outlive it). Throws std::invalid_argument as ComModule does.
  explicit RobotPipeline(const RobotPipelineModel& model);
  RobotPipeline(const RobotPipeline&) = delete;
  RobotPipeline& operator=(const RobotPipeline&) = delete;

  /// Where the feet stand before the first tick: foot link origins W_p_F (m) and orientations
  /// W_R_F; this defines the world frame W. Without it the first tick puts both soles on the
  /// floor z = 0, origin midway between the sole centres, axes from the IMU attitude's heading
  /// (flag kFeetPlaced).
  void setFootPoses(const Eigen::Vector3d& W_p_left, const Eigen::Matrix3d& W_R_left,
                    const Eigen::Vector3d& W_p_right, const Eigen::Matrix3d& W_R_right) noexcept;

  /// One tick (see the file comment); returns output(). noexcept, no allocation.
  const RobotOutput& update(const RobotInput& in) noexcept;

  const RobotOutput& output() const noexcept { return out_; }
  const RobotPipelineModel& model() const noexcept { return *model_; }
  const LegOdometry& realOdometry() const noexcept { return real_; }
  const LegOdometry& commandedOdometry() const noexcept { return commanded_; }
  /// the fused base attitude (meaningful with BaseOrientationSource::kFused)
  const BaseAttitudeFilter& attitude() const noexcept { return attitude_; }
  const ComModule& comm() const noexcept { return comm_; }
  /// the real robot's CoM offset estimator
  const ComOffsetEstimator& comOffset() const noexcept { return offset_; }

 private:
  // IMU channels usable this tick
  struct ImuChannels {
    bool gyro = false;
    bool attitude = false;
    Eigen::Quaterniond W_q_I = Eigen::Quaterniond::Identity();  // normalized when usable
  };
  // stages of update(), in order
  bool acceptStamp(double stamp) noexcept;
  ImuChannels screen(const RobotInput& in) noexcept;
  void classifyContacts(const RobotInput& in) noexcept;
  void placeFeet(const RobotInput& in, const ImuChannels& imu) noexcept;
  void updateAnchors() noexcept;
  // levels a landed foot once flat (and puts it on the floor); returns how far it went down (m)
  double levelFoot(int i) noexcept;
  void propagateAttitude(const RobotInput& in, const ImuChannels& imu) noexcept;
  void realOdometryStep(const RobotInput& in, const ImuChannels& imu) noexcept;
  void correctAttitude(const ImuChannels& imu) noexcept;
  void commandedOdometryStep(const RobotInput& in) noexcept;
  void estimateCom(const RobotInput& in) noexcept;
  // the ZMP of the loaded feet into out_.zmp; returns the weight they carry (N, their sensors'
  // loads plus the feet's own weight)
  double updateZmp() noexcept;
  void offsetObservability(double supported, ComOffsetObservation& o) const noexcept;
  void estimateComOffset() noexcept;

  const RobotPipelineModel* model_;
  LegOdometry real_;
  LegOdometry commanded_;
  BaseAttitudeFilter attitude_;
  ComModule comm_;
  ComOffsetEstimator offset_;
  ComEstimate real_corrected_;            // the real CoMM's estimate with the CoM offset added
  std::array<int, 2> foot_link_{-1, -1};  // the feet's links in the robot model
  RobotOutput out_;
  // per-tick contact scratch: the stance weights, those of the real robot's odometry (a foot
  // waiting to be re-anchored left out), each foot's pivot
  std::array<double, 2> weight_{1.0, 1.0};
  std::array<double, 2> odometry_weight_{1.0, 1.0};
  std::array<FootPivot, 2> pivots_{};
  double dt_ = 0.0;                // this tick's period (s)
  ClockBackRun clock_back_;        // stamps behind the last accepted one (the CoMM's rule)
  bool started_ = false;           // a tick was accepted
  bool feet_given_ = false;        // setFootPoses() was called
  double floor_z_ = 0.0;           // the soles' mean height when the feet were placed (m)
  bool joints_ok_ = false;         // this tick's measured angles are finite
  bool last_odometry_ok_ = false;  // the last real odometry pass was finite
  std::array<double, 2> last_weight_{1.0, 1.0};            // stance weights of the last tick
  std::array<double, 2> commanded_last_weight_{1.0, 1.0};  // the same, for the commanded feet
  std::array<bool, 2> level_pending_{false, false};        // landed, not yet flat (kFused)
  std::array<bool, 2> reanchor_pending_{false, false};     // landed on suspect kinematics (kFused)
  std::array<double, 2> unloaded_time_{0.0, 0.0};  // how long each foot has had no weight (s)
  std::array<bool, 2> stepped_{false, false};      // the pending landing ended a swing (kStepTime)
  // kImu: the last valid IMU attitude as a base orientation, and its rate in W
  Eigen::Matrix3d last_W_R_B_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d last_W_omega_ = Eigen::Vector3d::Zero();
};

}  // namespace ow

#include "ow/sim/harness.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace ow::sim {

namespace {

// The robot side's description of the robot's feet from the MJCF: each foot body's box sole geom
// and its ankle F/T site (axes aligned with the foot), the IMU link, the sensors' range.
ow::RobotDescription robotDescription(const mjModel* m, const RobotSpec& spec,
                                      const ow::Wrench& wrench_range, const std::string& path) {
  ow::RobotDescription d;
  for (std::size_t i = 0; i < 2; ++i) {
    const FootSpec& foot = spec.feet[i];
    const int g = mj_name2id(m, mjOBJ_GEOM, foot.sole_geom.c_str());
    const int s = mj_name2id(m, mjOBJ_SITE, foot.ft_site.c_str());
    if (g < 0 || s < 0 || m->geom_type[g] != mjGEOM_BOX || m->geom_bodyid[g] != m->site_bodyid[s] ||
        mj_name2id(m, mjOBJ_BODY, foot.body.c_str()) != m->geom_bodyid[g]) {
      throw std::invalid_argument(path + ": expected a box geom '" + foot.sole_geom +
                                  "' and a site '" + foot.ft_site + "' on the foot body '" +
                                  foot.body + "'");
    }
    const mjtNum* gp = m->geom_pos + 3 * g;
    const mjtNum* gs = m->geom_size + 3 * g;
    ow::FootDescription& f = d.feet[i];
    f.link = foot.body;
    f.x_min = gp[0] - gs[0];
    f.x_max = gp[0] + gs[0];
    f.y_min = gp[1] - gs[1];
    f.y_max = gp[1] + gs[1];
    f.z = gp[2] - gs[2];
    f.F_p_S = Eigen::Map<const Eigen::Vector3d>(m->site_pos + 3 * s);
  }
  d.imu_link = spec.imu.site;
  d.wrench_range = wrench_range;
  return d;
}

// The torque limit (N m) of motor `act`: its force range when limited, else its control range
// times its gear (MuJoCo clamps ctrl to ctrlrange, then the force to forcerange).
double motorLimit(const mjModel* m, int act, const std::string& path, const std::string& joint) {
  const double gear = std::abs(m->actuator_gear[6 * act]);
  double limit = std::numeric_limits<double>::infinity();
  if (m->actuator_forcelimited[act]) {
    limit = std::min(std::abs(m->actuator_forcerange[2 * act]),
                     std::abs(m->actuator_forcerange[2 * act + 1]));
  }
  if (m->actuator_ctrllimited[act]) {
    limit = std::min(limit, gear * std::min(std::abs(m->actuator_ctrlrange[2 * act]),
                                            std::abs(m->actuator_ctrlrange[2 * act + 1])));
  }
  if (!std::isfinite(limit) || !(gear > 0.0)) {
    throw std::invalid_argument(path + ": expected the motor on joint '" + joint +
                                "' to have a forcerange or ctrlrange and a positive gear (the "
                                "controller clamps its torques to the motor's limit)");
  }
  return limit;
}

// The names the ground truth needs, from the robot's; b for a CoM at or below the floor.
GroundTruthConfig groundTruthConfig(const RobotSpec& spec, double dcm_time_constant) {
  GroundTruthConfig c;
  c.root_body = spec.base_body;
  c.left_sole_geom = spec.feet[0].sole_geom;
  c.right_sole_geom = spec.feet[1].sole_geom;
  c.floor_geom = spec.floor_geom;
  c.dcm_time_constant = dcm_time_constant;
  return c;
}

Eigen::Vector3d bodyPosition(const mjData* d, int b) {
  return Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * b);
}

Eigen::Matrix3d bodyRotation(const mjData* d, int b) {
  return Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * b);
}

}  // namespace

HarnessConfig defaultHarnessConfig(const std::string& mjcf_path, const std::string& urdf_path) {
  HarnessConfig c;
  c.model_path = mjcf_path;
  c.urdf_path = urdf_path;
  // the humanoid's standing CoM height (models/README.md): Δz of b = √(Δz/g)
  c.robot.comm.estimator.nominal_com_height = 0.870;
  c.robot.comm.estimator.gravity = 9.81;
  return c;
}

Harness::Harness(const HarnessConfig& config)
    : config_(config),
      world_(WorldConfig{config.model_path, config.timestep, config.keyframe, config.model_edits}),
      truth_(world_.model(), groundTruthConfig(config.robot_spec, 0.3)),
      imu_(config.imu, config.timestep, streamSeed(config.seed, "imu/pelvis")),
      encoders_(config.encoders, static_cast<int>(hingeJointNames(world_.model()).size()),
                config.timestep, streamSeed(config.seed, "encoders")),
      ft_left_(config.force_torque, config.timestep, streamSeed(config.seed, "ft/l_ankle_ft")),
      ft_right_(config.force_torque, config.timestep, streamSeed(config.seed, "ft/r_ankle_ft")),
      robot_(config.robot_model
                 ? config.robot_model
                 : std::make_shared<const ow::RobotModel>(ow::loadUrdfFile(config.urdf_path))) {
  const mjModel* m = world_.model();
  // the world: initial joints, hinge order, motors, the sensors the robot side reads
  applyInitialJoints();
  Eigen::VectorXd posture, limits;
  mapJoints(posture, limits);
  const RobotSpec& spec = config_.robot_spec;
  imu_acc_ = world_.sensorAddress(spec.imu.accelerometer);
  imu_gyro_ = world_.sensorAddress(spec.imu.gyro);
  imu_quat_ = world_.sensorAddress(spec.imu.orientation);
  for (std::size_t i = 0; i < 2; ++i) {
    ft_force_[i] = world_.sensorAddress(spec.feet[i].force_sensor);
    ft_torque_[i] = world_.sensorAddress(spec.feet[i].torque_sensor);
  }
  cos_fall_tilt_ = std::cos(config_.fall_tilt);

  // the nominal DCM time constant: the controller's, the raw and low-pass baselines', the
  // truth's below the floor (the truth takes b from the true CoM height, the estimator from its
  // filtered one by default)
  const ow::ComEstimatorConfig& ec = config_.robot.comm.estimator;
  b_ = std::sqrt(ec.nominal_com_height / ec.gravity);
  truth_ = GroundTruthComputer(m, groundTruthConfig(spec, b_));
  pushes_ = PushSchedule(m, config_.pushes);

  // the robot side, the robot-side model at the true state, the controller holding the posture
  buildRobotSide();
  if (config_.model_differs) {
    model_joints_ = std::make_unique<ow::JointIndexMap>(*robot_, joint_names_);
    model_kinematics_ = std::make_unique<ow::KinematicsData>(*robot_);
    q_model_ = Eigen::VectorXd::Zero(robot_->nq());
  }
  ControllerConfig cc = config_.controller;
  cc.dcm_time_constant = b_;
  // the feet's rectangle: both soles in their foot frames
  const auto& feet = robot_model_->description().feet;
  cc.sole_min = Eigen::Vector2d(std::min(feet[0].x_min, feet[1].x_min),
                                std::min(feet[0].y_min, feet[1].y_min));
  cc.sole_max = Eigen::Vector2d(std::max(feet[0].x_max, feet[1].x_max),
                                std::max(feet[0].y_max, feet[1].y_max));
  controller_ = std::make_unique<BalanceController>(cc, joint_names_, spec.joints, posture, limits);
  controller_->setStance(ankle_anchor_[0], ankle_anchor_[1], Eigen::Vector2d::Zero());
  mapFaults();

  posture_ = posture;
  limits_ = limits;
  q_true_ = posture;
  q_sensed_ = posture;
  q_control_ = posture;
  dq_control_ = Eigen::VectorXd::Zero(posture.size());
  q_cmd_ = posture;
  q_cmd_prev_ = posture;
}

Harness::~Harness() = default;

void Harness::applyInitialJoints() {
  // initial joint angles on top of the keyframe, then the derived quantities of that state
  const mjModel* m = world_.model();
  mjData* d = world_.data();
  for (const auto& [name, angle] : config_.initial_joints) {
    const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    if (j < 0 || m->jnt_type[j] != mjJNT_HINGE) {
      throw std::invalid_argument(config_.model_path + ": initial joint '" + name +
                                  "': expected a hinge joint of the model");
    }
    d->qpos[m->jnt_qposadr[j]] = angle;
  }
  if (!config_.initial_joints.empty()) mj_forward(m, d);
}

void Harness::mapJoints(Eigen::VectorXd& posture, Eigen::VectorXd& limits) {
  // joints: hinge order, their qpos addresses and the motor driving each
  const mjModel* m = world_.model();
  const mjData* d = world_.data();
  joint_names_ = hingeJointNames(m);
  n_joints_ = static_cast<int>(joint_names_.size());
  posture.resize(n_joints_);
  limits.resize(n_joints_);
  for (int j = 0, i = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] != mjJNT_HINGE) continue;
    qpos_adr_.push_back(m->jnt_qposadr[j]);
    int act = -1;
    for (int a = 0; a < m->nu; ++a) {
      if (m->actuator_trntype[a] == mjTRN_JOINT && m->actuator_trnid[2 * a] == j) act = a;
    }
    if (act < 0) {
      throw std::invalid_argument(config_.model_path + ": expected a motor on joint '" +
                                  joint_names_[static_cast<std::size_t>(i)] + "'");
    }
    actuator_of_.push_back(act);
    posture[i] = d->qpos[m->jnt_qposadr[j]];
    limits[i] = motorLimit(m, act, config_.model_path, joint_names_[static_cast<std::size_t>(i)]);
    gear_.push_back(m->actuator_gear[6 * act]);
    ++i;
  }
}

void Harness::buildRobotSide() {
  // the real robot's joint noise from the encoder model: quantization and white noise, and
  // their finite differences
  ow::RobotPipelineConfig rc = config_.robot;
  const double lsb = config_.encoders.lsb();
  const double var_q =
      lsb * lsb / 12.0 + config_.encoders.noise_sigma * config_.encoders.noise_sigma;
  const double T = 1.0 / config_.encoders.output_rate_hz;
  rc.joint_angle_variance = var_q;
  rc.joint_velocity_variance = 2.0 * var_q / (T * T);
  // the IMU's full scale from its datasheet range (an ideal IMU's infinite range: the
  // estimator's default, the largest a MEMS IMU offers)
  ow::ComEstimatorConfig& ec = rc.comm.estimator;
  if (std::isfinite(config_.imu.accelerometer.range))
    ec.accel_full_scale = config_.imu.accelerometer.range;
  if (std::isfinite(config_.imu.gyroscope.range)) ec.gyro_full_scale = config_.imu.gyroscope.range;
  robot_model_ = std::make_unique<ow::RobotPipelineModel>(
      robot_,
      robotDescription(world_.model(), config_.robot_spec, config_.force_torque.range,
                       config_.model_path),
      joint_names_, rc);
  pipeline_ = std::make_unique<ow::RobotPipeline>(*robot_model_);
  input_ = robot_model_->makeInput();
  // the feet stand where the world put them at the start (this defines the robot's world frame)
  const mjData* d = world_.data();
  const int lf = world_.bodyId(config_.robot_spec.feet[0].body);
  const int rf = world_.bodyId(config_.robot_spec.feet[1].body);
  pipeline_->setFootPoses(bodyPosition(d, lf), bodyRotation(d, lf), bodyPosition(d, rf),
                          bodyRotation(d, rf));
  ankle_anchor_ = {bodyPosition(d, lf), bodyPosition(d, rf)};
  foot_body_ = {lf, rf};
}

void Harness::mapFaults() {
  // faults: the hinge index of each encoder fault's joint, the axes in range
  std::vector<int> joint_index;
  for (const SensorFault& f : config_.faults) {
    int index = -1;
    const bool on_joint =
        f.type == SensorFault::Type::kEncoderGlitch || f.type == SensorFault::Type::kEncoderStuck;
    if (on_joint) {
      for (int i = 0; i < n_joints_; ++i) {
        if (joint_names_[static_cast<std::size_t>(i)] == f.joint) index = i;
      }
      if (index < 0) {
        throw std::invalid_argument(config_.model_path + ": encoder fault joint '" + f.joint +
                                    "': expected a hinge joint of the model");
      }
    }
    if (f.axis < 0 || f.axis > 2) throw std::invalid_argument("fault axis: expected 0, 1 or 2");
    if (f.bit < 0 || f.bit > 63) throw std::invalid_argument("fault bit: expected 0..63");
    joint_index.push_back(index);
  }
  faults_ = std::make_unique<FaultInjector>(config_.faults, std::move(joint_index), config_.seed,
                                            n_joints_);
}

const StepRecord& Harness::step() {
  const double t = world_.data()->time;
  const double dt = world_.model()->opt.timestep;
  // physics: positions at t, pushes at t, accelerations with last tick's torques, integrate
  stepPhysics(t);
  // ground truth at t
  record_.t = t;
  truth_.compute(world_.model(), world_.data(), t, record_.truth);
  // sensors at t, faults injected, into the robot side's input
  sense(t);
  // the commanded joints being applied
  commandJoints(dt);
  // the robot side: contacts, attitude, leg odometry, both CoMMs; the robot-side model's CoM
  // error at the true state
  recordRobotSide(pipeline_->update(input_));
  if (config_.model_differs) recordModelComOffset();
  // controller: torques for the next tick
  control(dt);
  // fall: pelvis too low or its z axis tilted too far
  detectFall();
  first_tick_ = false;
  return record_;
}

void Harness::stepPhysics(double t) {
  mjModel* m = world_.model();
  mjData* d = world_.data();
  world_.stepPositionsVelocities();
  for (int i = 0; i < n_joints_; ++i) q_true_[i] = d->qpos[qpos_adr_[static_cast<std::size_t>(i)]];
  record_.push_force = pushes_.apply(m, d, t);
  world_.stepAccelerationsIntegrate();
}

void Harness::sense(double t) {
  faults_->beginTick(t);
  // the IMU at its site, then the encoders (glitched or stuck angles enter before the model, so
  // they are quantized and differentiated like a real bad reading; the controller sees them too)
  senseImu();
  q_sensed_ = q_true_;
  faults_->onJointAngles(q_sensed_);
  const EncoderReading& enc = encoders_.step(t, q_sensed_);
  input_.stamp = faults_->stamp(t);
  input_.q = enc.q;
  input_.dq = enc.dq;
  // the joint controllers read the encoders on time; late kinematics reach the robot side only
  q_control_ = enc.q;
  dq_control_ = enc.dq;
  faults_->onEncoders(input_.q, input_.dq);
  // the ankles
  senseAnkles();
}

void Harness::senseImu() {
  const mjData* d = world_.data();
  ImuTruth imu_truth;
  imu_truth.I_f = Eigen::Map<const Eigen::Vector3d>(d->sensordata + imu_acc_);
  imu_truth.I_omega = Eigen::Map<const Eigen::Vector3d>(d->sensordata + imu_gyro_);
  const mjtNum* qs = d->sensordata + imu_quat_;
  imu_truth.W_q_I = Eigen::Quaterniond(qs[0], qs[1], qs[2], qs[3]);
  // an impact beyond the range enters the model, which clips it; the other IMU faults act on
  // its output, a dropout on everything the robot side receives (every field NaN)
  faults_->onImuTruth(imu_truth);
  ImuReading imu = imu_.step(record_.t, imu_truth);
  faults_->onImuReading(imu);
  input_.imu = imu.toImuSensor();
  faults_->onImuSensor(input_.imu);
}

void Harness::senseAnkles() {
  const mjData* d = world_.data();
  ForceTorqueModel* model[2] = {&ft_left_, &ft_right_};
  for (int side = 0; side < 2; ++side) {
    Wrench w;
    w << Eigen::Map<const Eigen::Vector3d>(d->sensordata + ft_force_[side]),
        Eigen::Map<const Eigen::Vector3d>(d->sensordata + ft_torque_[side]);
    faults_->onWrenchTruth(side, w);
    input_.ankle_wrench[side] = model[side]->step(record_.t, w).S_wrench;
    faults_->onWrench(side, input_.ankle_wrench[side]);
  }
}

void Harness::commandJoints(double dt) {
  // the command being applied (the controller's last output), velocities by finite differences
  input_.q_cmd = q_cmd_;
  if (first_tick_) {
    input_.dq_cmd.setZero();
  } else {
    input_.dq_cmd = (q_cmd_ - q_cmd_prev_) / dt;
  }
}

void Harness::recordRobotSide(const ow::RobotOutput& robot) {
  record_.raw_com = robot.W_T_M.topRightCorner<3, 1>();
  record_.raw_com_velocity = robot.W_v_M.head<3>();
  // the raw kinematic DCM keeps the nominal b, as the released OpenWalker module it stands for
  record_.raw_dcm = record_.raw_com + b_ * record_.raw_com_velocity;
  record_.stance_foot_flat = robot.stance_foot_flat;
  record_.est_com_offset = robot.com_offset;
  record_.est_com_offset_variance = robot.com_offset_covariance.diagonal();
  record_.est_com = robot.real->pose.head<3>();
  record_.est_com_covariance = robot.real->pose_covariance.topLeftCorner<3, 3>();
  for (std::size_t i = 0; i < 2; ++i) {
    record_.est_feet[i] = robot.feet[i].W_p;
    record_.true_feet[i] = bodyPosition(world_.data(), foot_body_[i]);
    record_.foot_load[i] = robot.feet[i].loaded ? robot.feet[i].load : 0.0;
  }
  record_.est_com_velocity = robot.real->twist.head<3>();
  record_.est_dcm = robot.real->dcm;
  record_.est_dcm_covariance = robot.real->dcm_covariance;
  record_.cmd_com = robot.commanded->pose.head<3>();
  record_.cmd_com_velocity = robot.commanded->twist.head<3>();
  record_.cmd_dcm = robot.commanded->dcm;
  record_.cmd_dcm_covariance = robot.commanded->dcm_covariance;
  record_.real_status = robot.real_status.bits();
  record_.commanded_status = robot.commanded_status.bits();
  record_.robot_status = robot.status.bits();
  // the DCM reference: where the robot-side kinematics put the CoM at the start
  if (first_tick_) {
    controller_->setStance(ankle_anchor_[0], ankle_anchor_[1], record_.raw_com.head<2>());
  }
}

void Harness::recordModelComOffset() {
  // the pelvis is the URDF's root link (the URDF is the MJCF's, converted)
  const Eigen::Vector4d& q = record_.truth.pelvis_quaternion;
  ow::HomogeneousTransformation W_T_B = ow::HomogeneousTransformation::Identity();
  W_T_B.topLeftCorner<3, 3>() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix();
  W_T_B.topRightCorner<3, 1>() = record_.truth.pelvis_position;
  model_joints_->toModel(q_true_, q_model_);
  const Eigen::Vector3d& c = ow::centerOfMass(*robot_, *model_kinematics_, W_T_B, q_model_);
  record_.model_com_offset = (record_.truth.com - c).head<2>();
}

void Harness::control(double dt) {
  if (walking_) {
    controlWalking(dt);
    return;
  }
  record_.plan_dcm.setConstant(std::numeric_limits<double>::quiet_NaN());
  record_.controller_dcm = *controllerFeedback().dcm;
  const std::array<double, 2> load = {pipeline_->output().feet[0].load,
                                      pipeline_->output().feet[1].load};
  actuate(controller_->update(q_control_, dq_control_, record_.controller_dcm, load, dt));
}

Harness::ControllerFeedback Harness::controllerFeedback() const noexcept {
  switch (config_.dcm_source) {
    case DcmSource::kEstimated:
      return {&record_.est_dcm, &record_.est_com};
    case DcmSource::kRaw:
      return {&record_.raw_dcm, &record_.raw_com};
    case DcmSource::kTrue:
      break;
  }
  return {&record_.truth.dcm, &record_.truth.com};
}

void Harness::actuate(const ControllerOutput& u) {
  mjData* d = world_.data();
  for (int i = 0; i < n_joints_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    d->ctrl[actuator_of_[k]] = u.torque[i] / gear_[k];
  }
  q_cmd_prev_ = q_cmd_;
  q_cmd_ = u.q_command;
  record_.cop_desired = u.cop_desired;
  record_.cop_clamped = u.cop_clamped;
}

namespace {

Eigen::Isometry3d bodyOffset(const mjModel* m, int b) {
  const mjtNum* q = m->body_quat + 4 * b;  // w, x, y, z
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  T.translation() = Eigen::Map<const Eigen::Vector3d>(m->body_pos + 3 * b);
  return T;
}

}  // namespace

LegChain legChain(const mjModel* m, int base, int foot, const std::string& model_path) {
  std::vector<int> bodies;  // base's child first
  for (int b = foot; b != base && b > 0; b = m->body_parentid[b]) bodies.insert(bodies.begin(), b);
  LegChain chain;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  std::size_t i = 0;
  for (const int b : bodies) {
    T = T * bodyOffset(m, b);
    if (m->body_jntnum[b] == 0) continue;
    const int j = m->body_jntadr[b];
    if (m->body_jntnum[b] != 1 || m->jnt_type[j] != mjJNT_HINGE || i == 6) {
      throw std::invalid_argument(model_path + ": walking expects one hinge per leg body, got " +
                                  std::to_string(m->body_jntnum[b]) + " joint(s) in '" +
                                  mj_id2name(m, mjOBJ_BODY, b) + "'");
    }
    const Eigen::Vector3d at = Eigen::Map<const Eigen::Vector3d>(m->jnt_pos + 3 * j);
    chain.link[i] = T * Eigen::Translation3d(at);
    chain.axis[i] = Eigen::Map<const Eigen::Vector3d>(m->jnt_axis + 3 * j).normalized();
    if (m->jnt_limited[j])
      chain.range[i] = Eigen::Vector2d(m->jnt_range[2 * j], m->jnt_range[2 * j + 1]);
    T = Eigen::Isometry3d(Eigen::Translation3d(-at));
    ++i;
  }
  chain.foot = T;
  // the foot link's orientation at zero angles
  Eigen::Isometry3d zero = Eigen::Isometry3d::Identity();
  for (std::size_t h = 0; h < 6; ++h) zero = zero * chain.link[h];
  chain.foot_neutral = (zero * chain.foot).linear();
  for (std::size_t h = 0; h < 6; ++h) {
    chain.restart[static_cast<Eigen::Index>(h)] =
        std::clamp(h == 3 ? 0.5 : 0.0, chain.range[h].x(), chain.range[h].y());
  }
  return chain;
}

LegChains Harness::legChains() const {
  // each foot's chain of 6 hinges up to the base; the closed form's geometry where they are yaw
  // z, roll x, pitch y, knee y, ankle y, roll x with intersecting hip and ankle axes (both legs)
  const mjModel* m = world_.model();
  const int base = world_.bodyId(config_.robot_spec.base_body);
  const int axes[6] = {2, 0, 1, 1, 1, 0};
  LegChains legs;
  const auto& feet = robot_model_->description().feet;
  for (std::size_t k = 0; k < 2; ++k) {
    const std::string& foot = config_.robot_spec.feet[k].body;
    std::array<int, 6> joints{};
    int n = 0;
    for (int b = world_.bodyId(foot); b != base && b > 0; b = m->body_parentid[b]) {
      for (int j = m->body_jntadr[b] + m->body_jntnum[b] - 1; j >= m->body_jntadr[b]; --j) {
        if (n < 6) joints[static_cast<std::size_t>(5 - n)] = j;
        ++n;
      }
    }
    bool ok = n == 6;
    for (std::size_t i = 0; ok && i < 6; ++i) {
      const mjtNum* axis = m->jnt_axis + 3 * joints[i];
      ok = m->jnt_type[joints[i]] == mjJNT_HINGE && std::abs(axis[axes[i]] - 1.0) < 1e-12;
    }
    const auto body = [&](std::size_t i) { return m->jnt_bodyid[joints[i]]; };
    const auto at = [&](std::size_t i) {
      return Eigen::Map<const Eigen::Vector3d>(m->body_pos + 3 * body(i));
    };
    ok = ok && m->body_parentid[body(0)] == base && at(1).norm() == 0.0 && at(2).norm() == 0.0 &&
         at(5).norm() == 0.0 && at(3).head<2>().norm() == 0.0 && at(4).head<2>().norm() == 0.0;
    legs.closed_form = legs.closed_form && ok;
    if (n != 6) {
      throw std::invalid_argument(config_.model_path + ": walking expects the leg of '" + foot +
                                  "' to be 6 hinges from the base, got " + std::to_string(n) +
                                  " joints");
    }
    legs.chain[k] = legChain(m, base, world_.bodyId(foot), config_.model_path);
    for (std::size_t i = 0; i < 6; ++i) {
      for (int h = 0; h < n_joints_; ++h) {
        if (joint_names_[static_cast<std::size_t>(h)] == mj_id2name(m, mjOBJ_JOINT, joints[i]))
          legs.joints[k][i] = h;
      }
    }
    if (ok) {
      legs.geometry[k].P_p_hip = at(0);
      legs.geometry[k].thigh = -at(3).z();
      legs.geometry[k].shank = -at(4).z();
    }
    legs.sole_min[k] = Eigen::Vector2d(feet[k].x_min, feet[k].y_min);
    legs.sole_max[k] = Eigen::Vector2d(feet[k].x_max, feet[k].y_max);
    legs.sole_depth[k] = -feet[k].z;
  }
  return legs;
}

void Harness::setWalk(std::shared_ptr<const WalkReferenceSource> source,
                      const WalkingConfig& config) {
  walking_ = std::make_unique<WalkingController>(config, controller_->config(), joint_names_,
                                                 config_.robot_spec.joints, posture_, limits_,
                                                 legChains());
  walk_source_ = std::move(source);
  if (config.gravity_feedforward) {
    gravity_ = std::make_unique<GravityFeedForward>(
        world_.model(), config_.robot_spec.base_body,
        std::array<std::string, 2>{config_.robot_spec.feet[0].body,
                                   config_.robot_spec.feet[1].body},
        qpos_adr_);
    feedforward_ = Eigen::VectorXd::Zero(n_joints_);
  }
}

void Harness::controlWalking(double dt) {
  // the reference at this tick, the DCM of the configured source, the ankle loads
  walk_source_->sample(record_.t, walk_reference_);
  WalkingInput in;
  in.dt = dt;
  in.reference = &walk_reference_;
  const ControllerFeedback feedback = controllerFeedback();
  in.dcm = *feedback.dcm;
  in.com = *feedback.com;
  record_.controller_dcm = in.dcm;
  record_.plan_dcm = walk_reference_.dcm;
  in.foot_load = {pipeline_->output().feet[0].load, pipeline_->output().feet[1].load};
  in.feet = config_.dcm_source == DcmSource::kTrue ? record_.true_feet : record_.est_feet;
  if (gravity_) {
    // the weight on the standing feet: by their loads, all on the stance foot in single support
    const auto& feet = walk_reference_.feet;
    std::array<double, 2> w = standingFootWeights(walk_reference_, in.foot_load);
    const double sum = w[0] + w[1];
    w = {w[0] / sum, w[1] / sum};
    const double yaw = 0.5 * (feet[0].land_yaw + feet[1].land_yaw);
    if (gravity_->compute(q_control_, yaw, w, feedforward_)) in.feedforward = &feedforward_;
  }
  actuate(walking_->update(q_control_, dq_control_, in));
}

void Harness::detectFall() {
  const Eigen::Vector4d& q = record_.truth.pelvis_quaternion;
  const double cos_tilt = 1.0 - 2.0 * (q[1] * q[1] + q[2] * q[2]);
  record_.fell = record_.fell || record_.truth.pelvis_position.z() < config_.fall_height ||
                 cos_tilt < cos_fall_tilt_;
}

RunSummary Harness::run(const std::function<void(const StepRecord&)>& on_step) {
  RunSummary s;
  const double dt = world_.timestep();
  const auto n = static_cast<std::int64_t>(std::llround(config_.duration / dt));
  Eigen::Vector2d com_start = Eigen::Vector2d::Zero();
  Eigen::Vector2d com_reference = Eigen::Vector2d::Zero();
  bool have_reference = false;
  for (std::int64_t k = 0; k < n; ++k) {
    const StepRecord& r = step();
    ++s.steps;
    s.end_time = r.t + dt;
    if (k == 0) com_start = r.truth.com.head<2>();
    if (!have_reference && r.t >= config_.drift_reference_time - 0.5 * dt) {
      com_reference = r.truth.com.head<2>();
      s.settling_shift = (com_reference - com_start).norm();
      have_reference = true;
    }
    if (have_reference) {
      s.max_com_drift = std::max(s.max_com_drift, (r.truth.com.head<2>() - com_reference).norm());
    }
    if (on_step) on_step(r);
    if (r.fell && !s.fell) {
      s.fell = true;
      s.fall_time = r.t;
    }
    if (r.fell && config_.stop_on_fall) break;
  }
  return s;
}

}  // namespace ow::sim

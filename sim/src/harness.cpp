#include "ow/sim/harness.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace ow::sim {

namespace {

// Sole rectangle of geom `sole` in the frame of site `sensor` (both on the foot body, axes
// aligned with it) and the sensor's height above the sole's bottom face.
SoleGeometry soleGeometry(const mjModel* m, const char* sole, const char* sensor,
                          const std::string& path) {
  const int g = mj_name2id(m, mjOBJ_GEOM, sole);
  const int s = mj_name2id(m, mjOBJ_SITE, sensor);
  if (g < 0 || s < 0 || m->geom_type[g] != mjGEOM_BOX || m->geom_bodyid[g] != m->site_bodyid[s]) {
    throw std::invalid_argument(path + ": expected a box geom '" + sole + "' and a site '" +
                                sensor + "' on the same foot body");
  }
  const mjtNum* gp = m->geom_pos + 3 * g;
  const mjtNum* gs = m->geom_size + 3 * g;
  const mjtNum* sp = m->site_pos + 3 * s;
  SoleGeometry out;
  out.x_min = gp[0] - gs[0] - sp[0];
  out.x_max = gp[0] + gs[0] - sp[0];
  out.y_min = gp[1] - gs[1] - sp[1];
  out.y_max = gp[1] + gs[1] - sp[1];
  out.sensor_height = sp[2] - (gp[2] - gs[2]);
  out.F_p_S = Eigen::Vector3d(sp[0], sp[1], sp[2]);
  return out;
}

int sensorAdr(const World& w, const char* name) {
  return w.sensorAddress(name);
}

}  // namespace

HarnessConfig defaultHarnessConfig(const std::string& mjcf_path, const std::string& urdf_path) {
  HarnessConfig c;
  c.model_path = mjcf_path;
  c.urdf_path = urdf_path;
  // the humanoid's standing CoM height (models/README.md): Δz of b = √(Δz/g)
  c.comm.estimator.nominal_com_height = 0.870;
  c.comm.estimator.gravity = 9.81;
  return c;
}

Harness::Harness(const HarnessConfig& config)
    : config_(config),
      world_(WorldConfig{config.model_path, config.timestep, config.keyframe}),
      truth_(world_.model(), GroundTruthConfig{}),
      imu_(config.imu, config.timestep, streamSeed(config.seed, "imu/pelvis")),
      encoders_(config.encoders, static_cast<int>(hingeJointNames(world_.model()).size()),
                config.timestep, streamSeed(config.seed, "encoders")),
      ft_left_(config.force_torque, config.timestep, streamSeed(config.seed, "ft/l_ankle_ft")),
      ft_right_(config.force_torque, config.timestep, streamSeed(config.seed, "ft/r_ankle_ft")),
      robot_(config.robot_model ? *config.robot_model : ow::loadUrdfFile(config.urdf_path)) {
  const mjModel* m = world_.model();
  mjData* d = world_.data();

  // initial joint angles on top of the keyframe, then the derived quantities of that state
  for (const auto& [name, angle] : config_.initial_joints) {
    const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    if (j < 0 || m->jnt_type[j] != mjJNT_HINGE) {
      throw std::invalid_argument(config.model_path + ": initial joint '" + name +
                                  "': expected a hinge joint of the model");
    }
    d->qpos[m->jnt_qposadr[j]] = angle;
  }
  if (!config_.initial_joints.empty()) mj_forward(m, d);

  // joints: hinge order, their qpos addresses and the motor driving each
  joint_names_ = hingeJointNames(m);
  n_joints_ = static_cast<int>(joint_names_.size());
  Eigen::VectorXd posture(n_joints_), limits(n_joints_);
  for (int j = 0, i = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] != mjJNT_HINGE) continue;
    qpos_adr_.push_back(m->jnt_qposadr[j]);
    int act = -1;
    for (int a = 0; a < m->nu; ++a) {
      if (m->actuator_trntype[a] == mjTRN_JOINT && m->actuator_trnid[2 * a] == j) act = a;
    }
    if (act < 0) {
      throw std::invalid_argument(config.model_path + ": expected a motor on joint '" +
                                  joint_names_[static_cast<std::size_t>(i)] + "'");
    }
    actuator_of_.push_back(act);
    posture[i] = d->qpos[m->jnt_qposadr[j]];
    limits[i] = std::min(std::abs(m->actuator_ctrlrange[2 * act]),
                         std::abs(m->actuator_ctrlrange[2 * act + 1]));
    ++i;
  }

  // sensors of the model
  imu_acc_ = sensorAdr(world_, "imu_acc");
  imu_gyro_ = sensorAdr(world_, "imu_gyro");
  imu_quat_ = sensorAdr(world_, "imu_quat");
  ft_force_ = {sensorAdr(world_, "l_ankle_force"), sensorAdr(world_, "r_ankle_force")};
  ft_torque_ = {sensorAdr(world_, "l_ankle_torque"), sensorAdr(world_, "r_ankle_torque")};

  cos_fall_tilt_ = std::cos(config_.fall_tilt);
  // the IMU mounting M_q_I is fixed: its rotation once (W_R_B = W_R_I · (M_R_I)ᵀ each tick)
  I_R_M_ = config_.comm.estimator.M_q_I.toEigen().normalized().toRotationMatrix().transpose();

  // DCM time constant shared by truth, estimator and controller
  const ow::ComEstimatorConfig& ec = config_.comm.estimator;
  b_ = std::sqrt(ec.nominal_com_height / ec.gravity);
  GroundTruthConfig tc;
  tc.dcm_time_constant = b_;
  truth_ = GroundTruthComputer(m, tc);
  pushes_ = PushSchedule(m, config_.pushes);

  // FKM: real robot with the encoder noise figures, commanded robot exact
  FkmConfig real_fkm;
  const double lsb = config_.encoders.lsb();
  const double var_q =
      lsb * lsb / 12.0 + config_.encoders.noise_sigma * config_.encoders.noise_sigma;
  const double T = 1.0 / config_.encoders.output_rate_hz;
  real_fkm.joint_angle_variance = var_q;
  real_fkm.joint_velocity_variance = 2.0 * var_q / (T * T);
  fkm_real_ = std::make_unique<Fkm>(robot_, joint_names_, real_fkm);
  fkm_cmd_ = std::make_unique<Fkm>(robot_, joint_names_, FkmConfig{});
  // the feet stand where the world put them at the start (this defines the robot's world frame)
  const int lf = world_.bodyId("l_foot"), rf = world_.bodyId("r_foot");
  auto pos = [&](int b) {
    return Eigen::Vector3d(Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * b));
  };
  auto rot = [&](int b) {
    return Eigen::Matrix3d(
        Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * b));
  };
  fkm_real_->setFootAnchors(pos(lf), rot(lf), pos(rf), rot(rf));
  fkm_cmd_->setFootAnchors(pos(lf), rot(lf), pos(rf), rot(rf));

  comm_ = std::make_unique<ow::ComModule>(config_.comm);

  // fused base attitude: the gyro's datasheet figures the CoMM uses too, the IMU mounting, and
  // the sole's rectangle in its F/T sensor frame (both feet alike)
  BaseAttitudeConfig bac = config_.base_attitude;
  bac.gyro_noise_density = config_.comm.estimator.gyro_noise_density;
  bac.gyro_bias_random_walk = config_.comm.estimator.gyro_bias_random_walk;
  bac.initial_gyro_bias_stddev = config_.comm.estimator.initial_gyro_bias_stddev;
  attitude_ = std::make_unique<BaseAttitudeFilter>(
      bac, config_.comm.estimator.M_q_I.toEigen().normalized().toRotationMatrix());
  sole_ = soleGeometry(m, "l_sole", "l_ankle_ft", config.model_path);

  ControllerConfig cc = config_.controller;
  cc.dcm_time_constant = b_;
  controller_ = std::make_unique<BalanceController>(cc, joint_names_, posture, limits);
  ankle_anchor_ = {pos(lf), pos(rf)};
  controller_->setStance(pos(lf), pos(rf), Eigen::Vector2d::Zero());

  // faults: the hinge index of each encoder glitch
  for (const SensorFault& f : config_.faults) {
    int index = -1;
    if (f.type == SensorFault::Type::kEncoderGlitch) {
      for (int i = 0; i < n_joints_; ++i) {
        if (joint_names_[static_cast<std::size_t>(i)] == f.joint) index = i;
      }
      if (index < 0) {
        throw std::invalid_argument(config.model_path + ": encoder_glitch joint '" + f.joint +
                                    "': expected a hinge joint of the model");
      }
    }
    if (f.type == SensorFault::Type::kGyroBiasStep && (f.axis < 0 || f.axis > 2)) {
      throw std::invalid_argument("gyro_bias_step axis: expected 0, 1 or 2");
    }
    glitch_joint_.push_back(index);
  }

  q_true_ = posture;
  q_sensed_ = posture;
  q_cmd_ = posture;
  q_cmd_prev_ = posture;
  dq_cmd_ = Eigen::VectorXd::Zero(n_joints_);
}

Harness::~Harness() = default;

const StepRecord& Harness::step() {
  mjModel* m = world_.model();
  mjData* d = world_.data();
  const double dt = m->opt.timestep;
  const double t = d->time;

  // physics: positions at t, pushes at t, accelerations with last tick's torques, integrate
  world_.stepPositionsVelocities();
  for (int i = 0; i < n_joints_; ++i) q_true_[i] = d->qpos[qpos_adr_[static_cast<std::size_t>(i)]];
  record_.push_force = pushes_.apply(m, d, t);
  world_.stepAccelerationsIntegrate();

  // ground truth at t
  record_.t = t;
  truth_.compute(m, d, t, record_.truth);

  // sensors at t
  ImuTruth imu_truth;
  imu_truth.I_f = Eigen::Map<const Eigen::Vector3d>(d->sensordata + imu_acc_);
  imu_truth.I_omega = Eigen::Map<const Eigen::Vector3d>(d->sensordata + imu_gyro_);
  const mjtNum* qs = d->sensordata + imu_quat_;
  imu_truth.W_q_I = Eigen::Quaterniond(qs[0], qs[1], qs[2], qs[3]);
  ImuReading imu = imu_.step(t, imu_truth);
  // injected faults: glitches enter the encoders (quantized, differentiated), the IMU ones its
  // output
  q_sensed_ = q_true_;
  bool imu_dropout = false;
  for (std::size_t i = 0; i < config_.faults.size(); ++i) {
    const SensorFault& f = config_.faults[i];
    if (!f.activeAt(t)) continue;
    switch (f.type) {
      case SensorFault::Type::kImuDropout:
        imu_dropout = true;
        break;
      case SensorFault::Type::kGyroBiasStep:
        imu.I_omega[f.axis] += f.magnitude;
        break;
      case SensorFault::Type::kEncoderGlitch:
        q_sensed_[glitch_joint_[i]] += f.magnitude;
        break;
    }
  }
  const EncoderReading& enc = encoders_.step(t, q_sensed_);
  Wrench w;
  w << Eigen::Map<const Eigen::Vector3d>(d->sensordata + ft_force_[0]),
      Eigen::Map<const Eigen::Vector3d>(d->sensordata + ft_torque_[0]);
  const ForceTorqueReading& ft_l = ft_left_.step(t, w);
  w << Eigen::Map<const Eigen::Vector3d>(d->sensordata + ft_force_[1]),
      Eigen::Map<const Eigen::Vector3d>(d->sensordata + ft_torque_[1]);
  const ForceTorqueReading& ft_r = ft_right_.step(t, w);

  // foot loads (the F/T force is what the leg exerts on the foot: −z carries the weight)
  const std::array<double, 2> load = {std::max(-ft_l.S_wrench[2], 0.0),
                                      std::max(-ft_r.S_wrench[2], 0.0)};
  std::array<double, 2> weight = {load[0] > config_.stance_load_threshold ? load[0] : 0.0,
                                  load[1] > config_.stance_load_threshold ? load[1] : 0.0};
  if (weight[0] + weight[1] <= 0.0) weight = {1.0, 1.0};  // airborne: keep both anchors

  // FKM of the real robot: base orientation and rate from the IMU (I → B via the mounting M_q_I;
  // the last valid attitude while the IMU is out) or from the stance foot
  ow::ImuSensor imu_sample = imu.toImuSensor();
  if (imu_dropout) {
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    imu_sample.linear_acceleration.setConstant(nan);
    imu_sample.angular_velocity.setConstant(nan);
    imu_sample.orientation = ow::Quaternion(nan, nan, nan, nan);
  } else {
    const Eigen::Matrix3d W_R_I = imu.W_q_I.normalized().toRotationMatrix();
    last_W_R_B_ = W_R_I * I_R_M_;
    last_W_omega_ = W_R_I * imu.I_omega;
  }
  // fused base attitude (kFused): gyro-propagated, corrected below by the flat stance foot. A
  // loaded foot whose CoP (ankle F/T) is within cop_edge_margin of its sole's edge may be rolling:
  // its orientation does not correct the attitude, and the FKM swings it about that CoP
  const bool fused = config_.real_base_orientation == BaseOrientationSource::kFused;
  std::array<FootPivot, 2> pivots{};
  std::array<bool, 2> flat{false, false};
  if (fused) {
    const std::array<const ForceTorqueReading*, 2> ft = {&ft_l, &ft_r};
    const double sole_beta = dt / (dt + config_.base_attitude.sole_time_constant);
    for (std::size_t i = 0; i < 2; ++i) {
      if (weight[i] <= 0.0) {
        sole_tilt_[i] *= 1.0 - sole_beta;
        continue;
      }
      const FootContact fc = footContact(
          ft[i]->S_wrench, sole_, config_.force_torque.range, config_.stance_load_threshold,
          config_.base_attitude.cop_edge_margin, config_.base_attitude.sole_compliance);
      // the sole settles into its static tilt with its time constant (zero load: back to flat);
      // a foot on its edge is pivoting, not compressing its sole: its tilt restarts from the
      // static value once it is flat again
      if (fc.flat) {
        sole_tilt_[i] += sole_beta * (fc.F_tilt - sole_tilt_[i]);
      } else {
        sole_tilt_[i] = fc.F_tilt;
      }
      if (!fc.loaded) continue;
      flat[i] = fc.flat;
      pivots[i].active = !fc.flat;
      pivots[i].F_p = fc.F_p_cop;
    }
    // a foot that lands again after carrying no weight is anchored where the kinematics put it
    // now (through the other foot), not where it stood before it lifted — once the CoMM accepted
    // the last tick's kinematics as they were: a foot that dipped below the load threshold during
    // an encoder glitch had been re-anchored through the glitch and kept it for good
    // (fault_encoder_glitch: 13 of 20 seeds ended 5-9 mm off)
    const bool kinematics_suspect = ow::UpdateStatus(record_.real_status).kinematicsDoubted();
    for (std::size_t i = 0; i < 2; ++i) {
      if (weight[i] > 0.0 && last_load_[i] <= 0.0 && attitude_->initialized()) {
        reanchor_pending_[i] = true;
      }
      if (reanchor_pending_[i] && weight[i] > 0.0 && !kinematics_suspect) {
        fkm_real_->reanchorFoot(static_cast<int>(i));
        reanchor_pending_[i] = false;
        level_pending_[i] = true;
      } else if (level_pending_[i] && flat[i]) {
        fkm_real_->levelFoot(static_cast<int>(i));
        level_pending_[i] = false;
      }
      last_load_[i] = weight[i];
    }
    if (!attitude_->initialized()) {
      // the first tick: the attitude starts from the stance foot's orientation
      fkm_real_->update(enc.q, enc.dq, weight, BaseOrientationSource::kStanceFoot);
      attitude_->reset(fkm_real_->output().W_R_B_stance);
    } else {
      // without a gyro sample the legs give the rate, the stance foot taken at rest (last tick's
      // FKM; the bias added back, since predict removes it): holding the last gyro sample
      // through a 50 ms dropout during a push had turned the attitude by 13 mrad
      const Eigen::Vector3d I_omega =
          imu_dropout ? Eigen::Vector3d(I_R_M_ * fkm_real_->output().B_omega_B_stance +
                                        attitude_->gyroBias())
                      : imu.I_omega;
      attitude_->predict(I_omega, dt);
    }
  }
  const FkmOutput& real =
      fused ? fkm_real_->update(enc.q, enc.dq, weight, BaseOrientationSource::kGiven,
                                attitude_->baseOrientation(), attitude_->baseAngularVelocity(),
                                &pivots)
            : fkm_real_->update(enc.q, enc.dq, weight, config_.real_base_orientation, last_W_R_B_,
                                last_W_omega_);
  if (fused) {
    // the heavier stance foot's orientation corrects the attitude while it is flat; the IMU
    // attitude whenever there is one
    const bool stance_flat = flat[static_cast<std::size_t>(real.stance_foot)];
    Eigen::Quaterniond q_imu;
    const Eigen::Quaterniond* q_imu_ptr = nullptr;
    if (!imu_dropout) {
      q_imu = imu.W_q_I.normalized();
      q_imu_ptr = &q_imu;
    }
    // the flat foot's orientation is its anchored one tilted by the sole's compliance (built
    // only when a flat foot is there to correct the attitude)
    Eigen::Matrix3d W_R_B_stance = real.W_R_B_stance;
    const Eigen::Vector3d& F_tilt = sole_tilt_[static_cast<std::size_t>(real.stance_foot)];
    const double tilt_angle = F_tilt.norm();
    if (stance_flat && tilt_angle > 0.0) {
      const Eigen::Matrix3d F_R_tilt =
          Eigen::AngleAxisd(tilt_angle, F_tilt / tilt_angle).toRotationMatrix();
      W_R_B_stance = real.W_R_F_stance * F_R_tilt * real.W_R_F_stance.transpose() * W_R_B_stance;
    }
    attitude_->correct(q_imu_ptr, stance_flat ? &W_R_B_stance : nullptr);
    record_.stance_foot_flat = stance_flat;
  }
  record_.raw_com = real.W_T_M.topRightCorner<3, 1>();
  record_.raw_com_velocity = real.W_v_M.head<3>();
  record_.raw_dcm = record_.raw_com + b_ * record_.raw_com_velocity;

  // FKM of the commanded robot: the command being applied, velocities by finite differences
  if (first_tick_) {
    dq_cmd_.setZero();
  } else {
    dq_cmd_ = (q_cmd_ - q_cmd_prev_) / dt;
  }
  const FkmOutput& cmd =
      fkm_cmd_->update(q_cmd_, dq_cmd_, weight, BaseOrientationSource::kStanceFoot);

  // both CoMMs
  ow::ComInput in_real;
  in_real.stamp = t;
  in_real.W_T_M = real.W_T_M;
  in_real.W_v_M = real.W_v_M;
  in_real.imu = imu_sample;
  in_real.W_r_IM = real.W_r_IM;
  in_real.kinematic_covariance = real.covariance;
  ow::ComInput in_cmd;
  in_cmd.stamp = t;
  in_cmd.W_T_M = cmd.W_T_M;
  in_cmd.W_v_M = cmd.W_v_M;
  in_cmd.imu = imu_sample;
  in_cmd.W_r_IM = cmd.W_r_IM;
  const ow::ComModuleOutput comm = comm_->update(in_real, in_cmd);
  record_.est_com = comm.real->pose.head<3>();
  record_.est_com_velocity = comm.real->twist.head<3>();
  record_.est_dcm = comm.real->dcm;
  record_.est_dcm_covariance = comm.real->dcm_covariance;
  record_.cmd_com = comm.commanded->pose.head<3>();
  record_.cmd_dcm = comm.commanded->dcm;
  record_.cmd_dcm_covariance = comm.commanded->dcm_covariance;
  record_.real_status = comm.real_status.bits();
  record_.commanded_status = comm.commanded_status.bits();

  // the DCM reference: where the robot-side kinematics put the CoM at the start
  if (first_tick_) {
    controller_->setStance(ankle_anchor_[0], ankle_anchor_[1], record_.raw_com.head<2>());
  }

  // controller: torques for the next tick
  switch (config_.dcm_source) {
    case DcmSource::kTrue:
      record_.controller_dcm = record_.truth.dcm;
      break;
    case DcmSource::kEstimated:
      record_.controller_dcm = record_.est_dcm;
      break;
    case DcmSource::kRaw:
      record_.controller_dcm = record_.raw_dcm;
      break;
  }
  const ControllerOutput& u = controller_->update(enc.q, enc.dq, record_.controller_dcm, load, dt);
  for (int i = 0; i < n_joints_; ++i) {
    d->ctrl[actuator_of_[static_cast<std::size_t>(i)]] = u.torque[i];
  }
  q_cmd_prev_ = q_cmd_;
  q_cmd_ = u.q_command;
  record_.cop_desired = u.cop_desired;
  record_.cop_clamped = u.cop_clamped;

  // fall: pelvis too low or its z axis tilted too far
  const Eigen::Vector4d& q = record_.truth.pelvis_quaternion;
  const double cos_tilt = 1.0 - 2.0 * (q[1] * q[1] + q[2] * q[2]);
  record_.fell = record_.fell || record_.truth.pelvis_position.z() < config_.fall_height ||
                 cos_tilt < cos_fall_tilt_;
  first_tick_ = false;
  return record_;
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

#include "ow/robot/robot_pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ow {

namespace {

// a foot without weight for this long has swung (a step; a hop's flight or a bounce lasts
// milliseconds, a humanoid's swing tenths of a second): its old anchor is no guide to where it
// landed (s)
constexpr double kStepTime = 0.1;

constexpr FlagName kRobotFlagNames[] = {
    {static_cast<std::uint32_t>(RobotFlag::kTimestampRejected), "timestamp_rejected"},
    {static_cast<std::uint32_t>(RobotFlag::kJointPositionRejected), "joint_position_rejected"},
    {static_cast<std::uint32_t>(RobotFlag::kJointVelocityRejected), "joint_velocity_rejected"},
    {static_cast<std::uint32_t>(RobotFlag::kCommandedRejected), "commanded_rejected"},
    {static_cast<std::uint32_t>(RobotFlag::kWrenchRejected), "wrench_rejected"},
    {static_cast<std::uint32_t>(RobotFlag::kNoStanceFoot), "no_stance_foot"},
    {static_cast<std::uint32_t>(RobotFlag::kGyroMissing), "gyro_missing"},
    {static_cast<std::uint32_t>(RobotFlag::kImuAttitudeMissing), "imu_attitude_missing"},
    {static_cast<std::uint32_t>(RobotFlag::kAttitudeInitialized), "attitude_initialized"},
    {static_cast<std::uint32_t>(RobotFlag::kAttitudeRestarted), "attitude_restarted"},
    {static_cast<std::uint32_t>(RobotFlag::kFootReanchored), "foot_reanchored"},
    {static_cast<std::uint32_t>(RobotFlag::kFootLevelled), "foot_levelled"},
    {static_cast<std::uint32_t>(RobotFlag::kFeetPlaced), "feet_placed"},
    {static_cast<std::uint32_t>(RobotFlag::kTimestampGap), "timestamp_gap"},
    {static_cast<std::uint32_t>(RobotFlag::kClockRestarted), "clock_restarted"},
    {static_cast<std::uint32_t>(RobotFlag::kJointPositionImplausible),
     "joint_position_implausible"},
    {static_cast<std::uint32_t>(RobotFlag::kComOffsetFrozen), "com_offset_frozen"},
    {static_cast<std::uint32_t>(RobotFlag::kComOffsetGated), "com_offset_gated"},
    {static_cast<std::uint32_t>(RobotFlag::kComOffsetClamped), "com_offset_clamped"},
};

std::string invalid(const std::string& what) {
  return "RobotPipelineModel: " + what;
}

// An empty string if the description's feet and IMU link fit `robot`, else what is wrong.
std::string checkDescription(const RobotModel& robot, const RobotDescription& d) {
  const char* side[2] = {"left", "right"};
  for (int i = 0; i < 2; ++i) {
    const FootDescription& f = d.feet[static_cast<std::size_t>(i)];
    const std::string foot = std::string("feet[") + side[i] + "]";
    if (robot.linkIndex(f.link) < 0) {
      return foot + ".link: expected a link of '" + robot.source + "', got '" + f.link + "'";
    }
    if (!(f.x_min < f.x_max) || !(f.y_min < f.y_max) || !std::isfinite(f.x_max - f.x_min) ||
        !std::isfinite(f.y_max - f.y_min) || !std::isfinite(f.z)) {
      return foot + ": expected a finite sole rectangle with x_min < x_max and y_min < y_max";
    }
    if (!f.F_p_S.allFinite() || !(f.F_p_S.z() > f.z)) {
      return foot + ".F_p_S: expected a finite sensor origin above the sole (z > " +
             std::to_string(f.z) + ")";
    }
  }
  if (robot.linkIndex(d.imu_link) < 0) {
    return "imu_link: expected a link of '" + robot.source + "', got '" + d.imu_link + "'";
  }
  if (!(d.wrench_range.minCoeff() > 0.0)) return "wrench_range: expected every axis > 0";
  return {};
}

// An empty string if the pipeline's own settings are valid, else the first bad one.
std::string checkConfig(const RobotPipelineConfig& c) {
  const ContactConfig& k = c.contacts;
  if (!(k.stance_load_threshold > 0.0) || !std::isfinite(k.stance_load_threshold)) {
    return "contacts.stance_load_threshold: expected a finite number > 0";
  }
  if (!(k.cop_edge_margin >= 0.0) || !std::isfinite(k.cop_edge_margin)) {
    return "contacts.cop_edge_margin: expected a finite number >= 0";
  }
  if (!(k.sole_compliance.minCoeff() >= 0.0) || !k.sole_compliance.allFinite()) {
    return "contacts.sole_compliance: expected finite numbers >= 0";
  }
  if (!(k.sole_time_constant >= 0.0) || !std::isfinite(k.sole_time_constant)) {
    return "contacts.sole_time_constant: expected a finite number >= 0";
  }
  const BaseAttitudeConfig& a = c.attitude;
  if (!(a.imu_orientation_stddev > 0.0) || !(a.kinematic_orientation_stddev > 0.0) ||
      !std::isfinite(a.imu_orientation_stddev + a.kinematic_orientation_stddev)) {
    return "attitude: expected finite orientation standard deviations > 0";
  }
  if (!(a.gate_probability > 0.0 && a.gate_probability < 1.0)) {
    return "attitude.gate_probability: expected a number in (0, 1)";
  }
  if (a.max_kinematic_rejections < 1) return "attitude.max_kinematic_rejections: expected >= 1";
  if (a.drift_min_rejections < 3) return "attitude.drift_min_rejections: expected >= 3";
  if (!(c.joint_angle_variance >= 0.0) || !(c.joint_velocity_variance >= 0.0) ||
      !std::isfinite(c.joint_angle_variance + c.joint_velocity_variance)) {
    return "joint_angle_variance, joint_velocity_variance: expected finite numbers >= 0";
  }
  if (!(c.joint_limit_margin >= 0.0)) return "joint_limit_margin: expected a number >= 0";
  if (std::string e = c.com_offset.validate(); !e.empty()) return e;
  return c.comm.estimator.validate();
}

// The CoMM's input from a leg odometry's output and the IMU sample at `stamp`.
ComInput comInput(double stamp, const LegOdometryOutput& odometry, const ImuSensor& imu) noexcept {
  ComInput in;
  in.stamp = stamp;
  in.W_T_M = odometry.W_T_M;
  in.W_v_M = odometry.W_v_M;
  in.imu = imu;
  in.W_r_IM = odometry.W_r_IM;
  in.kinematic_covariance = odometry.covariance;
  return in;
}

LegOdometryConfig odometryConfig(const RobotPipelineModel& m, bool with_noise) {
  LegOdometryConfig c;
  c.left_foot_link = m.description().feet[0].link;
  c.right_foot_link = m.description().feet[1].link;
  c.imu_link = m.description().imu_link;
  if (with_noise) {
    c.joint_angle_variance = m.config().joint_angle_variance;
    c.joint_velocity_variance = m.config().joint_velocity_variance;
  }
  return c;
}

}  // namespace

const char* toString(RobotFlag f) noexcept {
  for (const FlagName& n : kRobotFlagNames) {
    if (n.bit == static_cast<std::uint32_t>(f)) return n.name;
  }
  return "unknown";
}

const char* describe(RobotStatus s, char* buf, int size) noexcept {
  return describeFlags(s.bits(), kRobotFlagNames, buf, size);
}

SoleGeometry FootDescription::soleGeometry() const noexcept {
  SoleGeometry g;
  g.x_min = x_min - F_p_S.x();
  g.x_max = x_max - F_p_S.x();
  g.y_min = y_min - F_p_S.y();
  g.y_max = y_max - F_p_S.y();
  g.sensor_height = F_p_S.z() - z;
  g.F_p_S = F_p_S;
  return g;
}

RobotPipelineModel::RobotPipelineModel(std::shared_ptr<const RobotModel> robot,
                                       RobotDescription description,
                                       std::vector<std::string> joint_names,
                                       RobotPipelineConfig config)
    : robot_(std::move(robot)),
      description_(std::move(description)),
      joint_names_(std::move(joint_names)),
      config_(std::move(config)) {
  if (!robot_) throw std::invalid_argument(invalid("expected a robot model, got null"));
  for (const std::string& error : {checkDescription(*robot_, description_), checkConfig(config_)}) {
    if (!error.empty()) throw std::invalid_argument(invalid(error));
  }
  const JointIndexMap map(*robot_, joint_names_);  // throws naming an unknown or missing joint
  plausibleAngles(map);
  for (std::size_t i = 0; i < 2; ++i) soles_[i] = description_.feet[i].soleGeometry();
  // the fused attitude takes the gyro's datasheet figures the CoMM uses
  const ComEstimatorConfig& e = config_.comm.estimator;
  attitude_ = config_.attitude;
  attitude_.gyro_noise_density = e.gyro_noise_density;
  attitude_.gyro_bias_random_walk = e.gyro_bias_random_walk;
  attitude_.initial_gyro_bias_stddev = e.initial_gyro_bias_stddev;
  B_R_I_ = e.M_q_I.toEigen().normalized().toRotationMatrix();
  I_R_B_ = B_R_I_.transpose();
}

void RobotPipelineModel::plausibleAngles(const JointIndexMap& map) {
  const auto n = static_cast<Eigen::Index>(joint_names_.size());
  q_lower_ = Eigen::VectorXd::Constant(n, -std::numeric_limits<double>::infinity());
  q_upper_ = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());
  for (int i = 0; i < map.size(); ++i) {
    const int qi = map.modelIndex(i);
    if (qi < 0) continue;  // a fixed joint the source lists
    const JointLimits& l = robot_->links[robot_->movable_links[qi]].limits;
    if (!l.has_position_limits || !(l.lower <= l.upper)) continue;
    q_lower_[i] = l.lower - config_.joint_limit_margin;
    q_upper_[i] = l.upper + config_.joint_limit_margin;
  }
}

RobotInput RobotPipelineModel::makeInput() const {
  RobotInput in;
  const auto n = static_cast<Eigen::Index>(joint_names_.size());
  in.q = in.dq = in.q_cmd = in.dq_cmd = Eigen::VectorXd::Zero(n);
  in.imu.linear_acceleration = Eigen::Vector3d(0.0, 0.0, config_.comm.estimator.gravity);
  return in;
}

RobotPipeline::RobotPipeline(const RobotPipelineModel& model)
    : model_(&model),
      real_(model.robot(), model.jointNames(), odometryConfig(model, true)),
      commanded_(model.robot(), model.jointNames(), odometryConfig(model, false)),
      attitude_(model.attitudeConfig(), model.B_R_I()),
      comm_(model.config().comm),
      offset_(model.config().com_offset) {
  // the estimates exist (not initialized) before the first tick: a caller may read them at once
  real_corrected_ = comm_.real().estimate();
  for (int i = 0; i < 2; ++i) {
    foot_link_[i] =
        model.robot().linkIndex(model.description().feet[static_cast<std::size_t>(i)].link);
  }
  out_.com_offset_covariance = offset_.covariance();
  out_.real = &real_corrected_;
  out_.commanded = &comm_.commanded().estimate();
  out_.real_status.set(UpdateFlag::kNotInitialized);
  out_.commanded_status = out_.real_status;
}

void RobotPipeline::setFootPoses(const Eigen::Vector3d& W_p_left, const Eigen::Matrix3d& W_R_left,
                                 const Eigen::Vector3d& W_p_right,
                                 const Eigen::Matrix3d& W_R_right) noexcept {
  real_.setFootAnchors(W_p_left, W_R_left, W_p_right, W_R_right);
  commanded_.setFootAnchors(W_p_left, W_R_left, W_p_right, W_R_right);
  const auto& feet = model_->description().feet;
  floor_z_ = 0.5 * ((W_p_left + W_R_left * feet[0].soleCentre()).z() +
                    (W_p_right + W_R_right * feet[1].soleCentre()).z());
  feet_given_ = true;
}

const RobotOutput& RobotPipeline::update(const RobotInput& in) noexcept {
  const bool fused = model_->config().base_orientation == BaseOrientationSource::kFused;
  out_.status = RobotStatus{};
  // time: a stamp not after the last accepted one rejects the whole tick, nothing changes
  if (!acceptStamp(in.stamp)) return out_;
  // screen: usable IMU channels, finite joints; nothing can start without the kinematics
  const ImuChannels imu = screen(in);
  if (!started_ && !joints_ok_) return out_;
  // contacts: loads, CoPs, flat / rolling, the soles' tilt, the stance weights
  classifyContacts(in);
  // first tick: the feet where the caller put them, else on the floor
  if (!started_ && !feet_given_) placeFeet(in, imu);
  // fused attitude: landed feet re-anchored or levelled, then the gyro's propagation
  if (fused) {
    updateAnchors();
    propagateAttitude(in, imu);
  }
  // the real robot's leg odometry, then the flat stance foot and the IMU correct the attitude
  realOdometryStep(in, imu);
  if (fused) correctAttitude(imu);
  // the commanded robot, then both CoM estimators
  commandedOdometryStep(in);
  estimateCom(in);
  // the real robot's CoM offset from the ankle CoPs, added to its CoM and DCM
  estimateComOffset();
  started_ = true;
  out_.stamp = in.stamp;
  return out_;
}

bool RobotPipeline::acceptStamp(double stamp) noexcept {
  // the CoMM's rules: not finite, not after the last (until the clock is taken as restarted),
  // closer than min_period: rejected, the tick ends here
  const ComEstimatorConfig& c = model_->config().comm.estimator;
  const double gap = stamp - out_.stamp;
  const bool behind = started_ && !(gap > 0.0);
  const bool restarted =
      behind && std::isfinite(stamp) && clock_back_.observe(stamp) >= c.max_consecutive_rejections;
  UpdateStatus rejected;
  if (!std::isfinite(stamp)) {
    rejected.set(UpdateFlag::kTimestampInvalid);
  } else if (behind && !restarted) {
    rejected.set(UpdateFlag::kTimestampNotIncreasing);
  } else if (started_ && !behind && gap < c.min_period) {
    rejected.set(UpdateFlag::kTimestampTooClose);
  }
  if (rejected.bits() != 0) {
    out_.status.set(RobotFlag::kTimestampRejected);
    out_.real_status = out_.commanded_status = rejected;
    return false;
  }
  clock_back_.clear();
  // a new clock: the CoM estimators start again on it; the attitude and the odometry are not
  // propagated over a restart or a gap beyond reset_timeout (one nominal period instead)
  if (restarted) {
    comm_.clear();
    out_.status.set(RobotFlag::kClockRestarted);
  }
  if (started_ && !restarted && gap > c.reset_timeout) out_.status.set(RobotFlag::kTimestampGap);
  const bool propagate = started_ && !restarted && gap <= c.reset_timeout;
  dt_ = propagate ? gap : c.nominal_period;
  return true;
}

RobotPipeline::ImuChannels RobotPipeline::screen(const RobotInput& in) noexcept {
  ImuChannels imu;
  // the gyro as the CoMM screens it: finite and inside its full scale
  imu.gyro =
      insideFullScale(in.imu.angular_velocity, model_->config().comm.estimator.gyro_full_scale);
  const double n = in.imu.orientation.norm();
  imu.attitude = in.imu.orientation.allFinite() &&
                 std::abs(n - 1.0) <= model_->config().comm.estimator.quaternion_norm_tolerance;
  if (imu.attitude) imu.W_q_I = in.imu.orientation.toEigen().normalized();
  if (!imu.gyro) out_.status.set(RobotFlag::kGyroMissing);
  if (!imu.attitude) out_.status.set(RobotFlag::kImuAttitudeMissing);
  const bool q_finite = in.q.allFinite();
  joints_ok_ = q_finite && model_->jointsPlausible(in.q);
  if (!q_finite) out_.status.set(RobotFlag::kJointPositionRejected);
  if (q_finite && !joints_ok_) out_.status.set(RobotFlag::kJointPositionImplausible);
  if (!in.dq.allFinite()) out_.status.set(RobotFlag::kJointVelocityRejected);
  if (!in.q_cmd.allFinite() || !in.dq_cmd.allFinite()) {
    out_.status.set(RobotFlag::kCommandedRejected);
  }
  return imu;
}

void RobotPipeline::classifyContacts(const RobotInput& in) noexcept {
  const ContactConfig& cc = model_->config().contacts;
  const double beta = dt_ / (dt_ + cc.sole_time_constant);
  for (std::size_t i = 0; i < 2; ++i) {
    FootState& foot = out_.feet[i];
    const Wrench& w = in.ankle_wrench[i];
    // a reading that is not finite or beyond the sensor's range (a corrupt word; at the range it
    // is saturated, which footContact knows): the foot keeps its last contact (a dropped sample
    // must not look like a foot that lifted and landed again)
    const Wrench& range = model_->description().wrench_range;
    if (!w.allFinite() || (w.cwiseAbs().array() > range.array()).any()) {
      out_.status.set(RobotFlag::kWrenchRejected);
      continue;
    }
    // the normal load (the leg pushes the foot down: −f_z) and whether it carries weight
    foot.load = std::max(-w[2], 0.0);
    foot.weight = foot.load > cc.stance_load_threshold ? foot.load : 0.0;
    foot.loaded = foot.weight > 0.0;
    if (!foot.loaded) {
      // unloaded: the sole relaxes towards flat, no CoP, no pivot
      foot.F_tilt *= 1.0 - beta;
      foot.flat = false;
      foot.F_p_cop.setZero();
      pivots_[i].active = false;
      continue;
    }
    const FootContact fc =
        footContact(w, model_->sole(static_cast<int>(i)), model_->description().wrench_range,
                    cc.stance_load_threshold, cc.cop_edge_margin, cc.sole_compliance);
    // the sole settles into its static tilt with its time constant; a foot on its edge is
    // pivoting, not compressing its sole: its tilt restarts from the static value once flat
    if (fc.flat) {
      foot.F_tilt += beta * (fc.F_tilt - foot.F_tilt);
    } else {
      foot.F_tilt = fc.F_tilt;
    }
    foot.flat = fc.flat;
    foot.F_p_cop = fc.F_p_cop;
    // a loaded foot whose CoP is near an edge may be rolling: the odometry swings it about its CoP
    pivots_[i].active = !fc.flat;
    pivots_[i].F_p = fc.F_p_cop;
  }
  weight_ = {out_.feet[0].weight, out_.feet[1].weight};
  if (weight_[0] + weight_[1] <= 0.0) {
    weight_ = {1.0, 1.0};  // airborne: keep both anchors
    out_.status.set(RobotFlag::kNoStanceFoot);
  }
  odometry_weight_ = weight_;
}

void RobotPipeline::placeFeet(const RobotInput& in, const ImuChannels& imu) noexcept {
  // the feet in B at the first tick's joints, turned by the IMU's attitude (identity without one)
  real_.update(in.q, in.dq, weight_, OdometryOrientation::kStanceFoot);
  const Eigen::Matrix3d R = imu.attitude
                                ? Eigen::Matrix3d(imu.W_q_I.toRotationMatrix() * model_->I_R_B())
                                : Eigen::Matrix3d::Identity();
  std::array<Eigen::Vector3d, 2> p, sole_centre;
  std::array<Eigen::Matrix3d, 2> F;
  for (int i = 0; i < 2; ++i) {
    p[i] = R * real_.B_p_foot(i);
    F[i] = levelled(R * real_.B_R_foot(i));  // the sole horizontal, heading kept
    sole_centre[i] =
        p[i] + F[i] * model_->description().feet[static_cast<std::size_t>(i)].soleCentre();
  }
  // origin midway between the sole centres, on the floor
  const Eigen::Vector3d shift = -0.5 * (sole_centre[0] + sole_centre[1]);
  setFootPoses(p[0] + shift, F[0], p[1] + shift, F[1]);
  out_.status.set(RobotFlag::kFeetPlaced);
}

void RobotPipeline::updateAnchors() noexcept {
  // a foot that lands again after carrying no weight is anchored where the kinematics put it
  // now (through the other foot), not where it stood before it lifted — once the CoMM accepted
  // the last tick's kinematics as they were: a foot that dipped below the load threshold during
  // an encoder glitch had been re-anchored through the glitch and kept it for good
  // (fault_encoder_glitch: 13 of 20 seeds ended 5-9 mm off)
  const bool suspect = out_.real_status.kinematicsDoubted() || !last_odometry_ok_;
  std::array<double, 2> lowered{0.0, 0.0};  // how far each foot's anchor was put down (m)
  for (std::size_t i = 0; i < 2; ++i) {
    if (weight_[i] > 0.0 && last_weight_[i] <= 0.0 && attitude_.initialized()) {
      // (a bounce of a foot still waiting keeps what its first touchdown ended)
      stepped_[i] = (reanchor_pending_[i] && stepped_[i]) || unloaded_time_[i] >= kStepTime;
      reanchor_pending_[i] = true;
    }
    unloaded_time_[i] = weight_[i] > 0.0 ? 0.0 : unloaded_time_[i] + dt_;
    // (or at once, doubted or not, when a foot that swung is the only one with weight: its stale
    // anchor, where it stood before its swing, would then be the base pose's only source, a
    // stride or two off — walk_forward seed 10 jumped 0.33 m back, the CoMM gated that, and the
    // doubt kept the re-anchoring waiting to the fall. After a hop or a bounce the foot is near
    // its old anchor, and the doubt, an impact's, is worth waiting for)
    const bool alone = weight_[1 - i] <= 0.0;
    if (reanchor_pending_[i] && weight_[i] > 0.0 && (!suspect || (alone && stepped_[i]))) {
      real_.reanchorFoot(static_cast<int>(i));
      reanchor_pending_[i] = false;
      level_pending_[i] = true;
      out_.status.set(RobotFlag::kFootReanchored);
    } else if (level_pending_[i] && out_.feet[i].flat) {
      lowered[i] = levelFoot(static_cast<int>(i));
      level_pending_[i] = false;
      out_.status.set(RobotFlag::kFootLevelled);
    }
    last_weight_[i] = weight_[i];
  }
  // a foot waiting to be re-anchored stands somewhere its anchor does not say: it does not take
  // part in the anchoring meanwhile (unless it is the only one), or the base pose it is then
  // re-anchored from would carry its stale anchor
  odometry_weight_ = weight_;
  for (std::size_t i = 0; i < 2; ++i) {
    if (reanchor_pending_[i] && weight_[1 - i] > 0.0) odometry_weight_[i] = 0.0;
  }
  // a foot put down on the floor moves the kinematic CoM by its share of the anchoring at once;
  // the real CoMM's estimate moves with it (that is the odometry's frame, not the robot, moving)
  const std::array<double, 2> w = normalizedWeights(odometry_weight_);
  const double down = w[0] * lowered[0] + w[1] * lowered[1];
  if (down != 0.0) comm_.translateReal(Eigen::Vector3d(0.0, 0.0, -down));
}

double RobotPipeline::levelFoot(int i) noexcept {
  // levelled on its first flat tick; with level_floor also put on the floor the soles started on
  real_.levelFoot(i);
  if (!model_->config().level_floor) return 0.0;
  const double z_before = real_.footPosition(i).z();
  real_.setFootHeight(i, model_->description().feet[static_cast<std::size_t>(i)].soleCentre(),
                      floor_z_);
  return z_before - real_.footPosition(i).z();
}

void RobotPipeline::propagateAttitude(const RobotInput& in, const ImuChannels& imu) noexcept {
  if (!attitude_.initialized()) {
    // the first tick: the attitude starts from the stance foot's orientation
    real_.update(in.q, in.dq, odometry_weight_, OdometryOrientation::kStanceFoot);
    attitude_.reset(real_.output().W_R_B_stance);
    out_.status.set(RobotFlag::kAttitudeInitialized);
    return;
  }
  // without a gyro sample the legs give the rate, the stance foot taken at rest (last tick's
  // odometry; the bias added back, since predict removes it): holding the last gyro sample
  // through a 50 ms dropout during a push had turned the attitude by 13 mrad. A leg rate the
  // gyro could not have measured (not finite or beyond its full scale: a finite joint rate of
  // 1e306 rad/s) is no rate of the base: the rate is unknown, as over a gap
  const ComEstimatorConfig& e = model_->config().comm.estimator;
  Eigen::Vector3d I_omega = in.imu.angular_velocity;
  bool rate_unknown = false;
  if (!imu.gyro) {
    const Eigen::Vector3d legs = model_->I_R_B() * real_.output().B_omega_B_stance;
    rate_unknown = !insideFullScale(legs, e.gyro_full_scale);
    I_omega = (rate_unknown ? Eigen::Vector3d::Zero() : legs) + attitude_.gyroBias();
  }
  // a gap beyond max_period (a late sample, a clock jump): the rate between is unknown
  const bool gap = dt_ > e.max_period;
  attitude_.predict(I_omega, dt_, gap || rate_unknown ? kGapRateStddev : 0.0);
}

void RobotPipeline::realOdometryStep(const RobotInput& in, const ImuChannels& imu) noexcept {
  switch (model_->config().base_orientation) {
    case BaseOrientationSource::kFused:
      real_.update(in.q, in.dq, odometry_weight_, OdometryOrientation::kGiven,
                   attitude_.baseOrientation(), attitude_.baseAngularVelocity(), &pivots_);
      break;
    case BaseOrientationSource::kImu:
      // the last valid IMU attitude (I → B through the mounting) and its rate
      if (imu.attitude) {
        const Eigen::Matrix3d W_R_I = imu.W_q_I.toRotationMatrix();
        last_W_R_B_ = W_R_I * model_->I_R_B();
        if (imu.gyro) last_W_omega_ = W_R_I * in.imu.angular_velocity;
      }
      real_.update(in.q, in.dq, odometry_weight_, OdometryOrientation::kGiven, last_W_R_B_,
                   last_W_omega_);
      break;
    case BaseOrientationSource::kStanceFoot:
      real_.update(in.q, in.dq, odometry_weight_, OdometryOrientation::kStanceFoot);
      break;
  }
  const LegOdometryOutput& r = real_.output();
  last_odometry_ok_ = joints_ok_ && r.W_T_M.allFinite();
  out_.stance_foot = r.stance_foot;
  if (!last_odometry_ok_) return;  // the outputs keep the last finite kinematics (flagged)
  out_.W_T_B = r.W_T_B;
  out_.W_T_M = r.W_T_M;
  out_.W_r_IM = r.W_r_IM;
  out_.kinematic_covariance = r.covariance;
  if (r.W_v_M.allFinite() && r.W_v_B.allFinite()) {
    out_.W_v_B = r.W_v_B;
    out_.W_v_M = r.W_v_M;
  }
  // each loaded foot's CoP in W, through the current kinematics
  const Eigen::Matrix3d R = r.W_T_B.topLeftCorner<3, 3>();
  for (int i = 0; i < 2; ++i) {
    FootState& foot = out_.feet[static_cast<std::size_t>(i)];
    foot.W_p = r.W_T_B.topRightCorner<3, 1>() + R * real_.B_p_foot(i);
    foot.W_p_cop = foot.loaded
                       ? Eigen::Vector3d(r.W_T_B.topRightCorner<3, 1>() +
                                         R * (real_.B_p_foot(i) + real_.B_R_foot(i) * foot.F_p_cop))
                       : Eigen::Vector3d::Zero();
  }
}

void RobotPipeline::correctAttitude(const ImuChannels& imu) noexcept {
  // the heavier stance foot's orientation corrects the attitude while it is flat (and the joints
  // are finite); the IMU attitude whenever there is one
  const LegOdometryOutput& real = real_.output();
  const bool stance_flat = joints_ok_ && out_.feet[static_cast<std::size_t>(real.stance_foot)].flat;
  // the flat foot's orientation is its anchored one tilted by the sole's compliance (built
  // only when a flat foot is there to correct the attitude)
  Eigen::Matrix3d W_R_B_stance = real.W_R_B_stance;
  const Eigen::Vector3d& F_tilt = out_.feet[static_cast<std::size_t>(real.stance_foot)].F_tilt;
  const double tilt_angle = F_tilt.norm();
  if (stance_flat && tilt_angle > 0.0) {
    const Eigen::Matrix3d F_R_tilt =
        Eigen::AngleAxisd(tilt_angle, F_tilt / tilt_angle).toRotationMatrix();
    W_R_B_stance = real.W_R_F_stance * F_R_tilt * real.W_R_F_stance.transpose() * W_R_B_stance;
  }
  const int restarts = attitude_.restarts();
  attitude_.correct(imu.attitude ? &imu.W_q_I : nullptr, stance_flat ? &W_R_B_stance : nullptr);
  if (attitude_.restarts() != restarts) out_.status.set(RobotFlag::kAttitudeRestarted);
  out_.stance_foot_flat = stance_flat;
}

void RobotPipeline::commandedOdometryStep(const RobotInput& in) noexcept {
  // a foot that lands again is anchored where the commanded kinematics put it now (last tick's
  // pass, through the other foot): without it the commanded robot's feet stayed where they
  // started, and walking 2 m forward its CoM stayed within 0.2 m of the start (walk_forward)
  for (std::size_t i = 0; i < 2; ++i) {
    if (weight_[i] > 0.0 && commanded_last_weight_[i] <= 0.0) {
      commanded_.reanchorFoot(static_cast<int>(i));
    }
    commanded_last_weight_[i] = weight_[i];
  }
  // the command being applied, through the same stance weights
  const LegOdometryOutput& c =
      commanded_.update(in.q_cmd, in.dq_cmd, weight_, OdometryOrientation::kStanceFoot);
  if (c.W_T_M.allFinite() && c.W_v_M.allFinite()) {
    out_.W_T_Mc = c.W_T_M;
    out_.W_v_Mc = c.W_v_M;
  }
}

void RobotPipeline::estimateCom(const RobotInput& in) noexcept {
  // each odometry's own values (NaN where the joints were: the CoMM leaves those out itself);
  // the commanded odometry has no joint noise, so its covariance is NaN and the CoMM's
  // configured standard deviations apply. Joint angles beyond their limits are no measurement:
  // their finite kinematics are left out as NaN ones are, the lever arm and the covariance too
  // (a knee read at 1000 rad had initialized the real CoMM 14 cm off; an ankle's lever arm
  // jumping with it had driven its velocity to 1.2 m/s in 8 ticks)
  ComInput real = comInput(in.stamp, real_.output(), in.imu);
  if (!joints_ok_) {
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    real.W_T_M.setConstant(nan);
    real.W_v_M.setConstant(nan);
    real.W_r_IM.setConstant(nan);
    real.kinematic_covariance.setConstant(nan);
  }
  const ComModuleOutput o = comm_.update(real, comInput(in.stamp, commanded_.output(), in.imu));
  out_.commanded = o.commanded;
  out_.real_status = o.real_status;
  out_.commanded_status = o.commanded_status;
}

}  // namespace ow

namespace ow {

double RobotPipeline::updateZmp() noexcept {
  // the ankle sensors do not weigh the feet below them: each loaded foot's CoP under its load,
  // plus the foot link's weight at its CoM (a foot of 1 kg with its CoM 20 mm ahead of the
  // ankle moves the ZMP of a 40 kg robot by 1 mm)
  const Eigen::Matrix3d R = out_.W_T_B.topLeftCorner<3, 3>();
  const Eigen::Vector3d p_B = out_.W_T_B.topRightCorner<3, 1>();
  const double g = model_->config().comm.estimator.gravity;
  double force = 0.0;
  Eigen::Vector2d moment = Eigen::Vector2d::Zero();
  for (int i = 0; i < 2; ++i) {
    const FootState& f = out_.feet[static_cast<std::size_t>(i)];
    if (!f.loaded) continue;
    const Link& foot = model_->robot().links[static_cast<std::size_t>(foot_link_[i])];
    const Eigen::Vector3d W_c_foot = p_B + R * (real_.B_p_foot(i) + real_.B_R_foot(i) * foot.L_p_C);
    force += f.load + foot.mass * g;
    moment += f.load * f.W_p_cop.head<2>() + foot.mass * g * W_c_foot.head<2>();
  }
  // kept from the last tick unless this one's kinematics and wrenches give a finite one (a NaN
  // joint leaves the feet's poses NaN: the fuzzer's finding)
  const Eigen::Vector2d zmp = moment / force;
  if (force > 0.0 && zmp.allFinite()) out_.zmp = zmp;
  return force;
}

void RobotPipeline::offsetObservability(double supported, ComOffsetObservation& o) const noexcept {
  // standing on flat feet: a rolling foot's CoP is on an edge, not where the weight is
  o.disturbed = !(supported > 0.0);  // no foot loaded
  for (const FootState& f : out_.feet) o.disturbed = o.disturbed || (f.loaded && !f.flat);
  // this tick's inputs: the CoMM took its kinematics as they were, the joints and the wrenches
  // were read, the feet carry the robot's weight (not in flight, not an impact's peak)
  const UpdateStatus st = out_.real_status;
  const ComEstimatorConfig& e = model_->config().comm.estimator;
  const double weight = model_->robot().total_mass * e.gravity;
  o.observable =
      comm_.real().initialized() && st.accepted() && !st.kinematicsDoubted() &&
      !st.has(UpdateFlag::kInitialized) && !st.has(UpdateFlag::kReset) && last_odometry_ok_ &&
      !out_.status.has(RobotFlag::kWrenchRejected) &&
      std::abs(supported - weight) <= model_->config().com_offset.load_tolerance * weight;
}

void RobotPipeline::estimateComOffset() noexcept {
  // the observation: the ZMP, the CoMM's (uncorrected) CoM and velocity
  const ComEstimate& e = comm_.real().estimate();
  ComOffsetObservation o;
  const double supported = updateZmp();
  o.zmp = out_.zmp;
  o.com = e.pose.head<2>();
  o.com_velocity = e.twist.head<2>();
  o.dcm_time_constant = e.dcm_time_constant;
  offsetObservability(supported, o);
  switch (offset_.update(o, dt_)) {
    case ComOffsetResult::kFrozen:
      out_.status.set(RobotFlag::kComOffsetFrozen);
      break;
    case ComOffsetResult::kGated:
      out_.status.set(RobotFlag::kComOffsetGated);
      break;
    case ComOffsetResult::kClamped:
      out_.status.set(RobotFlag::kComOffsetClamped);
      break;
    case ComOffsetResult::kDisabled:
    case ComOffsetResult::kUpdated:
      break;
  }
  // the real robot's estimate with the offset: CoM and DCM moved by δ, their variances by P_δ
  out_.com_offset = offset_.offset();
  out_.com_offset_covariance = offset_.covariance();
  real_corrected_ = e;
  real_corrected_.pose.head<2>() += out_.com_offset;
  real_corrected_.dcm.head<2>() += out_.com_offset;
  real_corrected_.pose_covariance.topLeftCorner<2, 2>() += out_.com_offset_covariance;
  real_corrected_.dcm_covariance.topLeftCorner<2, 2>() += out_.com_offset_covariance;
}

}  // namespace ow

#include "ow/estimator/com_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ow/estimator/chi_squared.hpp"

// Process model (DESIGN.md): the IMU's specific force, rotated to W with the filtered orientation,
// plus gravity, plus the rigid-body lever-arm terms ω̇×r + ω×(ω×r), drives the CoM; the
// accelerometer bias is a state. The CoM also moves relative to the pelvis when the limbs move
// (2ω×ṙ + r̈): those terms are NOT modelled; they are covered by the process noise
// `unmodeled_accel_density`, added to the accelerometer noise density.

namespace ow {

namespace {

constexpr double kPi = 3.14159265358979323846;

/// gain of a first-order low-pass of cut-off `hz` sampled every dt (backward Euler)
double lowPassGain(double dt, double hz) noexcept {
  return dt / (dt + 1.0 / (2.0 * kPi * hz));
}

// white acceleration density of the constant-velocity model: the commanded robot's (no IMU), or
// the real robot's during an IMU dropout
double constantVelocityAccelDensity(const ComEstimatorConfig& c) noexcept {
  return c.use_imu ? c.imu_dropout_accel_density : c.kinematics_only_accel_density;
}

bool finite(double v) {
  return std::isfinite(v);
}

// Axis i's measurement covariance of the kinematic [c, ċ]: the input's when it carries one, else
// the configured standard deviations.
Eigen::Matrix2d kinematicAxisCovariance(const ComInput& in, bool given_cov, int i,
                                        const ComEstimatorConfig& c) noexcept {
  Eigen::Matrix2d R;
  if (given_cov) {
    R << in.kinematic_covariance(i, i), in.kinematic_covariance(i, 3 + i),
        in.kinematic_covariance(3 + i, i), in.kinematic_covariance(3 + i, 3 + i);
  } else {
    R << c.kinematic_position_stddev * c.kinematic_position_stddev, 0.0, 0.0,
        c.kinematic_velocity_stddev * c.kinematic_velocity_stddev;
  }
  return R;
}

// true if every entry of m is NaN: the input carries no covariance (ComInput's default)
bool allNaN(const Eigen::Matrix<double, 6, 6>& m) noexcept {
  return m.array().isNaN().all();
}

// true if the per-axis 2×2 blocks of [c; ċ] that the filter uses are finite, symmetric and
// positive definite, and the whole matrix finite and symmetric
bool usableKinematicCovariance(const Eigen::Matrix<double, 6, 6>& m,
                               const ComEstimatorConfig& c) noexcept {
  if (!m.allFinite()) return false;
  const double scale = std::max(m.cwiseAbs().maxCoeff(), 1e-300);
  if ((m - m.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) return false;
  // a variance beyond the plausible range squared is no measurement's (1.8e308 overflowed the
  // DCM covariance to Inf, fuzz/com_tick)
  const double max_a = c.max_com_distance * c.max_com_distance;
  const double max_d = c.max_com_speed * c.max_com_speed;
  for (int i = 0; i < 3; ++i) {
    const double a = m(i, i), d = m(3 + i, 3 + i), b = m(i, 3 + i);
    if (!(a > 0.0 && d > 0.0 && a * d - b * b > 0.0 && a <= max_a && d <= max_d)) return false;
  }
  return true;
}

// The two-tier gate of one kinematic group (position or velocity) from its NIS summed over `dof`
// components: beyond gate × gate_downweight_factor the group is rejected; between the gate and
// that, it is used with its noise inflated by `scale` = NIS / gate, so that its NIS equals the
// gate (a Huber-type update: a model error the process noise does not cover pulls the state
// less, but is not ignored until the filter has to reset). No components: neither.
struct GroupGate {
  bool rejected = false;
  bool downweighted = false;
  double scale = 1.0;
};

GroupGate gateGroup(double nis, int dof, const std::array<double, 7>& gate,
                    double factor) noexcept {
  GroupGate g;
  if (dof <= 0) return g;
  g.rejected = nis > factor * gate[dof];
  g.downweighted = !g.rejected && nis > gate[dof];
  if (g.downweighted) g.scale = nis / gate[dof];
  return g;
}

std::string positive(const char* name, double v) {
  if (finite(v) && v > 0.0) return {};
  return std::string("ComEstimatorConfig.") + name + " must be a finite number > 0, got " +
         std::to_string(v);
}

std::string nonNegative(const char* name, double v) {
  if (finite(v) && v >= 0.0) return {};
  return std::string("ComEstimatorConfig.") + name + " must be a finite number >= 0, got " +
         std::to_string(v);
}

// Maps a small global rotation error δθ (W) to ZYX Euler angle errors, δrpy = E⁻¹ δθ, where
// δθ = E δrpy with E = [cψ cθ, −sψ, 0; sψ cθ, cψ, 0; −sθ, 0, 1]. E⁻¹ in closed form, the sines and
// cosines read off R = Rz(ψ) Ry(θ) Rx(φ) (R00 = cψ cθ, R10 = sψ cθ, R20 = −sθ); like the angles
// it is singular at cos θ = 0 (the yaw then from `rpy`, the entries through 1/cos θ infinite).
Eigen::Matrix3d eulerRateInverse(const Eigen::Matrix3d& R, const Eigen::Vector3d& rpy) {
  const double cp = std::sqrt(R(0, 0) * R(0, 0) + R(1, 0) * R(1, 0));
  const double sp = std::clamp(-R(2, 0), -1.0, 1.0);
  // at ±90° pitch the angles' covariance is unbounded: cos θ floored, so it is huge, not Inf
  const double inv_cp = 1.0 / std::max(cp, 1e-9);
  double cy, sy;
  if (cp > 1e-12) {
    cy = R(0, 0) * inv_cp;
    sy = R(1, 0) * inv_cp;
  } else {
    cy = std::cos(rpy.z());
    sy = std::sin(rpy.z());
  }
  const double tp = sp * inv_cp;
  Eigen::Matrix3d E_inv;
  E_inv << cy * inv_cp, sy * inv_cp, 0.0,  //
      -sy, cy, 0.0,                        //
      cy * tp, sy * tp, 1.0;
  return E_inv;
}

}  // namespace

std::string ComEstimatorConfig::validate() const {
  for (const std::string& e : {
           positive("nominal_period", nominal_period),
           positive("max_period", max_period),
           positive("reset_timeout", reset_timeout),
           positive("accel_noise_density", accel_noise_density),
           nonNegative("accel_bias_random_walk", accel_bias_random_walk),
           positive("gyro_noise_density", gyro_noise_density),
           nonNegative("gyro_bias_random_walk", gyro_bias_random_walk),
           nonNegative("unmodeled_accel_density", unmodeled_accel_density),
           nonNegative("unmodeled_accel_relative_density", unmodeled_accel_relative_density),
           positive("initial_accel_bias_stddev", initial_accel_bias_stddev),
           positive("initial_gyro_bias_stddev", initial_gyro_bias_stddev),
           positive("kinematic_position_stddev", kinematic_position_stddev),
           positive("kinematic_velocity_stddev", kinematic_velocity_stddev),
           positive("kinematic_orientation_stddev", kinematic_orientation_stddev),
           positive("imu_orientation_stddev", imu_orientation_stddev),
           positive("angular_accel_cutoff_hz", angular_accel_cutoff_hz),
           nonNegative("relative_motion_cutoff_hz", relative_motion_cutoff_hz),
           nonNegative("accel_input_cutoff_hz", accel_input_cutoff_hz),
           positive("kinematics_only_accel_density", kinematics_only_accel_density),
           nonNegative("imu_hold_time", imu_hold_time),
           positive("imu_dropout_accel_density", imu_dropout_accel_density),
           positive("nominal_com_height", nominal_com_height),
           positive("gravity", gravity),
           positive("quaternion_norm_tolerance", quaternion_norm_tolerance),
           positive("rotation_orthonormality_tolerance", rotation_orthonormality_tolerance),
           positive("accel_full_scale", accel_full_scale),
           positive("gyro_full_scale", gyro_full_scale),
           positive("min_period", min_period),
           positive("max_com_distance", max_com_distance),
           positive("max_com_speed", max_com_speed),
           positive("max_lever_arm", max_lever_arm),
       }) {
    if (!e.empty()) return e;
  }
  if (max_period < nominal_period) {
    return "ComEstimatorConfig.max_period must be >= nominal_period (" +
           std::to_string(nominal_period) + "), got " + std::to_string(max_period);
  }
  if (min_period > nominal_period) {
    return "ComEstimatorConfig.min_period must be <= nominal_period (" +
           std::to_string(nominal_period) + "), got " + std::to_string(min_period);
  }
  if (reset_timeout < max_period) {
    return "ComEstimatorConfig.reset_timeout must be >= max_period (" + std::to_string(max_period) +
           "), got " + std::to_string(reset_timeout);
  }
  if (!finite(support_height)) return "ComEstimatorConfig.support_height must be finite";
  if (!(dcm_height_tolerance > 0.0 && dcm_height_tolerance <= 1.0)) {
    return "ComEstimatorConfig.dcm_height_tolerance must be in (0, 1], got " +
           std::to_string(dcm_height_tolerance);
  }
  if (!(gate_probability > 0.0 && gate_probability < 1.0)) {
    return "ComEstimatorConfig.gate_probability must be in (0, 1), got " +
           std::to_string(gate_probability);
  }
  if (!(gate_downweight_factor >= 1.0) || !finite(gate_downweight_factor)) {
    return "ComEstimatorConfig.gate_downweight_factor must be a finite number >= 1, got " +
           std::to_string(gate_downweight_factor);
  }
  if (max_consecutive_rejections < 1) {
    return "ComEstimatorConfig.max_consecutive_rejections must be >= 1, got " +
           std::to_string(max_consecutive_rejections);
  }
  if (quaternion_norm_tolerance >= 1.0) {
    return "ComEstimatorConfig.quaternion_norm_tolerance must be < 1, got " +
           std::to_string(quaternion_norm_tolerance);
  }
  if (!M_q_I.allFinite() || std::abs(M_q_I.norm() - 1.0) > 1e-6) {
    return "ComEstimatorConfig.M_q_I must be a unit quaternion (w, x, y, z), norm " +
           std::to_string(M_q_I.norm());
  }
  if (!M_p_I.allFinite()) return "ComEstimatorConfig.M_p_I must be finite";
  return {};
}

ComEstimatorModel::ComEstimatorModel(const ComEstimatorConfig& config) : config_(config) {
  const std::string error = config_.validate();
  if (!error.empty()) throw std::invalid_argument(error);
  gate_[0] = 0.0;
  for (int k = 1; k <= 6; ++k) gate_[k] = chiSquaredQuantile(config_.gate_probability, k);
  M_q_I_ = config_.M_q_I.toEigen().normalized();
  I_R_M_ = M_q_I_.conjugate().toRotationMatrix();
}

ComEstimatorModel ComEstimatorModel::withoutImu() const {
  ComEstimatorConfig c = config_;
  c.use_imu = false;
  return ComEstimatorModel(c);
}

ComEstimator::ComEstimator(const ComEstimatorModel& model) noexcept : model_(&model) {
  // an orientation gated too long restarts from the more precise of the two measurements
  const ComEstimatorConfig& c = model.config();
  restart_from_imu_ = c.use_imu && c.imu_orientation_stddev <= c.kinematic_orientation_stddev;
  restart_sigma_ = restart_from_imu_ ? c.imu_orientation_stddev : c.kinematic_orientation_stddev;
  orientation_.configure(
      orientationNoiseOf(c), model.gateThreshold()[3],
      restart_from_imu_ ? OrientationSource::kImu : OrientationSource::kKinematic);
  clear();
}

void ComEstimator::clear() noexcept {
  initialized_ = false;
  rejections_ = 0;
  velocity_rejections_ = 0;
  orientation_unused_ = 0;
  out_ = ComEstimate{};
  last_stamp_ = 0.0;
  clock_back_.clear();
}

void ComEstimator::translate(const Eigen::Vector3d& W_d) noexcept {
  if (!initialized_ || !W_d.allFinite()) return;
  for (int i = 0; i < 3; ++i) {
    AxisKf::State x = axes_[i].state();
    x(0) += W_d(i);
    axes_[i].reset(x, axes_[i].covariance());
  }
  out_.pose.head<3>() += W_d;
  out_.dcm += W_d;
}

UpdateStatus ComEstimator::update(double stamp, const HomogeneousTransformation& W_T_M,
                                  const CartesianVelocity& W_v_M, const ImuSensor& imu) noexcept {
  ComInput in;
  in.stamp = stamp;
  in.W_T_M = W_T_M;
  in.W_v_M = W_v_M;
  in.imu = imu;
  return update(in);
}

void ComEstimator::resetTranslation(const ComInput& in, bool given_cov,
                                    const Eigen::Vector3d& W_bias,
                                    const Eigen::Vector3d* W_velocity) noexcept {
  const ComEstimatorConfig& c = model_->config();
  for (int i = 0; i < 3; ++i) {
    AxisKf::StateMatrix P0 = AxisKf::StateMatrix::Zero();
    P0(0, 0) = given_cov ? in.kinematic_covariance(i, i)
                         : c.kinematic_position_stddev * c.kinematic_position_stddev;
    P0(1, 1) = W_velocity != nullptr ? axes_[i].covariance()(1, 1)
               : given_cov           ? in.kinematic_covariance(3 + i, 3 + i)
                                     : c.kinematic_velocity_stddev * c.kinematic_velocity_stddev;
    P0(2, 2) = c.initial_accel_bias_stddev * c.initial_accel_bias_stddev;
    const double v = W_velocity != nullptr ? (*W_velocity)(i) : in.W_v_M(i);
    axes_[i].reset(AxisKf::State(in.W_T_M(i, 3), v, W_bias(i)), P0);
    // the reported covariance the same, its own velocity variance kept with the velocity
    const double reported_vv = reported_[i](1, 1);
    reported_[i] = P0;
    if (W_velocity != nullptr) reported_[i](1, 1) = reported_vv;
  }
}

bool ComEstimator::initialize(const ComInput& in, const Screened& sc, UpdateStatus& st) noexcept {
  const ComEstimatorConfig& c = model_->config();
  const Eigen::Vector3d v = in.W_v_M.head<3>();
  // an implausible sample is not a state: position, velocity and one orientation usable
  if (!sc.position_ok || !sc.velocity_ok || (!sc.has_q_imu && !sc.has_q_kin)) return false;
  // translation: state from the kinematics, zero bias
  resetTranslation(in, sc.covariance_ok, Eigen::Vector3d::Zero());
  // orientation: from the IMU's attitude if usable, else from the kinematics
  if (sc.has_q_imu) {
    orientation_.reset(sc.q_imu, c.imu_orientation_stddev);
  } else {
    orientation_.reset(sc.q_kin, c.kinematic_orientation_stddev);
  }
  const Eigen::Matrix3d R = orientation_.orientation().toRotationMatrix();
  if (sc.accel_ok) {
    last_f_ = in.imu.linear_acceleration;
  } else {
    last_f_ = R.transpose() * Eigen::Vector3d(0.0, 0.0, c.gravity);  // at rest
  }
  last_gyro_ = sc.gyro_ok ? in.imu.angular_velocity : Eigen::Vector3d::Zero();
  last_omega_W_ = R * last_gyro_;
  omega_dot_W_.setZero();
  last_velocity_ = v;
  last_r_ = sc.lever_arm_ok ? in.W_r_IM : Eigen::Vector3d::Constant(NAN);
  relative_velocity_.reset(Eigen::Vector3d::Zero());
  accel_input_started_ = false;  // the first update starts the input low-pass at its sample
  last_stamp_ = in.stamp;
  rejections_ = 0;
  velocity_rejections_ = 0;
  orientation_unused_ = 0;
  accel_missing_ = gyro_missing_ = 0.0;
  imu_translation_ = c.use_imu;
  initialized_ = true;
  computeOutputs(last_f_, last_gyro_, Eigen::Vector3d::Zero(), st);
  out_.stamp = in.stamp;
  return true;
}

struct ComEstimator::Snapshot {
  std::array<AxisKf::State, 3> x;
  std::array<AxisKf::StateMatrix, 3> P;
  std::array<AxisKf::StateMatrix, 3> reported;
  OrientationFilter::Snapshot orientation;
  Eigen::Vector3d last_omega_W, omega_dot_W, last_r, last_f, last_gyro;
  TwoPoleLowPass relative_velocity, accel_input;
  bool accel_input_started;
};

double ComEstimator::advanceTime(const ComInput& in, const Screened& sc,
                                 UpdateStatus& st) noexcept {
  const ComEstimatorConfig& c = model_->config();
  // reject non-increasing or too close, reset after a timeout (without valid measurements the
  // old state is kept and the next valid tick resets), flag a jump
  const double dt = in.stamp - last_stamp_;
  if (!(dt > 0.0)) {
    if (clock_back_.observe(in.stamp) < c.max_consecutive_rejections) {
      st.set(UpdateFlag::kTimestampNotIncreasing);
      return 0.0;
    }
    // the clock went back and stayed there: a new clock, the state re-initialized on it
    st.set(UpdateFlag::kClockRestarted);
    clock_back_.clear();
    if (initialize(in, sc, st)) st.set(UpdateFlag::kReset);
    return 0.0;
  }
  clock_back_.clear();
  if (dt < c.min_period) {
    st.set(UpdateFlag::kTimestampTooClose);
    return 0.0;
  }
  if (dt > c.max_period) st.set(UpdateFlag::kTimestampJump);
  if (dt > c.reset_timeout) {
    if (initialize(in, sc, st)) st.set(UpdateFlag::kReset);
    return 0.0;
  }
  last_stamp_ = in.stamp;
  // an IMU channel missing for longer than imu_hold_time is not held any more: the translation
  // predicts as a constant-velocity model, the orientation with the kinematic rate
  accel_missing_ = sc.accel_ok ? 0.0 : accel_missing_ + dt;
  gyro_missing_ = sc.gyro_ok ? 0.0 : gyro_missing_ + dt;
  imu_translation_ = c.use_imu && accel_missing_ <= c.imu_hold_time;
  return dt;
}

ComEstimator::Snapshot ComEstimator::snapshot() const noexcept {
  return Snapshot{{axes_[0].state(), axes_[1].state(), axes_[2].state()},
                  {axes_[0].covariance(), axes_[1].covariance(), axes_[2].covariance()},
                  reported_,
                  orientation_.snapshot(),
                  last_omega_W_,
                  omega_dot_W_,
                  last_r_,
                  last_f_,
                  last_gyro_,
                  relative_velocity_,
                  accel_input_,
                  accel_input_started_};
}

UpdateStatus ComEstimator::update(const ComInput& in) noexcept {
  UpdateStatus st;
  if (!finite(in.stamp)) {
    st.set(UpdateFlag::kTimestampInvalid);
    return st;
  }
  // screen: the IMU's channels and attitude, the kinematic pose's rotation and components
  const Screened sc = screen(in, st);

  // first valid tick initializes
  if (!initialized_) {
    st.set(initialize(in, sc, st) ? UpdateFlag::kInitialized : UpdateFlag::kNotInitialized);
    return st;
  }

  // time: the step since the last tick, or the tick ends here (rejected, or a reset)
  const double dt = advanceTime(in, sc, st);
  if (!(dt > 0.0)) return st;
  // keep every piece of state, to put it back should anything turn non-finite
  const Snapshot saved = snapshot();

  // orientation: gyro propagation, corrected by the IMU attitude and the kinematic rotation
  const Eigen::Vector3d gyro = propagateOrientation(in, sc, dt, st);
  // what depends on dt alone, computed again only when dt changes (to the bit)
  updateStepConstants(dt);
  // translation, one filter per axis (the bias lives in W, so the axes decouple): predict with
  // the IMU-derived CoM acceleration (2.1, 2.2)
  const Eigen::Vector3d f = sc.accel_ok ? in.imu.linear_acceleration : last_f_;
  if (sc.accel_ok) last_f_ = f;
  Eigen::Vector3d lever_acc = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_in = inputAcceleration(in, sc, f, gyro, lever_acc);
  if (!imu_translation_) {
    a_in.setZero();
    accel_input_started_ = false;  // the input low-pass starts again when the IMU is back
  }
  const ComAxisProcessMatrices& pm = imu_translation_ ? process_ : process_kinematic_;
  for (int i = 0; i < 3; ++i) axes_[i].predict(pm.F, pm.B, AxisKf::Input(a_in(i)), pm.Q);
  predictReportedCovariance(pm, a_in);
  // correct with the kinematic CoM position and velocity (2.3-2.8), each group gated on the
  // normalized innovation squared summed over the three axes
  const bool gated = correctPerAxis(in, sc.mask, sc.covariance_ok, st);
  // recover: a non-finite result undone, repeated rejections reset the position (the velocity)
  recover(saved, gated, in, sc, st);

  // outputs
  computeOutputs(f, gyro, lever_acc, st);
  const Eigen::Vector3d velocity = out_.twist.head<3>();
  if (!imu_translation_) {
    // kinematics only: acceleration from the filtered velocity
    out_.acceleration = (velocity - last_velocity_) * step_.rate;
    out_.dcm_velocity = velocity + out_.dcm_time_constant * out_.acceleration;
  }
  last_velocity_ = velocity;
  out_.stamp = in.stamp;
  return st;
}

ComEstimator::Screened ComEstimator::screen(const ComInput& in, UpdateStatus& st) const noexcept {
  Screened sc;
  screenImu(in.imu, model_->config(), sc, st);
  screenKinematics(in, sc, st);
  return sc;
}

void ComEstimator::screenImu(const ImuSensor& imu, const ComEstimatorConfig& c, Screened& sc,
                             UpdateStatus& st) noexcept {
  if (!c.use_imu) return;
  // each channel: NaN/Inf, then at or beyond its full scale (saturated, or a corrupt word)
  const auto channel = [&](const Eigen::Vector3d& v, double full_scale, UpdateFlag non_finite,
                           UpdateFlag out_of_range) {
    if (!v.allFinite()) {
      st.set(non_finite);
      return false;
    }
    if (!insideFullScale(v, full_scale)) {
      st.set(out_of_range);
      return false;
    }
    return true;
  };
  sc.accel_ok = channel(imu.linear_acceleration, c.accel_full_scale, UpdateFlag::kImuAccelRejected,
                        UpdateFlag::kImuAccelOutOfRange);
  sc.gyro_ok = channel(imu.angular_velocity, c.gyro_full_scale, UpdateFlag::kImuGyroRejected,
                       UpdateFlag::kImuGyroOutOfRange);
  // the attitude: finite, near unit norm (normalized)
  const double n = imu.orientation.norm();
  if (!imu.orientation.allFinite() || !(std::abs(n - 1.0) <= c.quaternion_norm_tolerance)) {
    st.set(UpdateFlag::kImuOrientationRejected);
    return;
  }
  if (std::abs(n - 1.0) > 1e-9) st.set(UpdateFlag::kImuOrientationNormalized);
  sc.q_imu = imu.orientation.toEigen();
  sc.q_imu.coeffs() /= n;
  sc.has_q_imu = true;
}

void ComEstimator::screenKinematics(const ComInput& in, Screened& sc,
                                    UpdateStatus& st) const noexcept {
  const ComEstimatorConfig& c = model_->config();
  // the rotation: orthonormal
  const Eigen::Matrix3d R = in.W_T_M.topLeftCorner<3, 3>();
  if (R.allFinite() &&
      (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <=
          c.rotation_orthonormality_tolerance &&
      R.determinant() > 0.0) {
    sc.q_kin = Eigen::Quaterniond(R).normalized() * model_->M_q_I();
    sc.has_q_kin = true;
  } else {
    st.set(UpdateFlag::kPoseRotationRejected);
  }
  // position and velocity components: finite, and where a robot's CoM can be
  sc.position_ok = sc.velocity_ok = true;
  for (int i = 0; i < 3; ++i) {
    const double p = in.W_T_M(i, 3), v = in.W_v_M(i);
    sc.mask[i][0] = std::abs(p) <= c.max_com_distance;
    sc.mask[i][1] = std::abs(v) <= c.max_com_speed;
    sc.position_ok = sc.position_ok && sc.mask[i][0];
    sc.velocity_ok = sc.velocity_ok && sc.mask[i][1];
    if (!finite(p)) st.set(UpdateFlag::kPositionNonFinite);
    if (!finite(v)) st.set(UpdateFlag::kVelocityNonFinite);
    if (finite(p) && !sc.mask[i][0]) st.set(UpdateFlag::kPositionImplausible);
    if (finite(v) && !sc.mask[i][1]) st.set(UpdateFlag::kVelocityImplausible);
  }
  // the optional inputs: absent (all NaN), usable, or rejected and flagged
  sc.covariance_ok = usableKinematicCovariance(in.kinematic_covariance, c);
  if (!sc.covariance_ok && !allNaN(in.kinematic_covariance)) {
    st.set(UpdateFlag::kCovarianceRejected);
  }
  sc.angular_rate_ok = insideFullScale(in.W_v_M.tail<3>(), c.gyro_full_scale);
  if (!sc.angular_rate_ok) st.set(UpdateFlag::kAngularVelocityRejected);
  sc.lever_arm_ok = in.W_r_IM.allFinite() && in.W_r_IM.norm() <= c.max_lever_arm;
  if (!sc.lever_arm_ok && !in.W_r_IM.array().isNaN().all()) {
    st.set(UpdateFlag::kLeverArmRejected);
  }
}

Eigen::Vector3d ComEstimator::propagateOrientation(const ComInput& in, const Screened& sc,
                                                   double dt, UpdateStatus& st) noexcept {
  // the gyro (the last good sample when rejected); kinematics only: the kinematic rate
  const ComEstimatorConfig& c = model_->config();
  Eigen::Vector3d gyro = sc.gyro_ok ? in.imu.angular_velocity : last_gyro_;
  const Eigen::Vector3d W_w = in.W_v_M.tail<3>();
  if (!c.use_imu) {
    gyro = sc.angular_rate_ok ? Eigen::Vector3d(orientation_.orientation().conjugate() * W_w)
                              : last_gyro_;
  } else if (gyro_missing_ > c.imu_hold_time && sc.angular_rate_ok) {
    // no gyro for longer than imu_hold_time: the kinematic rate, the bias added back (predict
    // takes it off)
    gyro = orientation_.orientation().conjugate() * W_w + orientation_.gyroBias();
  }
  if (c.use_imu ? sc.gyro_ok : sc.angular_rate_ok) last_gyro_ = gyro;
  orientation_.predict(gyro, dt, dt > c.max_period ? kGapRateStddev : 0.0);
  const Eigen::Quaterniond predicted = orientation_.orientation();
  const int gated_before = orientation_.gatedRun().count;
  const OrientationCorrection oc =
      orientation_.correct(sc.has_q_imu ? &sc.q_imu : nullptr, sc.has_q_kin ? &sc.q_kin : nullptr);
  if (oc.gated) st.set(UpdateFlag::kOrientationGated);
  if (oc.singular) st.set(UpdateFlag::kNumericalFailure);
  // the more precise measurement gated too long, the other one (if any) not siding with the
  // filter (a spike integrated, a bias step): restart from it, the bias corrected by the drift
  // its gated run showed
  const bool ref_gated = orientation_.gatedRun().count > gated_before;
  const Eigen::Quaterniond* other = restart_from_imu_ ? (sc.has_q_kin ? &sc.q_kin : nullptr)
                                                      : (sc.has_q_imu ? &sc.q_imu : nullptr);
  const bool other_sides_with_filter =
      other != nullptr &&
      other->angularDistance(predicted) <= other->angularDistance(orientation_.gatedRun().last);
  orientation_unused_ = ref_gated && !other_sides_with_filter ? orientation_unused_ + 1 : 0;
  if (orientation_unused_ >= c.max_consecutive_rejections && orientation_.restart(restart_sigma_)) {
    st.set(UpdateFlag::kOrientationReset);
    orientation_unused_ = 0;
  }
  return gyro;
}

void ComEstimator::updateStepConstants(double dt) noexcept {
  if (dt == step_.dt) return;
  const ComEstimatorConfig& c = model_->config();
  step_.dt = dt;
  step_.rate = 1.0 / dt;
  step_.angular_accel_gain = lowPassGain(dt, c.angular_accel_cutoff_hz);
  step_.relative_motion_gain =
      c.relative_motion_cutoff_hz > 0.0 ? lowPassGain(dt, c.relative_motion_cutoff_hz) : 0.0;
  step_.accel_input_gain =
      c.accel_input_cutoff_hz > 0.0 ? lowPassGain(dt, c.accel_input_cutoff_hz) : 0.0;
  // kinematics only (no IMU, or its accelerometer missing): constant velocity driven by white
  // acceleration, bias decoupled
  const double a_k = constantVelocityAccelDensity(c);
  const double q_k = a_k * a_k;
  discretizeComAxis(dt, q_k, 0.0, process_kinematic_);
  process_kinematic_.F.col(2).head<2>().setZero();
  if (c.use_imu) {
    const double q_a = c.accel_noise_density * c.accel_noise_density +
                       c.unmodeled_accel_density * c.unmodeled_accel_density;
    const double q_b = c.accel_bias_random_walk * c.accel_bias_random_walk;
    discretizeComAxis(dt, q_a, q_b, process_);
  } else {
    process_ = process_kinematic_;
  }
}

void ComEstimator::predictReportedCovariance(const ComAxisProcessMatrices& pm,
                                             const Eigen::Vector3d& a_in) noexcept {
  // the unmodeled acceleration of density κ|a_in,i| on axis i, discretized as the process noise
  // is (exactly, for the step), added to the process model's own
  const double kappa = model_->config().unmodeled_accel_relative_density;
  for (int i = 0; i < 3; ++i) {
    AxisKf::StateMatrix Q = pm.Q;
    if (kappa > 0.0) {
      const double q_u = kappa * kappa * a_in(i) * a_in(i);
      ComAxisProcessMatrices unmodeled;
      discretizeComAxis(step_.dt, q_u, 0.0, unmodeled);
      Q += unmodeled.Q;
    }
    AxisKf::predictCovariance(pm.F, Q, reported_[i]);
  }
}

Eigen::Vector3d ComEstimator::inputAcceleration(const ComInput& in, const Screened& sc,
                                                const Eigen::Vector3d& f,
                                                const Eigen::Vector3d& gyro,
                                                Eigen::Vector3d& lever_acc) noexcept {
  const ComEstimatorConfig& c = model_->config();
  const double rate = step_.rate;  // 1/dt: the rates below are differences times it
  // angular velocity in W and its low-passed derivative (for ω̇ × r)
  const Eigen::Matrix3d W_R_I = orientation_.orientation().toRotationMatrix();
  const Eigen::Vector3d omega_W = W_R_I * (gyro - orientation_.gyroBias());
  omega_dot_W_ += step_.angular_accel_gain * ((omega_W - last_omega_W_) * rate - omega_dot_W_);
  last_omega_W_ = omega_W;
  lever_acc.setZero();
  if (!c.use_imu) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d r =
      sc.lever_arm_ok ? in.W_r_IM : Eigen::Vector3d(-(W_R_I * model_->I_R_M()) * c.M_p_I);
  if (c.lever_arm_terms) lever_acc = omega_dot_W_.cross(r) + omega_W.cross(omega_W.cross(r));
  // the CoM's motion relative to the IMU from the kinematics (2ω×ṙ_B + r̈_B in W): the lever
  // arm's rate minus its rigid part, low-passed (encoder quantization makes the raw rate
  // impulsive), differentiated by the filter's input
  if (c.relative_motion_cutoff_hz > 0.0 && sc.lever_arm_ok) {
    if (last_r_.allFinite()) {
      const Eigen::Vector3d v_rel = (in.W_r_IM - last_r_) * rate - omega_W.cross(in.W_r_IM);
      const Eigen::Vector3d before = relative_velocity_.out;
      lever_acc += (relative_velocity_.step(v_rel, step_.relative_motion_gain) - before) * rate;
    }
    last_r_ = in.W_r_IM;
  }
  // no accelerometer sample: the input's last low-passed value, not a held raw sample, which
  // carries the pelvis's structural vibration (±2 m/s² standing) the low-pass is there for
  if (!sc.accel_ok && accel_input_started_ && c.accel_input_cutoff_hz > 0.0) {
    return accel_input_.out;
  }
  // a = W_R_I f + g + ω̇×r + ω×(ω×r); the bias term −b is in F; then the input low-pass
  Eigen::Vector3d a_in = W_R_I * f + Eigen::Vector3d(0.0, 0.0, -c.gravity) + lever_acc;
  if (c.accel_input_cutoff_hz > 0.0) {
    if (!accel_input_started_) {
      accel_input_.reset(a_in);
      accel_input_started_ = true;
    }
    a_in = accel_input_.step(a_in, step_.accel_input_gain);
  }
  return a_in;
}

void ComEstimator::recover(const Snapshot& saved, bool gated, const ComInput& in,
                           const Screened& sc, UpdateStatus& st) noexcept {
  const ComEstimatorConfig& c = model_->config();
  // never let a non-finite value into the state: every piece of it back as it was
  bool finite_state = orientation_.orientation().coeffs().allFinite() && omega_dot_W_.allFinite() &&
                      accel_input_.out.allFinite() && relative_velocity_.out.allFinite();
  for (int i = 0; i < 3; ++i) {
    finite_state = finite_state && axes_[i].state().allFinite() &&
                   axes_[i].covariance().allFinite() && reported_[i].allFinite();
  }
  if (!finite_state) {
    for (int i = 0; i < 3; ++i) axes_[i].reset(saved.x[i], saved.P[i]);
    reported_ = saved.reported;
    orientation_.restore(saved.orientation);
    last_omega_W_ = saved.last_omega_W;
    omega_dot_W_ = saved.omega_dot_W;
    last_r_ = saved.last_r;
    last_f_ = saved.last_f;
    last_gyro_ = saved.last_gyro;
    relative_velocity_ = saved.relative_velocity;
    accel_input_ = saved.accel_input;
    accel_input_started_ = saved.accel_input_started;
    st.set(UpdateFlag::kNumericalFailure);
  }
  const Eigen::Vector3d W_bias(axes_[0].state()(2), axes_[1].state()(2), axes_[2].state()(2));
  // a velocity rejected tick after tick is the state's, not the kinematics' (an acceleration
  // integrated that was not the CoM's): position and velocity again from the kinematics
  velocity_rejections_ = st.has(UpdateFlag::kVelocityGated) ? velocity_rejections_ + 1 : 0;
  if (velocity_rejections_ >= c.max_consecutive_rejections && sc.position_ok && sc.velocity_ok) {
    resetTranslation(in, sc.covariance_ok, W_bias);
    st.set(UpdateFlag::kReset);
    velocity_rejections_ = rejections_ = 0;
    return;
  }
  // repeated rejections: re-initialize the position from the kinematics, its variance from the
  // measurement noise (bias, velocity and the velocity's variance kept: one finite-difference
  // velocity sample is far noisier than the IMU-propagated velocity; resetting to it threw the
  // estimate off by up to 1 m/s when the feet bounce, measured in push_forward_large)
  rejections_ = gated ? rejections_ + 1 : 0;
  if (rejections_ >= c.max_consecutive_rejections && sc.position_ok && sc.velocity_ok) {
    const Eigen::Vector3d W_velocity(axes_[0].state()(1), axes_[1].state()(1), axes_[2].state()(1));
    resetTranslation(in, sc.covariance_ok, W_bias, &W_velocity);
    st.set(UpdateFlag::kReset);
    rejections_ = 0;
  }
}

bool ComEstimator::correctPerAxis(const ComInput& in, const std::array<AxisKf::Mask, 3>& mask,
                                  bool given_cov, UpdateStatus& st) noexcept {
  const ComEstimatorConfig& c = model_->config();
  AxisKf::MeasurementMatrix H = AxisKf::MeasurementMatrix::Zero();
  H(0, 0) = 1.0;
  H(1, 1) = 1.0;
  double nis_pos = 0.0, nis_vel = 0.0;
  int dof_pos = 0, dof_vel = 0;
  bool singular = false;
  std::array<AxisKf::MeasurementCovariance, 3> R_axis;
  for (int i = 0; i < 3; ++i) {
    AxisKf::MeasurementCovariance& Rk = R_axis[static_cast<std::size_t>(i)];
    Rk = kinematicAxisCovariance(in, given_cov, i, c);
    const AxisKf::Measurement z(in.W_T_M(i, 3), in.W_v_M(i));
    const KalmanUpdateResult r = axes_[i].innovate(z, H, Rk, mask[i]);
    if (r == KalmanUpdateResult::kSingular) singular = true;
    if (r != KalmanUpdateResult::kAccepted) continue;
    const AxisKf::Measurement& y = axes_[i].innovation();
    const AxisKf::MeasurementCovariance& S = axes_[i].innovationCovariance();
    if (mask[i][0]) {
      nis_pos += y(0) * y(0) / S(0, 0);
      ++dof_pos;
    }
    if (mask[i][1]) {
      nis_vel += y(1) * y(1) / S(1, 1);
      ++dof_vel;
    }
  }
  bool gated = false;
  if (singular) {
    st.set(UpdateFlag::kNumericalFailure);
  } else {
    const GroupGate pos =
        gateGroup(nis_pos, dof_pos, model_->gateThreshold(), c.gate_downweight_factor);
    const GroupGate vel =
        gateGroup(nis_vel, dof_vel, model_->gateThreshold(), c.gate_downweight_factor);
    const bool pos_gated = pos.rejected, vel_gated = vel.rejected;
    const bool pos_soft = pos.downweighted, vel_soft = vel.downweighted;
    if (pos_gated) st.set(UpdateFlag::kPositionGated);
    if (vel_gated) st.set(UpdateFlag::kVelocityGated);
    if (pos_soft) st.set(UpdateFlag::kPositionDownweighted);
    if (vel_soft) st.set(UpdateFlag::kVelocityDownweighted);
    gated = pos_gated || vel_gated;
    if (pos_soft || vel_soft) {
      // S' = s S per group: R' = s R + (s − 1) P (diagonal), the correlation kept
      const double sp = pos.scale;
      const double sv = vel.scale;
      for (int i = 0; i < 3; ++i) {
        const AxisKf::StateMatrix& P = axes_[i].covariance();
        AxisKf::MeasurementCovariance Rs = R_axis[static_cast<std::size_t>(i)];
        Rs(0, 0) = sp * Rs(0, 0) + (sp - 1.0) * P(0, 0);
        Rs(1, 1) = sv * Rs(1, 1) + (sv - 1.0) * P(1, 1);
        const double sc = std::sqrt(sp * sv);
        Rs(0, 1) *= sc;
        Rs(1, 0) *= sc;
        const AxisKf::Measurement z(in.W_T_M(i, 3), in.W_v_M(i));
        if (axes_[i].innovate(z, H, Rs, mask[i]) == KalmanUpdateResult::kSingular) singular = true;
      }
      if (singular) st.set(UpdateFlag::kNumericalFailure);
    }
    for (int i = 0; i < 3 && !singular; ++i) {
      AxisKf::Mask m = mask[i];
      if (pos_gated) m[0] = false;
      if (vel_gated) m[1] = false;
      if (!m[0] && !m[1]) continue;
      axes_[i].correct(m);
      axes_[i].correctCovariance(reported_[i]);
    }
  }
  return gated;
}

double ComEstimator::dcmTimeConstant(double com_z, double& db_dz, UpdateStatus& st) const noexcept {
  const ComEstimatorConfig& c = model_->config();
  db_dz = 0.0;
  if (c.dcm_height_mode == DcmHeightMode::kNominal) {
    return std::sqrt(c.nominal_com_height / c.gravity);
  }
  // implausible (not finite, or beyond the tolerance): the nominal height, flagged
  const double h = com_z - c.support_height;
  if (!(std::abs(h - c.nominal_com_height) <= c.dcm_height_tolerance * c.nominal_com_height)) {
    st.set(UpdateFlag::kDcmHeightFallback);
    return std::sqrt(c.nominal_com_height / c.gravity);
  }
  const double b = std::sqrt(h / c.gravity);
  db_dz = 0.5 / (c.gravity * b);  // d√(h/g)/dh
  return b;
}

Eigen::Matrix3d ComEstimator::dcmCovariance(double b,
                                            const Eigen::Vector3d& J_dcm_cz) const noexcept {
  // ζ_i = c_i + b(c_z) ċ_i: per axis J = [1, b, 0] on [c_i, ċ_i, bias_i], plus ∂ζ_i/∂c_z =
  // ∂b/∂c_z · ċ_i on the z axis's position. The axes' filters are independent (no cross-axis
  // covariance), so Σ = Σ_i J_i P_i J_iᵀ with J_i the 3×3 block of ζ with respect to axis i
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 3; ++i) {
    Eigen::Matrix3d J = Eigen::Matrix3d::Zero();  // ∂ζ / ∂[c_i, ċ_i, bias_i]
    J(i, 0) = 1.0;
    J(i, 1) = b;
    if (i == 2) J.col(0) += J_dcm_cz;
    cov += J * reported_[i] * J.transpose();
  }
  return 0.5 * (cov + cov.transpose());
}

void ComEstimator::computeOutputs(const Eigen::Vector3d& I_f, const Eigen::Vector3d& I_omega,
                                  const Eigen::Vector3d& lever_acc, UpdateStatus& st) noexcept {
  const ComEstimatorConfig& c = model_->config();
  const Eigen::Matrix3d W_R_I = orientation_.orientation().toRotationMatrix();
  const Eigen::Matrix3d W_R_M = W_R_I * model_->I_R_M();
  const Eigen::Matrix3d I3 = Eigen::Matrix3d::Identity();
  Eigen::Vector3d position, velocity, W_bias;
  for (int i = 0; i < 3; ++i) {
    position(i) = axes_[i].state()(0);
    velocity(i) = axes_[i].state()(1);
    W_bias(i) = axes_[i].state()(2);
  }

  // pose: position and ZYX angles, the angle covariance mapped from the rotation-vector error
  out_.pose.head<3>() = position;
  const Eigen::Vector3d rpy = rollPitchYaw(W_R_M);
  out_.pose.tail<3>() = rpy;
  out_.orientation =
      Quaternion::fromEigen(orientation_.orientation() * model_->M_q_I().conjugate());
  out_.pose_covariance.setZero();
  for (int i = 0; i < 3; ++i) out_.pose_covariance(i, i) = reported_[i](0, 0);
  const Eigen::Matrix3d E_inv = eulerRateInverse(W_R_M, rpy);
  out_.pose_covariance.bottomRightCorner<3, 3>() =
      orientation_.orientationVariance() * E_inv * E_inv.transpose();

  // twist: filtered CoM velocity and bias-corrected angular velocity in W
  const double sampled_gyro_var = c.gyro_noise_density * c.gyro_noise_density / c.nominal_period;
  out_.twist.head<3>() = velocity;
  out_.twist.tail<3>() = W_R_I * (I_omega - orientation_.gyroBias());
  out_.twist_covariance.setZero();
  for (int i = 0; i < 3; ++i) out_.twist_covariance(i, i) = reported_[i](1, 1);
  out_.twist_covariance.bottomRightCorner<3, 3>() =
      (sampled_gyro_var + orientation_.gyroBiasVariance()) * I3;

  // acceleration from the bias-corrected specific force
  out_.acceleration = imu_translation_
                          ? Eigen::Vector3d(W_R_I * I_f - W_bias +
                                            Eigen::Vector3d(0.0, 0.0, -c.gravity) + lever_acc)
                          : Eigen::Vector3d::Zero();

  // DCM time constant b = √(Δz / g), from the filtered CoM height or the nominal one
  double db_dz = 0.0;  // ∂b/∂c_z: 1/(2 g b) with the filtered height, 0 with the nominal one
  const double b = dcmTimeConstant(position.z(), db_dz, st);
  out_.dcm_time_constant = b;

  // DCM ζ = c + b ċ and ζ̇ = ċ + b c̈ (J = [0, 1, −b] per axis plus the sampled accelerometer
  // noise)
  const double a_k = constantVelocityAccelDensity(c);
  const double sampled_acc_var =
      imu_translation_ ? c.accel_noise_density * c.accel_noise_density / c.nominal_period
                       : a_k * a_k / c.nominal_period;
  out_.dcm = position + b * velocity;
  out_.dcm_velocity = velocity + b * out_.acceleration;
  out_.dcm_covariance = dcmCovariance(b, db_dz * velocity);
  out_.dcm_velocity_covariance.setZero();
  for (int i = 0; i < 3; ++i) {
    const AxisKf::StateMatrix& P = reported_[i];
    const double bb = imu_translation_ ? b : 0.0;
    out_.dcm_velocity_covariance(i, i) =
        P(1, 1) - 2.0 * bb * P(1, 2) + bb * bb * P(2, 2) + b * b * sampled_acc_var;
  }
  out_.accel_bias = W_R_I.transpose() * W_bias;
  out_.gyro_bias = orientation_.gyroBias();
}

}  // namespace ow

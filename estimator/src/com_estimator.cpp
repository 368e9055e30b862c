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

bool finite(double v) {
  return std::isfinite(v);
}

// true if every entry is finite: 0·x is 0 for a finite x and NaN for an infinite or NaN one, so
// the sum of the products is exactly 0 iff all entries are finite (no branch per entry)
template <typename Derived>
bool allFinite(const Eigen::DenseBase<Derived>& x) noexcept {
  return (x.derived().array() * 0.0).sum() == 0.0;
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
  const double inv_cp = 1.0 / cp;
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
           positive("nominal_com_height", nominal_com_height),
           positive("gravity", gravity),
           positive("quaternion_norm_tolerance", quaternion_norm_tolerance),
           positive("rotation_orthonormality_tolerance", rotation_orthonormality_tolerance),
       }) {
    if (!e.empty()) return e;
  }
  if (max_period < nominal_period) {
    return "ComEstimatorConfig.max_period must be >= nominal_period (" +
           std::to_string(nominal_period) + "), got " + std::to_string(max_period);
  }
  if (reset_timeout < max_period) {
    return "ComEstimatorConfig.reset_timeout must be >= max_period (" + std::to_string(max_period) +
           "), got " + std::to_string(reset_timeout);
  }
  if (!finite(support_height)) return "ComEstimatorConfig.support_height must be finite";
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
  const ComEstimatorConfig& c = model.config();
  OrientationNoise noise;
  noise.gyro_noise_density = c.gyro_noise_density;
  noise.gyro_bias_random_walk = c.gyro_bias_random_walk;
  noise.initial_gyro_bias_stddev = c.initial_gyro_bias_stddev;
  noise.imu_orientation_stddev = c.imu_orientation_stddev;
  noise.kinematic_orientation_stddev = c.kinematic_orientation_stddev;
  orientation_.configure(noise, model.gateThreshold()[3]);
  clear();
}

void ComEstimator::clear() noexcept {
  initialized_ = false;
  rejections_ = 0;
  out_ = ComEstimate{};
  last_stamp_ = 0.0;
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

void ComEstimator::resetTranslation(const ComInput& in, const Eigen::Vector3d& W_bias,
                                    const Eigen::Vector3d* W_velocity) noexcept {
  const ComEstimatorConfig& c = model_->config();
  const bool given_cov = in.kinematic_covariance.allFinite();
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
  }
}

bool ComEstimator::initialize(const ComInput& in, const Eigen::Quaterniond* q_imu,
                              const Eigen::Quaterniond* q_kin, UpdateStatus& st) noexcept {
  const ComEstimatorConfig& c = model_->config();
  const Eigen::Vector3d p = in.W_T_M.topRightCorner<3, 1>();
  const Eigen::Vector3d v = in.W_v_M.head<3>();
  if (!p.allFinite() || !v.allFinite() || (q_imu == nullptr && q_kin == nullptr)) return false;
  // translation: state from the kinematics, zero bias
  resetTranslation(in, Eigen::Vector3d::Zero());
  // orientation: from the IMU's attitude if usable, else from the kinematics
  if (q_imu != nullptr) {
    orientation_.reset(*q_imu, c.imu_orientation_stddev);
  } else {
    orientation_.reset(*q_kin, c.kinematic_orientation_stddev);
  }
  const Eigen::Matrix3d R = orientation_.orientation().toRotationMatrix();
  if (in.imu.linear_acceleration.allFinite() && c.use_imu) {
    last_f_ = in.imu.linear_acceleration;
  } else {
    last_f_ = R.transpose() * Eigen::Vector3d(0.0, 0.0, c.gravity);  // at rest
  }
  last_gyro_ = in.imu.angular_velocity.allFinite() && c.use_imu ? in.imu.angular_velocity
                                                                : Eigen::Vector3d::Zero();
  last_omega_W_ = R * last_gyro_;
  omega_dot_W_.setZero();
  last_velocity_ = v;
  last_r_ = in.W_r_IM;
  relative_velocity_.reset(Eigen::Vector3d::Zero());
  accel_input_started_ = false;  // the first update starts the input low-pass at its sample
  last_stamp_ = in.stamp;
  rejections_ = 0;
  initialized_ = true;
  computeOutputs(last_f_, last_gyro_, Eigen::Vector3d::Zero(), st);
  out_.stamp = in.stamp;
  return true;
}

UpdateStatus ComEstimator::update(const ComInput& in) noexcept {
  const ComEstimatorConfig& c = model_->config();
  UpdateStatus st;
  if (!finite(in.stamp)) {
    st.set(UpdateFlag::kTimestampInvalid);
    return st;
  }

  // screen the IMU sample: NaN/Inf components and the quaternion norm
  const ImuSensor& imu = in.imu;
  const bool accel_ok = c.use_imu && imu.linear_acceleration.allFinite();
  const bool gyro_ok = c.use_imu && imu.angular_velocity.allFinite();
  if (c.use_imu && !accel_ok) st.set(UpdateFlag::kImuAccelRejected);
  if (c.use_imu && !gyro_ok) st.set(UpdateFlag::kImuGyroRejected);
  Eigen::Quaterniond q_imu_value;
  const Eigen::Quaterniond* q_imu = nullptr;
  if (c.use_imu) {
    const double n = imu.orientation.norm();
    if (!imu.orientation.allFinite() || !(std::abs(n - 1.0) <= c.quaternion_norm_tolerance)) {
      st.set(UpdateFlag::kImuOrientationRejected);
    } else {
      if (std::abs(n - 1.0) > 1e-9) st.set(UpdateFlag::kImuOrientationNormalized);
      q_imu_value = imu.orientation.toEigen();
      q_imu_value.coeffs() *= 1.0 / n;
      q_imu = &q_imu_value;
    }
  }

  // screen the kinematic pose: rotation orthonormal, position/velocity components finite
  const Eigen::Matrix3d W_R_M_kin = in.W_T_M.topLeftCorner<3, 3>();
  const Eigen::Quaterniond& M_q_I = model_->M_q_I();
  Eigen::Quaterniond q_kin_value;
  const Eigen::Quaterniond* q_kin = nullptr;
  if (W_R_M_kin.allFinite() &&
      (W_R_M_kin.transpose() * W_R_M_kin - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <=
          c.rotation_orthonormality_tolerance &&
      W_R_M_kin.determinant() > 0.0) {
    q_kin_value = Eigen::Quaterniond(W_R_M_kin).normalized() * M_q_I;
    q_kin = &q_kin_value;
  } else {
    st.set(UpdateFlag::kPoseRotationRejected);
  }
  std::array<AxisKf::Mask, 3> mask{};
  bool pos_bad = false;
  bool vel_bad = false;
  for (int i = 0; i < 3; ++i) {
    mask[i][0] = finite(in.W_T_M(i, 3));
    mask[i][1] = finite(in.W_v_M(i));
    pos_bad = pos_bad || !mask[i][0];
    vel_bad = vel_bad || !mask[i][1];
  }
  if (pos_bad) st.set(UpdateFlag::kPositionNonFinite);
  if (vel_bad) st.set(UpdateFlag::kVelocityNonFinite);

  // first valid tick initializes
  if (!initialized_) {
    if (initialize(in, q_imu, q_kin, st)) {
      st.set(UpdateFlag::kInitialized);
    } else {
      st.set(UpdateFlag::kNotInitialized);
    }
    return st;
  }

  // timestamps: reject non-increasing, reset after a timeout, flag a jump
  const double dt = in.stamp - last_stamp_;
  if (!(dt > 0.0)) {
    st.set(UpdateFlag::kTimestampNotIncreasing);
    return st;
  }
  if (dt > c.max_period) st.set(UpdateFlag::kTimestampJump);
  if (dt > c.reset_timeout) {
    if (initialize(in, q_imu, q_kin, st)) st.set(UpdateFlag::kReset);
    // without valid measurements the old state is kept and the next valid tick resets
    return st;
  }
  last_stamp_ = in.stamp;

  // keep the state to restore it should anything turn non-finite
  std::array<AxisKf::State, 3> x_saved;
  std::array<AxisKf::StateMatrix, 3> P_saved;
  for (int i = 0; i < 3; ++i) {
    x_saved[i] = axes_[i].state();
    P_saved[i] = axes_[i].covariance();
  }
  const OrientationFilter::Snapshot orientation_saved = orientation_.snapshot();

  // orientation: gyro propagation, corrected by the IMU attitude and the kinematic rotation
  Eigen::Vector3d gyro = gyro_ok ? imu.angular_velocity : last_gyro_;
  if (!c.use_imu) {
    const Eigen::Vector3d W_w = in.W_v_M.tail<3>();
    gyro = W_w.allFinite() ? Eigen::Vector3d(orientation_.orientation().conjugate() * W_w)
                           : Eigen::Vector3d::Zero();
  }
  if (gyro_ok) last_gyro_ = gyro;
  orientation_.predict(gyro, dt);
  const OrientationCorrection oc = orientation_.correct(q_imu, q_kin);
  if (oc.gated) st.set(UpdateFlag::kOrientationGated);
  if (oc.singular) st.set(UpdateFlag::kNumericalFailure);
  const Eigen::Matrix3d W_R_I = orientation_.orientation().toRotationMatrix();

  // angular velocity in W and its low-passed derivative (for ω̇ × r)
  const Eigen::Vector3d omega_W = W_R_I * (gyro - orientation_.gyroBias());
  // everything that depends on dt alone, computed again only when dt changes (to the bit)
  if (dt != step_.dt) {
    step_.dt = dt;
    step_.rate = 1.0 / dt;
    step_.angular_accel_gain = lowPassGain(dt, c.angular_accel_cutoff_hz);
    step_.relative_motion_gain =
        c.relative_motion_cutoff_hz > 0.0 ? lowPassGain(dt, c.relative_motion_cutoff_hz) : 0.0;
    step_.accel_input_gain =
        c.accel_input_cutoff_hz > 0.0 ? lowPassGain(dt, c.accel_input_cutoff_hz) : 0.0;
    if (c.use_imu) {
      const double q_a = c.accel_noise_density * c.accel_noise_density +
                         c.unmodeled_accel_density * c.unmodeled_accel_density;
      const double q_b = c.accel_bias_random_walk * c.accel_bias_random_walk;
      discretizeComAxis(dt, q_a, q_b, process_);
    } else {
      // kinematics only: constant velocity driven by white acceleration, bias decoupled
      const double q_a = c.kinematics_only_accel_density * c.kinematics_only_accel_density;
      discretizeComAxis(dt, q_a, 0.0, process_);
      process_.F.col(2).head<2>().setZero();
    }
  }
  const double alpha = step_.angular_accel_gain;
  const double rate = step_.rate;  // 1/dt: the rates below are differences times it
  omega_dot_W_ += alpha * ((omega_W - last_omega_W_) * rate - omega_dot_W_);
  last_omega_W_ = omega_W;

  // translation, one filter per axis (the bias lives in W, so the axes decouple):
  // predict with the IMU-derived CoM acceleration (2.1, 2.2)
  const Eigen::Vector3d f = accel_ok ? imu.linear_acceleration : last_f_;
  if (accel_ok) last_f_ = f;
  Eigen::Vector3d lever_acc = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_in = Eigen::Vector3d::Zero();
  if (c.use_imu) {
    Eigen::Vector3d r = in.W_r_IM;
    if (!r.allFinite()) r = -(W_R_I * model_->I_R_M()) * c.M_p_I;
    if (c.lever_arm_terms) lever_acc = omega_dot_W_.cross(r) + omega_W.cross(omega_W.cross(r));
    // the CoM's motion relative to the IMU from the kinematics (2ω×ṙ_B + r̈_B in W): the lever
    // arm's rate minus its rigid part, low-passed (encoder quantization makes the raw rate
    // impulsive), differentiated by the filter's input
    if (c.relative_motion_cutoff_hz > 0.0 && in.W_r_IM.allFinite()) {
      if (last_r_.allFinite()) {
        const Eigen::Vector3d v_rel = (in.W_r_IM - last_r_) * rate - omega_W.cross(in.W_r_IM);
        const Eigen::Vector3d before = relative_velocity_.out;
        lever_acc += (relative_velocity_.step(v_rel, step_.relative_motion_gain) - before) * rate;
      }
      last_r_ = in.W_r_IM;
    }
    // a = W_R_I f + g + ω̇×r + ω×(ω×r); the bias term −b is in F
    a_in = W_R_I * f + Eigen::Vector3d(0.0, 0.0, -c.gravity) + lever_acc;
    if (c.accel_input_cutoff_hz > 0.0) {
      if (!accel_input_started_) {
        accel_input_.reset(a_in);
        accel_input_started_ = true;
      }
      a_in = accel_input_.step(a_in, step_.accel_input_gain);
    }
  }
  if (c.lock_step_translation) {
    predictLockStep(a_in);
  } else {
    for (int i = 0; i < 3; ++i) {
      axes_[i].predict(process_.F, process_.B, AxisKf::Input(a_in(i)), process_.Q);
    }
  }

  // correction with the kinematic CoM position and velocity (2.3-2.8), each group gated on the
  // normalized innovation squared summed over the three axes
  const bool given_cov = allFinite(in.kinematic_covariance);
  bool gated = false;
  if (!(c.lock_step_translation && !pos_bad && !vel_bad && correctLockStep(in, given_cov, st))) {
    gated = correctPerAxis(in, mask, given_cov, st);
  }

  // never let a non-finite value into the state
  bool finite_state = allFinite(orientation_.orientation().coeffs());
  for (const AxisKf& a : axes_) {
    finite_state = finite_state && allFinite(a.state()) && allFinite(a.covariance());
  }
  if (!finite_state) {
    for (int i = 0; i < 3; ++i) axes_[i].reset(x_saved[i], P_saved[i]);
    orientation_.restore(orientation_saved);
    st.set(UpdateFlag::kNumericalFailure);
  }

  // repeated rejections: re-initialize the position from the kinematics, its variance from the
  // measurement noise (bias, velocity and the velocity's variance kept: one finite-difference
  // velocity sample is far noisier than the IMU-propagated velocity; resetting to it threw the
  // estimate off by up to 1 m/s when the feet bounce, measured in push_forward_large)
  rejections_ = gated ? rejections_ + 1 : 0;
  if (rejections_ >= c.max_consecutive_rejections && in.W_T_M.topRightCorner<3, 1>().allFinite() &&
      in.W_v_M.head<3>().allFinite()) {
    const Eigen::Vector3d W_velocity(axes_[0].state()(1), axes_[1].state()(1), axes_[2].state()(1));
    resetTranslation(in,
                     Eigen::Vector3d(axes_[0].state()(2), axes_[1].state()(2), axes_[2].state()(2)),
                     &W_velocity);
    st.set(UpdateFlag::kReset);
    rejections_ = 0;
  }

  computeOutputs(f, gyro, lever_acc, st);
  const Eigen::Vector3d velocity = out_.twist.head<3>();
  if (!c.use_imu) {
    // kinematics only: acceleration from the filtered velocity
    out_.acceleration = (velocity - last_velocity_) * step_.rate;
    out_.dcm_velocity = velocity + out_.dcm_time_constant * out_.acceleration;
  }
  last_velocity_ = velocity;
  out_.stamp = in.stamp;
  return st;
}

// The three axes in one pass: the per-axis filter's formulas with F and H multiplied out, in
// scalars (F = [1 f01 f02; 0 1 f12; 0 0 1] from discretizeComAxis, H = [I 0], P symmetric: six
// entries). The axes are independent, so the CPU overlaps them.
namespace {

struct AxisState {
  double x0, x1, x2;                    // c, ċ, b
  double p00, p01, p02, p11, p12, p22;  // P (symmetric)
};

AxisState load(const ComEstimator::AxisKf& kf) noexcept {
  const auto& x = kf.state();
  const auto& P = kf.covariance();
  return {x(0), x(1), x(2), P(0, 0), P(0, 1), P(0, 2), P(1, 1), P(1, 2), P(2, 2)};
}

void store(const AxisState& a, ComEstimator::AxisKf& kf) noexcept {
  auto& x = kf.mutableState();
  x << a.x0, a.x1, a.x2;
  auto& P = kf.mutableCovariance();
  P << a.p00, a.p01, a.p02,  //
      a.p01, a.p11, a.p12,   //
      a.p02, a.p12, a.p22;
}

}  // namespace

void ComEstimator::predictLockStep(const Eigen::Vector3d& a_in) noexcept {
  const auto& F = process_.F;
  const auto& B = process_.B;
  const auto& Q = process_.Q;
  const double f01 = F(0, 1), f02 = F(0, 2), f12 = F(1, 2);
  for (int i = 0; i < 3; ++i) {
    AxisState a = load(axes_[i]);
    const double u = a_in(i);
    // x̂ ← F x̂ + B u
    a.x0 += f01 * a.x1 + f02 * a.x2 + B(0) * u;
    a.x1 += f12 * a.x2 + B(1) * u;
    // P ← F P Fᵀ + Q: the rows of F P, then their products with the rows of F
    const double r00 = a.p00 + f01 * a.p01 + f02 * a.p02;
    const double r01 = a.p01 + f01 * a.p11 + f02 * a.p12;
    const double r02 = a.p02 + f01 * a.p12 + f02 * a.p22;
    const double r11 = a.p11 + f12 * a.p12;
    const double r12 = a.p12 + f12 * a.p22;
    a.p00 = r00 + f01 * r01 + f02 * r02 + Q(0, 0);
    a.p01 = r01 + f12 * r02 + Q(0, 1);
    a.p02 = r02 + Q(0, 2);
    a.p11 = r11 + f12 * r12 + Q(1, 1);
    a.p12 = r12 + Q(1, 2);
    a.p22 += Q(2, 2);
    store(a, axes_[i]);
  }
}

bool ComEstimator::correctLockStep(const ComInput& in, bool given_cov, UpdateStatus& st) noexcept {
  const ComEstimatorConfig& c = model_->config();
  std::array<AxisState, 3> a;
  // R per axis (position, cross, velocity), the innovation (2.3) and the groups' NIS
  std::array<double, 3> r00, r01, r11, y0, y1;
  double nis_pos = 0.0, nis_vel = 0.0;
  for (int i = 0; i < 3; ++i) {
    a[i] = load(axes_[i]);
    const Eigen::Matrix2d R = kinematicAxisCovariance(in, given_cov, i, c);
    r00[i] = R(0, 0);
    r01[i] = 0.5 * (R(0, 1) + R(1, 0));
    r11[i] = R(1, 1);
    y0[i] = in.W_T_M(i, 3) - a[i].x0;
    y1[i] = in.W_v_M(i) - a[i].x1;
    nis_pos += y0[i] * y0[i] / (a[i].p00 + r00[i]);
    nis_vel += y1[i] * y1[i] / (a[i].p11 + r11[i]);
  }
  const GroupGate pos = gateGroup(nis_pos, 3, model_->gateThreshold(), c.gate_downweight_factor);
  const GroupGate vel = gateGroup(nis_vel, 3, model_->gateThreshold(), c.gate_downweight_factor);
  // a rejected group or a non-finite NIS: the per-axis path (nothing changed here yet)
  if (pos.rejected || vel.rejected || !std::isfinite(nis_pos) || !std::isfinite(nis_vel)) {
    return false;
  }
  const bool pos_soft = pos.downweighted;
  const bool vel_soft = vel.downweighted;
  // S' = s S per group: R' = s R + (s − 1) P (diagonal), the correlation kept
  const double sp = pos.scale;
  const double sv = vel.scale;
  const double sc = std::sqrt(sp * sv);
  // S = P(0:2, 0:2) + R (2.4) = L D Lᵀ per axis; positive definite iff both pivots are
  std::array<double, 3> l, inv_d0, inv_d1;
  for (int i = 0; i < 3; ++i) {
    if (pos_soft) r00[i] = sp * r00[i] + (sp - 1.0) * a[i].p00;
    if (vel_soft) r11[i] = sv * r11[i] + (sv - 1.0) * a[i].p11;
    r01[i] *= sc;
    const double s00 = a[i].p00 + r00[i], s01 = a[i].p01 + r01[i], s11 = a[i].p11 + r11[i];
    l[i] = s01 / s00;
    const double d1 = s11 - l[i] * s01;
    if (!(s00 > 0.0 && d1 > 0.0 && std::isfinite(s00) && std::isfinite(d1))) return false;
    inv_d0[i] = 1.0 / s00;
    inv_d1[i] = 1.0 / d1;
  }
  // every S is positive definite: from here on the state changes
  if (pos_soft) st.set(UpdateFlag::kPositionDownweighted);
  if (vel_soft) st.set(UpdateFlag::kVelocityDownweighted);
  for (int i = 0; i < 3; ++i) {
    AxisState& x = a[i];
    const double R00 = r00[i], R01 = r01[i], R11 = r11[i];
    const double L = l[i], D0 = inv_d0[i], D1 = inv_d1[i];
    // gain (2.5): row j of K solves S k = (P_j0, P_j1) by the LDLT
    const double k01 = (x.p01 - L * x.p00) * D1, k00 = x.p00 * D0 - L * k01;
    const double k11 = (x.p11 - L * x.p01) * D1, k10 = x.p01 * D0 - L * k11;
    const double k21 = (x.p12 - L * x.p02) * D1, k20 = x.p02 * D0 - L * k21;
    // state (2.6)
    x.x0 += k00 * y0[i] + k01 * y1[i];
    x.x1 += k10 * y0[i] + k11 * y1[i];
    x.x2 += k20 * y0[i] + k21 * y1[i];
    // Joseph form (2.7) with H = [I 0]: A P = P − K (H P), then A P + (K R − (A P)(:, 0:2)) Kᵀ
    const double ap00 = x.p00 - k00 * x.p00 - k01 * x.p01;
    const double ap01 = x.p01 - k00 * x.p01 - k01 * x.p11;
    const double ap02 = x.p02 - k00 * x.p02 - k01 * x.p12;
    const double ap10 = x.p01 - k10 * x.p00 - k11 * x.p01;
    const double ap11 = x.p11 - k10 * x.p01 - k11 * x.p11;
    const double ap12 = x.p12 - k10 * x.p02 - k11 * x.p12;
    const double ap20 = x.p02 - k20 * x.p00 - k21 * x.p01;
    const double ap21 = x.p12 - k20 * x.p01 - k21 * x.p11;
    const double ap22 = x.p22 - k20 * x.p02 - k21 * x.p12;
    const double g00 = k00 * R00 + k01 * R01 - ap00, g01 = k00 * R01 + k01 * R11 - ap01;
    const double g10 = k10 * R00 + k11 * R01 - ap10, g11 = k10 * R01 + k11 * R11 - ap11;
    const double g20 = k20 * R00 + k21 * R01 - ap20, g21 = k20 * R01 + k21 * R11 - ap21;
    // P(j, m) = AP(j, m) + G(j, :) K(m, :)ᵀ, symmetrized
    x.p00 = ap00 + g00 * k00 + g01 * k01;
    x.p11 = ap11 + g10 * k10 + g11 * k11;
    x.p22 = ap22 + g20 * k20 + g21 * k21;
    x.p01 = 0.5 * ((ap01 + g00 * k10 + g01 * k11) + (ap10 + g10 * k00 + g11 * k01));
    x.p02 = 0.5 * ((ap02 + g00 * k20 + g01 * k21) + (ap20 + g20 * k00 + g21 * k01));
    x.p12 = 0.5 * ((ap12 + g10 * k20 + g11 * k21) + (ap21 + g20 * k10 + g21 * k11));
    store(x, axes_[i]);
  }
  return true;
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
      if (m[0] || m[1]) axes_[i].correct(m);
    }
  }
  return gated;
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
  for (int i = 0; i < 3; ++i) out_.pose_covariance(i, i) = axes_[i].covariance()(0, 0);
  const Eigen::Matrix3d E_inv = eulerRateInverse(W_R_M, rpy);
  out_.pose_covariance.bottomRightCorner<3, 3>() =
      orientation_.orientationVariance() * E_inv * E_inv.transpose();

  // twist: filtered CoM velocity and bias-corrected angular velocity in W
  const double sampled_gyro_var = c.gyro_noise_density * c.gyro_noise_density / c.nominal_period;
  out_.twist.head<3>() = velocity;
  out_.twist.tail<3>() = W_R_I * (I_omega - orientation_.gyroBias());
  out_.twist_covariance.setZero();
  for (int i = 0; i < 3; ++i) out_.twist_covariance(i, i) = axes_[i].covariance()(1, 1);
  out_.twist_covariance.bottomRightCorner<3, 3>() =
      (sampled_gyro_var + orientation_.gyroBiasVariance()) * I3;

  // acceleration from the bias-corrected specific force
  out_.acceleration = c.use_imu ? Eigen::Vector3d(W_R_I * I_f - W_bias +
                                                  Eigen::Vector3d(0.0, 0.0, -c.gravity) + lever_acc)
                                : Eigen::Vector3d::Zero();

  // DCM time constant b = √(Δz / g)
  double dz = c.nominal_com_height;
  if (c.dcm_height_mode == DcmHeightMode::kFilteredHeight) {
    const double h = position.z() - c.support_height;
    if (h > 0.0) {
      dz = h;
    } else {
      st.set(UpdateFlag::kDcmHeightFallback);
    }
  }
  const double b = std::sqrt(dz / c.gravity);
  out_.dcm_time_constant = b;

  // DCM ζ = c + b ċ (per axis J = [1, b, 0]) and ζ̇ = ċ + b c̈ (J = [0, 1, −b] plus the sampled
  // accelerometer noise)
  const double sampled_acc_var =
      c.use_imu
          ? c.accel_noise_density * c.accel_noise_density / c.nominal_period
          : c.kinematics_only_accel_density * c.kinematics_only_accel_density / c.nominal_period;
  out_.dcm = position + b * velocity;
  out_.dcm_velocity = velocity + b * out_.acceleration;
  out_.dcm_covariance.setZero();
  out_.dcm_velocity_covariance.setZero();
  for (int i = 0; i < 3; ++i) {
    const AxisKf::StateMatrix& P = axes_[i].covariance();
    out_.dcm_covariance(i, i) = P(0, 0) + 2.0 * b * P(0, 1) + b * b * P(1, 1);
    const double bb = c.use_imu ? b : 0.0;
    out_.dcm_velocity_covariance(i, i) =
        P(1, 1) - 2.0 * bb * P(1, 2) + bb * bb * P(2, 2) + b * b * sampled_acc_var;
  }
  out_.accel_bias = W_R_I.transpose() * W_bias;
  out_.gyro_bias = orientation_.gyroBias();
}

}  // namespace ow

// CoM state estimator: a Kalman filter fusing forward kinematics with an IMU, and the DCM.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <limits>

#include "ow/estimator/com_estimator_config.hpp"
#include "ow/estimator/com_process_model.hpp"
#include "ow/estimator/kalman_filter.hpp"
#include "ow/estimator/orientation_filter.hpp"
#include "ow/estimator/status.hpp"
#include "ow/estimator/types.hpp"

namespace ow {

/// Validated, immutable estimator settings plus what follows from them (χ² gate thresholds).
/// Build once; several ComEstimator instances may share one model.
class ComEstimatorModel {
 public:
  /// Validates `config`; throws std::invalid_argument naming the bad field otherwise.
  explicit ComEstimatorModel(const ComEstimatorConfig& config);

  const ComEstimatorConfig& config() const noexcept { return config_; }
  /// χ² gate threshold by degrees of freedom (index 0 unused) at config().gate_probability
  const std::array<double, 7>& gateThreshold() const noexcept { return gate_; }
  /// the same settings with the IMU switched off (for a kinematics-only instance)
  ComEstimatorModel withoutImu() const;
  /// IMU mounting M_q_I as an Eigen quaternion and its inverse rotation matrix I_R_M
  const Eigen::Quaterniond& M_q_I() const noexcept { return M_q_I_; }
  const Eigen::Matrix3d& I_R_M() const noexcept { return I_R_M_; }

 private:
  ComEstimatorConfig config_;
  std::array<double, 7> gate_{};
  Eigen::Quaterniond M_q_I_ = Eigen::Quaterniond::Identity();
  Eigen::Matrix3d I_R_M_ = Eigen::Matrix3d::Identity();
};

/// One tick's input: the seed's CoM pose and velocity from the FKM plus the IMU, stamped.
struct ComInput {
  /// time of the measurements (s); must increase from tick to tick
  double stamp = 0.0;
  /// CoM pose W_T_M from forward kinematics: rotation W_R_M (base orientation), position W_c (m)
  HomogeneousTransformation W_T_M = HomogeneousTransformation::Identity();
  /// CoM twist [W_ċ (m/s); W_ω_M (rad/s)] from forward kinematics, in W
  CartesianVelocity W_v_M = CartesianVelocity::Zero();
  /// IMU sample (taken at `stamp`)
  ImuSensor imu;
  /// optional lever arm r = W_c − W_p_I from the IMU to the CoM in W (m); when not finite the
  /// estimator uses −W_R_M·config.M_p_I
  Eigen::Vector3d W_r_IM = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  /// optional 6×6 covariance of [W_c; W_ċ] from the FKM (encoder noise through the CoM
  /// Jacobian); when not finite the configured standard deviations are used
  Eigen::Matrix<double, 6, 6> kinematic_covariance =
      Eigen::Matrix<double, 6, 6>::Constant(std::numeric_limits<double>::quiet_NaN());
};

/// One tick's output, each value beside its covariance. Frames: everything in W.
struct ComEstimate {
  /// stamp of the last accepted input (s)
  double stamp = 0.0;
  /// filtered CoM pose [W_c (m); roll, pitch, yaw of W_R_M (rad)]
  CartesianPosition pose = CartesianPosition::Zero();
  /// covariance of `pose` (position m², Euler angles rad²)
  Eigen::Matrix<double, 6, 6> pose_covariance = Eigen::Matrix<double, 6, 6>::Zero();
  /// filtered orientation W_R_M of the CoM frame (the base orientation)
  Quaternion orientation;
  /// filtered CoM twist [W_ċ (m/s); W_ω_M (rad/s)]
  CartesianVelocity twist = CartesianVelocity::Zero();
  /// covariance of `twist`
  Eigen::Matrix<double, 6, 6> twist_covariance = Eigen::Matrix<double, 6, 6>::Zero();
  /// filtered CoM acceleration W_c̈ (m/s²)
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
  /// DCM ζ = c + b ċ (m)
  DivergentComponentOfMotion dcm = DivergentComponentOfMotion::Zero();
  /// covariance of `dcm` (m²), with the height's share when b follows the filtered CoM height
  /// (∂ζ/∂c_z = ∂b/∂c_z · ċ: full 3×3)
  Eigen::Matrix3d dcm_covariance = Eigen::Matrix3d::Zero();
  /// DCM velocity ζ̇ = ċ + b c̈ (m/s)
  DivergentComponentOfMotion dcm_velocity = DivergentComponentOfMotion::Zero();
  /// covariance of `dcm_velocity` ((m/s)²)
  Eigen::Matrix3d dcm_velocity_covariance = Eigen::Matrix3d::Zero();
  /// DCM time constant b = √(Δz/g) used (s): Δz the filtered CoM height above the support, or
  /// the nominal one (config dcm_height_mode, kDcmHeightFallback)
  double dcm_time_constant = 0.0;
  /// estimated accelerometer bias in I (m/s²), the world-frame bias state rotated into I
  Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();
  /// estimated gyro bias in I (rad/s)
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();
};

/// true if every component of v is finite and below full_scale in magnitude (a sample at full
/// scale is saturated)
inline bool insideFullScale(const Eigen::Vector3d& v, double full_scale) noexcept {
  return v.allFinite() && v.cwiseAbs().maxCoeff() < full_scale;
}

/// The stamps behind the last accepted one, counted while they increase among themselves: a
/// clock that went back (restarted, or one wrong stamp far ahead accepted before) and stays back.
/// A stall (equal stamps) or a jitter starts the count again.
class ClockBackRun {
 public:
  /// counts `stamp`, which is not after the last accepted one; returns the run's length
  int observe(double stamp) noexcept {
    count_ = count_ > 0 && stamp > last_ ? count_ + 1 : 1;
    last_ = stamp;
    return count_;
  }
  void clear() noexcept { count_ = 0; }

 private:
  int count_ = 0;
  double last_ = 0.0;
};

/// The CoM estimator of one robot (real or commanded). Construct from a model, then call
/// update() once per control tick. update() is noexcept, allocates nothing and runs in bounded
/// time (no loops that depend on the data).
class ComEstimator {
 public:
  /// one axis of the translation: state [c, ċ, b] (m, m/s, m/s², W), input the CoM
  /// acceleration, measurement [c, ċ] from the kinematics
  using AxisKf = KalmanFilter<3, 1, 2>;

  /// Estimator using `model`, which must outlive it. Uninitialized until the first valid update.
  explicit ComEstimator(const ComEstimatorModel& model) noexcept;

  /// Fuses one tick's input; returns what happened (never silently drops an input).
  UpdateStatus update(const ComInput& input) noexcept;

  /// Seed-style update: CoM pose and velocity from the FKM and the IMU at time `stamp`.
  UpdateStatus update(double stamp, const HomogeneousTransformation& W_T_M,
                      const CartesianVelocity& W_v_M, const ImuSensor& imu) noexcept;

  /// Forgets everything; the next valid update re-initializes.
  void clear() noexcept;

  /// Moves the CoM estimate by W_d (m): the kinematics' frame moved by that much (a foot anchor
  /// put back on the floor, a position fix), so the kinematic CoM's jump is not taken for motion
  /// (or gated as an outlier). Velocity, biases and covariances are kept; the position outputs
  /// and the DCM move with it. Nothing happens before initialization or for a non-finite W_d.
  void translate(const Eigen::Vector3d& W_d) noexcept;

  /// latest outputs (meaningful once initialized())
  const ComEstimate& estimate() const noexcept { return out_; }
  /// true once a valid tick initialized the state
  bool initialized() const noexcept { return initialized_; }
  /// covariance of axis i's state [c, ċ, b] (i = 0, 1, 2 for x, y, z in W) that the filter's gain
  /// is computed from
  const AxisKf::StateMatrix& axisCovariance(int i) const noexcept { return axes_[i].covariance(); }
  /// covariance of axis i's state error with that gain under the fuller noise model
  /// (unmodeled_accel_relative_density): what the outputs' covariances report
  const AxisKf::StateMatrix& reportedAxisCovariance(int i) const noexcept { return reported_[i]; }
  /// number of consecutive ticks with a gated kinematic measurement
  int consecutiveRejections() const noexcept { return rejections_; }
  const ComEstimatorModel& model() const noexcept { return *model_; }

 private:
  // what screen() found usable in one tick's input
  struct Screened {
    bool accel_ok = false;
    bool gyro_ok = false;
    bool has_q_imu = false;  // the IMU attitude (normalized), as W_q_I
    bool has_q_kin = false;  // the kinematic rotation, as W_q_I through the mounting
    Eigen::Quaterniond q_imu = Eigen::Quaterniond::Identity();
    Eigen::Quaterniond q_kin = Eigen::Quaterniond::Identity();
    std::array<AxisKf::Mask, 3> mask{};  // usable kinematic components per axis
    bool position_ok = false;            // every position component usable
    bool velocity_ok = false;            // every velocity component usable
    bool covariance_ok = false;          // the input's kinematic covariance is used
    bool lever_arm_ok = false;           // the input's lever arm W_r_IM is used
    bool angular_rate_ok = false;        // the kinematic angular rate W_v_M.tail<3>() is usable
  };
  // everything a failed tick puts back: the filters, the rates and the low-passes' memories
  struct Snapshot;

  // stages of update()
  Screened screen(const ComInput& in, UpdateStatus& st) const noexcept;
  // the step since the last accepted tick (s), or 0 when this tick ends here: rejected for its
  // stamp, or re-initialized after a gap beyond reset_timeout
  double advanceTime(const ComInput& in, const Screened& sc, UpdateStatus& st) noexcept;
  Snapshot snapshot() const noexcept;
  static void screenImu(const ImuSensor& imu, const ComEstimatorConfig& c, Screened& sc,
                        UpdateStatus& st) noexcept;
  void screenKinematics(const ComInput& in, Screened& sc, UpdateStatus& st) const noexcept;
  Eigen::Vector3d propagateOrientation(const ComInput& in, const Screened& sc, double dt,
                                       UpdateStatus& st) noexcept;
  void updateStepConstants(double dt) noexcept;
  // the reported covariances' prediction: the process noise plus the unmodeled acceleration
  // that scales with the input acceleration a_in
  void predictReportedCovariance(const ComAxisProcessMatrices& pm,
                                 const Eigen::Vector3d& a_in) noexcept;
  Eigen::Vector3d inputAcceleration(const ComInput& in, const Screened& sc,
                                    const Eigen::Vector3d& f, const Eigen::Vector3d& gyro,
                                    Eigen::Vector3d& lever_acc) noexcept;
  // correction with the kinematic CoM position and velocity (2.3-2.8), axis by axis, the masked
  // components left out; returns whether a group was gated
  bool correctPerAxis(const ComInput& in, const std::array<AxisKf::Mask, 3>& mask, bool given_cov,
                      UpdateStatus& st) noexcept;
  void recover(const Snapshot& saved, bool gated, const ComInput& in, const Screened& sc,
               UpdateStatus& st) noexcept;

  bool initialize(const ComInput& in, const Screened& sc, UpdateStatus& st) noexcept;
  // position from the kinematics; velocity (and its variance) kept from the current state if
  // W_velocity is given, else from the kinematics
  void resetTranslation(const ComInput& in, bool given_cov, const Eigen::Vector3d& W_bias,
                        const Eigen::Vector3d* W_velocity = nullptr) noexcept;
  void computeOutputs(const Eigen::Vector3d& I_f, const Eigen::Vector3d& I_omega,
                      const Eigen::Vector3d& lever_acc, UpdateStatus& st) noexcept;
  // the DCM time constant b (s) for the filtered CoM height com_z (m, W) under the configured
  // DcmHeightMode, and ∂b/∂c_z (s/m, 0 when b does not follow c_z); flags a fallback
  double dcmTimeConstant(double com_z, double& db_dz, UpdateStatus& st) const noexcept;
  // covariance of ζ = c + b(c_z) ċ from the three axes' state covariances; J_dcm_cz = ∂ζ/∂c_z
  // through b (∂b/∂c_z · ċ)
  Eigen::Matrix3d dcmCovariance(double b, const Eigen::Vector3d& J_dcm_cz) const noexcept;

  const ComEstimatorModel* model_;
  std::array<AxisKf, 3> axes_;
  // per axis, the error covariance of the filter's gain under the fuller noise model (equal to
  // the filter's own covariance when unmodeled_accel_relative_density is 0)
  std::array<AxisKf::StateMatrix, 3> reported_{};
  OrientationFilter orientation_;
  // what depends on the tick's dt alone: the process matrices and the low-pass gains, for the
  // dt they were computed at (0: not yet)
  ComAxisProcessMatrices process_{};
  ComAxisProcessMatrices process_kinematic_{};  // the constant-velocity model (no IMU)
  struct StepConstants {
    double dt = 0.0;
    double rate = 0.0;  // 1/dt
    double angular_accel_gain = 0.0;
    double relative_motion_gain = 0.0;
    double accel_input_gain = 0.0;
  } step_;
  ComEstimate out_;
  bool initialized_ = false;
  double last_stamp_ = 0.0;
  ClockBackRun
      clock_back_;  // stamps behind last_stamp_: after max_consecutive_rejections, a new clock
  int rejections_ = 0;
  int velocity_rejections_ = 0;   // consecutive ticks with the kinematic velocity rejected
  int orientation_unused_ = 0;    // consecutive ticks with the restart measurement gated
  double accel_missing_ = 0.0;    // time since the last usable specific force (s)
  double gyro_missing_ = 0.0;     // time since the last usable angular velocity (s)
  bool imu_translation_ = true;   // this tick's translation predicts with the IMU
  bool restart_from_imu_ = true;  // the orientation restarts from the IMU's (else kinematic)
  double restart_sigma_ = 0.0;    // orientation standard deviation after a restart (rad)
  // last good IMU readings, used when a sample is rejected
  Eigen::Vector3d last_f_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d last_gyro_ = Eigen::Vector3d::Zero();
  // angular velocity and its filtered derivative for the lever-arm terms (W)
  Eigen::Vector3d last_omega_W_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega_dot_W_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d last_velocity_ = Eigen::Vector3d::Zero();
  // two first-order low-pass stages of the same gain in cascade, per component
  struct TwoPoleLowPass {
    Eigen::Vector3d first = Eigen::Vector3d::Zero();
    Eigen::Vector3d out = Eigen::Vector3d::Zero();
    void reset(const Eigen::Vector3d& x) noexcept { first = out = x; }
    const Eigen::Vector3d& step(const Eigen::Vector3d& x, double gain) noexcept {
      first += gain * (x - first);
      out += gain * (first - out);
      return out;
    }
  };
  // relative motion of the CoM w.r.t. the IMU: last lever arm, two-pole filtered ṙ − ω×r
  Eigen::Vector3d last_r_ = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  TwoPoleLowPass relative_velocity_;
  // two-pole low-pass on the IMU-derived CoM acceleration (config.accel_input_cutoff_hz)
  TwoPoleLowPass accel_input_;
  bool accel_input_started_ = false;
};

}  // namespace ow

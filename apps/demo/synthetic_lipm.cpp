#include "synthetic_lipm.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace ow::synthetic {

namespace {

constexpr double kPi = 3.14159265358979323846;

// pelvis roll/pitch sway (rad) at time t; yaw stays 0
Eigen::Vector3d swayAngles(const LipmScenario& s, double t) {
  const double w = 2.0 * kPi * s.sway_frequency;
  return {s.sway_amplitude * std::sin(w * t), s.sway_amplitude * std::sin(1.3 * w * t + 0.5), 0.0};
}

// angular velocity in W of the sway at t, from the ZYX Euler rates (central difference)
Eigen::Vector3d swayOmega(const LipmScenario& s, double t) {
  const double h = 1e-6;
  const Eigen::Matrix3d Rp = rotationFromRollPitchYaw(swayAngles(s, t + h));
  const Eigen::Matrix3d Rm = rotationFromRollPitchYaw(swayAngles(s, t - h));
  const Eigen::Matrix3d Rdot = (Rp - Rm) / (2.0 * h);
  const Eigen::Matrix3d W = Rdot * rotationFromRollPitchYaw(swayAngles(s, t)).transpose();
  return {W(2, 1), W(0, 2), W(1, 0)};
}

Eigen::Matrix3d smallRotation(const Eigen::Vector3d& v) {
  const double a = v.norm();
  if (a < 1e-15) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(a, v / a).toRotationMatrix();
}

/// The sensors' random state: white noise per tick and the kinematic position before.
struct Sensors {
  explicit Sensors(const LipmScenario& s)
      : rng(s.seed),
        sigma_acc(s.accel_noise_density / std::sqrt(s.period)),
        sigma_gyro(s.gyro_noise_density / std::sqrt(s.period)) {}

  /// three independent normal samples of standard deviation `sigma`
  Eigen::Vector3d noise3(double sigma) {
    return Eigen::Vector3d(sigma * normal(rng), sigma * normal(rng), sigma * normal(rng));
  }

  std::mt19937_64 rng;
  std::normal_distribution<double> normal{0.0, 1.0};
  double sigma_acc;   ///< accelerometer white noise per sample (m/s²)
  double sigma_gyro;  ///< gyro white noise per sample (rad/s)
  Eigen::Vector3d previous_kin_position = Eigen::Vector3d::Zero();
};

/// The LIPM's truth at t from its CoM x and velocity v: the push force acting over [t, t + T),
/// the ankle-strategy CoP from the true DCM (clamped to the support polygon) and the CoM
/// acceleration they give.
LipmSample lipmTruth(const LipmScenario& s, double t, const Eigen::Vector2d& x,
                     const Eigen::Vector2d& v, double omega) {
  Eigen::Vector2d force = Eigen::Vector2d::Zero();
  for (const Push& p : s.pushes) {
    if (t >= p.start - 1e-12 && t < p.start + p.duration - 1e-12) force += p.force;
  }
  const Eigen::Vector2d xi = x + v / omega;
  Eigen::Vector2d p = xi + (s.dcm_gain / omega) * xi;
  p = p.cwiseMax(s.cop_min).cwiseMin(s.cop_max);
  if (s.use_fixed_cop) p = s.fixed_cop;
  const Eigen::Vector2d acc = omega * omega * (x - p) + force / s.mass;
  LipmSample smp;
  smp.t = t;
  smp.com = Eigen::Vector3d(x.x(), x.y(), s.com_height);
  smp.com_velocity = Eigen::Vector3d(v.x(), v.y(), 0.0);
  smp.com_acceleration = Eigen::Vector3d(acc.x(), acc.y(), 0.0);
  smp.cop = p;
  smp.push_force = force;
  return smp;
}

/// The pelvis (CoM frame M = IMU frame I) at t: orientation, angular velocity and acceleration.
struct PelvisMotion {
  Eigen::Matrix3d R;
  Eigen::Vector3d w, wdot;
};

PelvisMotion pelvisMotion(const LipmScenario& s, double t) {
  const double h = 1e-5;
  return {rotationFromRollPitchYaw(swayAngles(s, t)), swayOmega(s, t),
          (swayOmega(s, t + h) - swayOmega(s, t - h)) / (2.0 * h)};
}

/// The IMU: specific force and rate with bias and white noise; attitude with its filter's error.
void readImu(const LipmScenario& s, const PelvisMotion& pelvis, Sensors& sensors, LipmSample& smp) {
  const Eigen::Matrix3d& R = pelvis.R;
  const Eigen::Vector3d& w = pelvis.w;
  const Eigen::Vector3d g(0.0, 0.0, -s.gravity);
  // IMU point acceleration: a_I = c̈ + ω̇×(R p) + ω×(ω×(R p))
  const Eigen::Vector3d arm = R * s.M_p_I;
  const Eigen::Vector3d a_imu =
      smp.com_acceleration + pelvis.wdot.cross(arm) + w.cross(w.cross(arm));
  ImuSensor& imu = smp.input.imu;
  imu.linear_acceleration =
      R.transpose() * (a_imu - g) + s.accel_bias + sensors.noise3(sensors.sigma_acc);
  imu.angular_velocity = R.transpose() * w + s.gyro_bias + sensors.noise3(sensors.sigma_gyro);
  imu.orientation = Quaternion::fromEigen(
      Eigen::Quaterniond(R * smallRotation(sensors.noise3(s.attitude_noise))));
}

/// The kinematics of tick k: noisy CoM pose, velocity by finite differences of the position.
void readKinematics(const LipmScenario& s, std::size_t k, const PelvisMotion& pelvis,
                    Sensors& sensors, LipmSample& smp) {
  const Eigen::Vector3d kin_position = smp.com + sensors.noise3(s.kinematic_position_noise);
  Eigen::Vector3d kin_velocity = smp.com_velocity;
  if (k > 0 && s.velocity_by_differences) {
    kin_velocity = (kin_position - sensors.previous_kin_position) / s.period;
  }
  sensors.previous_kin_position = kin_position;
  smp.input.stamp = smp.t;
  smp.input.W_T_M = makeTransform(
      pelvis.R * smallRotation(sensors.noise3(s.kinematic_rotation_noise)), kin_position);
  smp.input.W_v_M << kin_velocity,
      pelvis.w + sensors.noise3(s.kinematic_rotation_noise > 0.0 ? 0.01 : 0.0);
}

/// The exact LIPM step over [t, t + T) with constant CoP p and force: x − p_e is hyperbolic.
void lipmStep(const LipmScenario& s, double omega, const LipmSample& smp, Eigen::Vector2d& x,
              Eigen::Vector2d& v) {
  const Eigen::Vector2d p_e = smp.cop - smp.push_force / (s.mass * omega * omega);
  const double c = std::cosh(omega * s.period);
  const double sh = std::sinh(omega * s.period);
  const Eigen::Vector2d x_next = p_e + (x - p_e) * c + v * (sh / omega);
  const Eigen::Vector2d v_next = (x - p_e) * (omega * sh) + v * c;
  x = x_next;
  v = v_next;
}

}  // namespace

LipmScenario LipmScenario::ideal() const {
  LipmScenario s = *this;
  s.accel_noise_density = 0.0;
  s.gyro_noise_density = 0.0;
  s.accel_bias.setZero();
  s.gyro_bias.setZero();
  s.attitude_noise = 0.0;
  s.kinematic_position_noise = 0.0;
  s.kinematic_rotation_noise = 0.0;
  s.velocity_by_differences = false;
  return s;
}

std::vector<LipmSample> simulate(const LipmScenario& s) {
  Sensors sensors(s);
  const double omega = std::sqrt(s.gravity / s.com_height);
  const std::size_t n = static_cast<std::size_t>(std::llround(s.duration / s.period)) + 1;
  std::vector<LipmSample> out;
  out.reserve(n);
  Eigen::Vector2d x = s.initial_com;
  Eigen::Vector2d v = s.initial_com_velocity;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * s.period;
    // the truth: push, CoP and CoM acceleration at t
    LipmSample smp = lipmTruth(s, t, x, v, omega);
    // the pelvis's sway, which the IMU and the kinematics see
    const PelvisMotion pelvis = pelvisMotion(s, t);
    // the IMU, then the kinematics, both with their noise
    readImu(s, pelvis, sensors, smp);
    readKinematics(s, k, pelvis, sensors, smp);
    out.push_back(smp);
    // the CoM at t + T
    lipmStep(s, omega, smp, x, v);
  }
  return out;
}

DcmErrorStats dcmError(const std::vector<Eigen::Vector2d>& signal,
                       const std::vector<Eigen::Vector2d>& truth, double period, std::size_t first,
                       double max_lag) {
  DcmErrorStats st;
  const std::size_t n = std::min(signal.size(), truth.size());
  if (first >= n) return st;
  double sum = 0.0;
  for (std::size_t k = first; k < n; ++k) {
    const double e = (signal[k] - truth[k]).norm();
    sum += e * e;
    st.max = std::max(st.max, e);
  }
  st.rmse = std::sqrt(sum / static_cast<double>(n - first));
  // lag: the shift j (samples) minimizing the RMS of signal[k] − truth[k − j]
  const long J = static_cast<long>(std::llround(max_lag / period));
  double best = std::numeric_limits<double>::infinity();
  for (long j = -J; j <= J; ++j) {
    double acc = 0.0;
    std::size_t count = 0;
    for (long k = static_cast<long>(first) + J; k < static_cast<long>(n) - J; ++k) {
      const double e =
          (signal[static_cast<std::size_t>(k)] - truth[static_cast<std::size_t>(k - j)])
              .squaredNorm();
      acc += e;
      ++count;
    }
    const double rms = count > 0 ? std::sqrt(acc / static_cast<double>(count)) : best;
    if (rms < best) {
      best = rms;
      st.lag = static_cast<double>(j) * period;
    }
  }
  return st;
}

}  // namespace ow::synthetic

// Sensor faults injected into the real robot's sensor stream (docs/scenarios.md, sensors.faults):
// the fault descriptions, and the injector the harness calls at each stage of a tick — on the
// true values before a sensor model (an impact that clips, a glitched or stuck joint angle), on
// the sensor outputs (dropouts, spikes, bit flips, bias steps, late kinematics) and on the stamp.
// Needs no MuJoCo; allocates nothing after construction. A fault that is not configured draws no
// random number and changes nothing.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "ow/estimator/types.hpp"
#include "ow/sim/sensors/force_torque_model.hpp"
#include "ow/sim/sensors/imu_model.hpp"
#include "ow/sim/sensors/rng.hpp"

namespace ow::sim {

/// A fault injected into the real robot's sensor stream, active during [start, start + duration)
/// (a duration of 0 = one tick: the first tick at or after start).
struct SensorFault {
  enum class Type {
    kImuDropout,      ///< the IMU driver reports no sample: every IMU field NaN to the CoMM
    kGyroBiasStep,    ///< `magnitude` (rad/s) added to the gyro reading on IMU-frame `axis`
    kEncoderGlitch,   ///< `magnitude` (rad) added to the angle of `joint` before its encoder
    kGyroSpike,       ///< `magnitude` (rad/s) added to the gyro output on `axis` (not clipped)
    kAccelSpike,      ///< `magnitude` (m/s²) added to the accelerometer output on `axis`
    kAccelClipping,   ///< an impact: `magnitude` (m/s²) added to the true specific force on
                      ///< `axis` before the accelerometer model, which saturates at its range
    kAccelBitFlip,    ///< exponent bit `bit` of the accelerometer output on `axis` flipped
    kGyroBitFlip,     ///< exponent bit `bit` of the gyro output on `axis` flipped
    kQuatBitFlip,     ///< exponent bit `bit` of the orientation quaternion's `axis` component
    kEncoderStuck,    ///< the angle of `joint` held at its value of the fault's first tick,
                      ///< before its encoder
    kFtDropout,       ///< the ankle F/T of `side` reports no sample: its wrench NaN
    kFtSaturation,    ///< `magnitude` (N) added to the true force on `axis` of `side`'s F/T
                      ///< before its model, which saturates at its range
    kStampJitter,     ///< the stamp moved by a uniform draw in ±`magnitude` (s) every tick
    kStampRepeat,     ///< the stamp of the tick before the fault repeated on every tick of it
    kStampJump,       ///< `magnitude` (s) added to the stamp
    kKinematicsLate,  ///< the encoders' angles and velocities arrive one tick late
  };
  /// which ankle F/T sensor(s) a kFtDropout / kFtSaturation hits
  enum class Side { kLeft, kRight, kBoth };
  Type type = Type::kImuDropout;
  /// start time (s) and duration (s; infinity = to the end of the run, 0 = one tick)
  double start = 0.0;
  double duration = 0.1;
  /// rad/s, rad, m/s², N or s by type (see Type); unused by the others
  double magnitude = 0.0;
  /// sensor-frame axis (0 = x, 1 = y, 2 = z); for kQuatBitFlip the quaternion's x, y, z
  int axis = 0;
  /// MJCF hinge joint of a kEncoderGlitch / kEncoderStuck (checked by the Harness constructor)
  std::string joint;
  Side side = Side::kBoth;
  /// bit of the IEEE-754 double flipped by a bit flip: 52..62 are the exponent's
  int bit = 62;

  /// true if the fault acts at time t (s) (duration > 0; a one-tick fault is the injector's)
  bool activeAt(double t) const noexcept { return t >= start && t < start + duration; }
  /// true for the faults that last one tick unless given a duration (spikes, bit flips)
  static bool isOneTick(Type type) noexcept;
};

/// `value` with bit `bit` (0..63) of its IEEE-754 representation flipped.
double flipBit(double value, int bit) noexcept;

/// The faults of one run, applied stage by stage; beginTick() first on every tick.
class FaultInjector {
 public:
  /// For `faults`, `joint_index[i]` the hinge index of fault i's joint (-1 if none), the run's
  /// `seed` (a stamp jitter draws from streamSeed(seed, "fault/stamp_jitter", i)) and `n_joints`.
  FaultInjector(std::vector<SensorFault> faults, std::vector<int> joint_index, std::uint64_t seed,
                int n_joints);

  /// Decides which faults act on the tick at time t (s).
  void beginTick(double t) noexcept;
  /// true if fault i acts on this tick
  bool active(std::size_t i) const noexcept { return active_[i] != 0; }

  /// True values before the models: impacts on the specific force (I, m/s²), on the ankle forces
  /// (sensor frame, N) of foot `side` (0 left, 1 right), glitched or stuck joint angles (rad).
  void onImuTruth(ImuTruth& truth) const noexcept;
  void onWrenchTruth(int side, Wrench& wrench) const noexcept;
  void onJointAngles(Eigen::VectorXd& q) noexcept;
  /// Sensor outputs: the IMU reading (bias steps, spikes, bit flips), then the estimator's IMU
  /// input (a dropout: every field NaN); an ankle wrench (a dropout: NaN); the encoders' angles
  /// and velocities (late kinematics: last tick's).
  void onImuReading(ImuReading& reading) const noexcept;
  void onImuSensor(ow::ImuSensor& imu) const noexcept;
  void onWrench(int side, Wrench& wrench) const noexcept;
  void onEncoders(Eigen::VectorXd& q, Eigen::VectorXd& dq) noexcept;
  /// The stamp delivered with the tick at time t (s).
  double stamp(double t) noexcept;

  const std::vector<SensorFault>& faults() const noexcept { return faults_; }

 private:
  bool hits(std::size_t i, int side) const noexcept;

  std::vector<SensorFault> faults_;
  std::vector<int> joint_index_;
  std::vector<char> active_;  // per fault: acts on this tick
  std::vector<char> fired_;   // per fault: has acted on a tick before
  std::vector<char> first_;   // per fault: this is its first tick
  std::vector<double> held_;  // per fault: the stuck angle / the repeated stamp
  std::vector<Rng> rng_;      // per fault: its own stream (used by a stamp jitter only)
  bool late_kinematics_ = false;
  Eigen::VectorXd last_q_, last_dq_;  // the encoders' previous output (late kinematics)
  Eigen::VectorXd swap_q_, swap_dq_;
  double last_stamp_ = 0.0;
};

}  // namespace ow::sim

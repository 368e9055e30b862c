#include "ow/sim/fault_injector.hpp"

#include <cstring>
#include <limits>
#include <utility>

namespace ow::sim {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
using Type = SensorFault::Type;

}  // namespace

bool SensorFault::isOneTick(Type type) noexcept {
  switch (type) {
    case Type::kGyroSpike:
    case Type::kAccelSpike:
    case Type::kAccelBitFlip:
    case Type::kGyroBitFlip:
    case Type::kQuatBitFlip:
      return true;
    default:
      return false;
  }
}

double flipBit(double value, int bit) noexcept {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  bits ^= std::uint64_t{1} << bit;
  std::memcpy(&value, &bits, sizeof bits);
  return value;
}

FaultInjector::FaultInjector(std::vector<SensorFault> faults, std::vector<int> joint_index,
                             std::uint64_t seed, int n_joints)
    : faults_(std::move(faults)),
      joint_index_(std::move(joint_index)),
      active_(faults_.size(), 0),
      fired_(faults_.size(), 0),
      first_(faults_.size(), 0),
      held_(faults_.size(), 0.0),
      rng_(faults_.size(), Rng(0)) {
  joint_index_.resize(faults_.size(), -1);
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    // only a stamp jitter draws, from its own stream
    if (faults_[i].type == Type::kStampJitter) rng_[i] = Rng(streamSeed(seed, "fault/jitter", i));
    if (faults_[i].type == Type::kKinematicsLate) late_kinematics_ = true;
  }
  if (late_kinematics_) {
    last_q_ = Eigen::VectorXd::Zero(n_joints);
    last_dq_ = Eigen::VectorXd::Zero(n_joints);
    swap_q_ = last_q_;
    swap_dq_ = last_dq_;
  }
}

void FaultInjector::beginTick(double t) noexcept {
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const SensorFault& f = faults_[i];
    const bool on = f.duration > 0.0 ? f.activeAt(t) : (t >= f.start && fired_[i] == 0);
    // a repeated stamp holds the last one delivered before the fault
    first_[i] = on && fired_[i] == 0 ? 1 : 0;
    if (first_[i] != 0 && f.type == Type::kStampRepeat) held_[i] = last_stamp_;
    active_[i] = on ? 1 : 0;
    if (on) fired_[i] = 1;
  }
}

bool FaultInjector::hits(std::size_t i, int side) const noexcept {
  const SensorFault::Side s = faults_[i].side;
  return s == SensorFault::Side::kBoth || static_cast<int>(s) == side;
}

void FaultInjector::onImuTruth(ImuTruth& truth) const noexcept {
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    if (active_[i] != 0 && faults_[i].type == Type::kAccelClipping) {
      truth.I_f[faults_[i].axis] += faults_[i].magnitude;
    }
  }
}

void FaultInjector::onWrenchTruth(int side, Wrench& wrench) const noexcept {
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    if (active_[i] != 0 && faults_[i].type == Type::kFtSaturation && hits(i, side)) {
      wrench[faults_[i].axis] += faults_[i].magnitude;
    }
  }
}

void FaultInjector::onJointAngles(Eigen::VectorXd& q) noexcept {
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    if (active_[i] == 0) continue;
    const int j = joint_index_[i];
    if (faults_[i].type == Type::kEncoderGlitch) q[j] += faults_[i].magnitude;
    if (faults_[i].type == Type::kEncoderStuck) {
      // stuck at the angle of the fault's first tick
      if (first_[i] != 0) held_[i] = q[j];
      q[j] = held_[i];
    }
  }
}

void FaultInjector::onImuReading(ImuReading& reading) const noexcept {
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    if (active_[i] == 0) continue;
    const SensorFault& f = faults_[i];
    switch (f.type) {
      case Type::kGyroBiasStep:
      case Type::kGyroSpike:
        reading.I_omega[f.axis] += f.magnitude;
        break;
      case Type::kAccelSpike:
        reading.I_f[f.axis] += f.magnitude;
        break;
      case Type::kAccelBitFlip:
        reading.I_f[f.axis] = flipBit(reading.I_f[f.axis], f.bit);
        break;
      case Type::kGyroBitFlip:
        reading.I_omega[f.axis] = flipBit(reading.I_omega[f.axis], f.bit);
        break;
      case Type::kQuatBitFlip:
        reading.W_q_I.coeffs()[f.axis] = flipBit(reading.W_q_I.coeffs()[f.axis], f.bit);
        break;
      default:
        break;
    }
  }
}

void FaultInjector::onImuSensor(ow::ImuSensor& imu) const noexcept {
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    if (active_[i] != 0 && faults_[i].type == Type::kImuDropout) {
      imu.linear_acceleration.setConstant(kNaN);
      imu.angular_velocity.setConstant(kNaN);
      imu.orientation = ow::Quaternion(kNaN, kNaN, kNaN, kNaN);
    }
  }
}

void FaultInjector::onWrench(int side, Wrench& wrench) const noexcept {
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    if (active_[i] != 0 && faults_[i].type == Type::kFtDropout && hits(i, side)) {
      wrench.setConstant(kNaN);
    }
  }
}

void FaultInjector::onEncoders(Eigen::VectorXd& q, Eigen::VectorXd& dq) noexcept {
  if (!late_kinematics_) return;
  // this tick's output is kept for the next; a late tick delivers the last one instead
  swap_q_ = q;
  swap_dq_ = dq;
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    if (active_[i] != 0 && faults_[i].type == Type::kKinematicsLate) {
      q = last_q_;
      dq = last_dq_;
      break;
    }
  }
  last_q_ = swap_q_;
  last_dq_ = swap_dq_;
}

double FaultInjector::stamp(double t) noexcept {
  double s = t;
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    if (active_[i] == 0) continue;
    const SensorFault& f = faults_[i];
    if (f.type == Type::kStampJitter) s += f.magnitude * (2.0 * rng_[i].uniform() - 1.0);
    if (f.type == Type::kStampRepeat) s = held_[i];
    if (f.type == Type::kStampJump) s += f.magnitude;
  }
  last_stamp_ = s;
  return s;
}

}  // namespace ow::sim

// Sensor faults (FaultInjector): each type changes the sensor stream exactly on the ticks of its
// window and only there, by what its definition says (computed here independently: the expected
// tick indices by counting, a flipped exponent bit as a power of two); an impact clips at the
// IMU preset's range; a configured fault other than a jitter draws no random number.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <set>
#include <vector>

#include "ow/sim/fault_injector.hpp"
#include "ow/sim/sensors/imu_model.hpp"
#include "ow/sim/sensors/imu_presets.hpp"

namespace ow::sim {
namespace {

using Type = SensorFault::Type;
// a power of two: k·dt and the fault windows below are exact, so the expected ticks are exact
constexpr double kDt = 1.0 / 1024.0;
constexpr int kTicks = 120;
constexpr int kFirst = 50;   // the faults start at tick 50
constexpr int kLength = 10;  // and last 10 ticks unless they last one

/// What the robot side receives on one tick.
struct Tick {
  ImuReading imu;
  ow::ImuSensor sensor;
  Wrench wrench[2];
  Eigen::VectorXd q, dq;
  double stamp = 0.0;
};

/// The clean stream at tick k: smooth, different on every tick.
Tick cleanTick(int k) {
  Tick c;
  const double t = k * kDt;
  c.imu.I_f = Eigen::Vector3d(0.1 + 0.01 * std::sin(t), 0.2, 9.81);
  c.imu.I_omega = Eigen::Vector3d(0.01, 0.02 * std::cos(t), 0.03);
  c.imu.W_q_I =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.05 + t, Eigen::Vector3d(1, 2, 3).normalized()));
  c.wrench[0] << 1, 2, 350 + k, 0.1, 0.2, 0.3;
  c.wrench[1] << -1, -2, 360 - k, -0.1, -0.2, -0.3;
  c.q = Eigen::Vector3d(0.1 * std::sin(3 * t), 0.5 + t, -0.2);
  c.dq = Eigen::Vector3d(0.3 * std::cos(3 * t), 1.0, 0.0);
  c.stamp = t;
  return c;
}

/// The stream with `fault` injected at every stage, as the harness does (truth stages on the
/// clean values: the models here are the identity).
std::vector<Tick> injected(const SensorFault& fault, int joint = 1) {
  FaultInjector inj({fault}, {joint}, 7, 3);
  std::vector<Tick> out;
  for (int k = 0; k < kTicks; ++k) {
    Tick c = cleanTick(k);
    inj.beginTick(k * kDt);
    ImuTruth truth;
    truth.I_f = c.imu.I_f;
    inj.onImuTruth(truth);
    c.imu.I_f = truth.I_f;
    inj.onImuReading(c.imu);
    c.sensor = c.imu.toImuSensor();
    inj.onImuSensor(c.sensor);
    for (int s = 0; s < 2; ++s) {
      inj.onWrenchTruth(s, c.wrench[s]);
      inj.onWrench(s, c.wrench[s]);
    }
    inj.onJointAngles(c.q);
    inj.onEncoders(c.q, c.dq);
    c.stamp = inj.stamp(k * kDt);
    out.push_back(c);
  }
  return out;
}

SensorFault fault(Type type, double magnitude = 0.0, int length = kLength) {
  SensorFault f;
  f.type = type;
  f.start = kFirst * kDt;
  f.duration = length * kDt;
  f.magnitude = magnitude;
  return f;
}

bool same(double a, double b) {
  return a == b || (std::isnan(a) && std::isnan(b));
}

bool sameTick(const Tick& a, const Tick& b) {
  bool eq = same(a.stamp, b.stamp);
  for (int i = 0; i < 3; ++i) {
    eq = eq && same(a.sensor.linear_acceleration[i], b.sensor.linear_acceleration[i]) &&
         same(a.sensor.angular_velocity[i], b.sensor.angular_velocity[i]) && same(a.q[i], b.q[i]) &&
         same(a.dq[i], b.dq[i]);
  }
  eq = eq && same(a.sensor.orientation.w, b.sensor.orientation.w) &&
       same(a.sensor.orientation.x, b.sensor.orientation.x) &&
       same(a.sensor.orientation.y, b.sensor.orientation.y) &&
       same(a.sensor.orientation.z, b.sensor.orientation.z);
  for (int s = 0; s < 2; ++s) {
    for (int i = 0; i < 6; ++i) eq = eq && same(a.wrench[s][i], b.wrench[s][i]);
  }
  return eq;
}

/// The ticks on which the injected stream differs from the clean one.
std::set<int> changedTicks(const std::vector<Tick>& got) {
  std::set<int> ticks;
  for (int k = 0; k < kTicks; ++k) {
    Tick clean = cleanTick(k);
    clean.sensor = clean.imu.toImuSensor();
    if (!sameTick(got[static_cast<std::size_t>(k)], clean)) ticks.insert(k);
  }
  return ticks;
}

std::set<int> ticksFrom(int first, int count) {
  std::set<int> s;
  for (int k = first; k < first + count; ++k) s.insert(k);
  return s;
}

TEST(FaultInjector, FlipBitFlipsOneExponentBit) {
  // 0.75 = 1.5·2⁻¹: exponent field 1022; bit 52 (its lowest) makes it 1023, bit 62 adds 1024
  EXPECT_EQ(flipBit(0.75, 52), 1.5);
  EXPECT_EQ(flipBit(0.75, 62), std::ldexp(0.75, 1024));
  EXPECT_EQ(flipBit(9.81, 62), std::ldexp(9.81, -1024));
  EXPECT_EQ(flipBit(flipBit(-0.3, 57), 57), -0.3);
  EXPECT_EQ(flipBit(1.0, 63), -1.0);  // the sign bit, for contrast
}

/// One output fault: its type, magnitude, ticks, and what the faulted tick must read.
struct Case {
  Type type;
  double magnitude;
  int ticks;
  std::function<bool(const Tick& got, const Tick& clean, const Tick& previous)> check;
};

std::vector<Case> outputCases() {
  return {
      {Type::kImuDropout, 0, kLength,
       [](const Tick& g, const Tick&, const Tick&) {
         return std::isnan(g.sensor.linear_acceleration.x()) &&
                std::isnan(g.sensor.angular_velocity.z()) && std::isnan(g.sensor.orientation.w);
       }},
      {Type::kGyroBiasStep, 0.5, kLength,
       [](const Tick& g, const Tick& c, const Tick&) {
         return g.sensor.angular_velocity.y() == c.imu.I_omega.y() + 0.5;
       }},
      {Type::kGyroSpike, 1000.0, 1,
       [](const Tick& g, const Tick& c, const Tick&) {
         return g.sensor.angular_velocity.y() == c.imu.I_omega.y() + 1000.0;
       }},
      {Type::kAccelSpike, 1e4, 1,
       [](const Tick& g, const Tick& c, const Tick&) {
         return g.sensor.linear_acceleration.y() == c.imu.I_f.y() + 1e4;
       }},
      {Type::kAccelClipping, 300.0, kLength,
       [](const Tick& g, const Tick& c, const Tick&) {
         return g.sensor.linear_acceleration.y() == c.imu.I_f.y() + 300.0;
       }},
      {Type::kAccelBitFlip, 0, 1,
       [](const Tick& g, const Tick& c, const Tick&) {
         return g.sensor.linear_acceleration.y() == std::ldexp(c.imu.I_f.y(), 1024);
       }},
      {Type::kGyroBitFlip, 0, 1,
       [](const Tick& g, const Tick& c, const Tick&) {
         return g.sensor.angular_velocity.y() == std::ldexp(c.imu.I_omega.y(), 1024);
       }},
      {Type::kQuatBitFlip, 0, 1,
       [](const Tick& g, const Tick& c, const Tick&) {
         return g.sensor.orientation.y == std::ldexp(c.imu.W_q_I.y(), 1024) &&
                g.sensor.orientation.w == c.imu.W_q_I.w();
       }},
      {Type::kEncoderGlitch, 0.2, kLength,
       [](const Tick& g, const Tick& c, const Tick&) { return g.q[1] == c.q[1] + 0.2; }},
      {Type::kEncoderStuck, 0, kLength,
       [](const Tick& g, const Tick&, const Tick&) { return g.q[1] == cleanTick(kFirst).q[1]; }},
      {Type::kStampJump, 0.25, kLength,
       [](const Tick& g, const Tick& c, const Tick&) { return g.stamp == c.stamp + 0.25; }},
      {Type::kStampRepeat, 0, kLength,
       [](const Tick& g, const Tick&, const Tick&) {
         return g.stamp == cleanTick(kFirst - 1).stamp;
       }},
      {Type::kKinematicsLate, 0, kLength,
       [](const Tick& g, const Tick&, const Tick& p) { return g.q == p.q && g.dq == p.dq; }},
  };
}

TEST(FaultInjector, EachOutputFaultActsOnItsTicksOnly) {
  for (const Case& c : outputCases()) {
    SensorFault f = fault(c.type, c.magnitude, c.ticks);
    f.axis = 1;
    if (SensorFault::isOneTick(c.type)) f.duration = 0.0;  // the loader's default: one tick
    const std::vector<Tick> got = injected(f);
    SCOPED_TRACE(static_cast<int>(c.type));
    // a stuck encoder reads, on its first tick, what it is stuck at
    const int from = c.type == Type::kEncoderStuck ? kFirst + 1 : kFirst;
    EXPECT_EQ(changedTicks(got), ticksFrom(from, kFirst + c.ticks - from));
    for (int k = kFirst; k < kFirst + c.ticks; ++k) {
      Tick clean = cleanTick(k);
      EXPECT_TRUE(c.check(got[static_cast<std::size_t>(k)], clean, cleanTick(k - 1)))
          << "tick " << k;
    }
  }
}

TEST(FaultInjector, AnkleFaultsHitTheirSideOnly) {
  SensorFault drop = fault(Type::kFtDropout);
  drop.side = SensorFault::Side::kLeft;
  std::vector<Tick> got = injected(drop);
  EXPECT_EQ(changedTicks(got), ticksFrom(kFirst, kLength));
  for (int k = kFirst; k < kFirst + kLength; ++k) {
    EXPECT_TRUE(got[static_cast<std::size_t>(k)].wrench[0].array().isNaN().all());
    EXPECT_EQ(got[static_cast<std::size_t>(k)].wrench[1], cleanTick(k).wrench[1]);
  }
  SensorFault sat = fault(Type::kFtSaturation, 2000.0);
  sat.side = SensorFault::Side::kRight;
  sat.axis = 2;
  got = injected(sat);
  EXPECT_EQ(changedTicks(got), ticksFrom(kFirst, kLength));
  for (int k = kFirst; k < kFirst + kLength; ++k) {
    EXPECT_EQ(got[static_cast<std::size_t>(k)].wrench[1][2], cleanTick(k).wrench[1][2] + 2000.0);
    EXPECT_EQ(got[static_cast<std::size_t>(k)].wrench[0], cleanTick(k).wrench[0]);
  }
}

TEST(FaultInjector, StampJitterStaysWithinItsBoundOnItsTicks) {
  const std::vector<Tick> got = injected(fault(Type::kStampJitter, 4e-4));
  EXPECT_EQ(changedTicks(got), ticksFrom(kFirst, kLength));
  double largest = 0.0;
  for (int k = kFirst; k < kFirst + kLength; ++k) {
    const double d = got[static_cast<std::size_t>(k)].stamp - k * kDt;
    EXPECT_LE(std::abs(d), 4e-4);
    largest = std::max(largest, std::abs(d));
  }
  EXPECT_GT(largest, 1e-5);  // it does jitter
  // the same seed gives the same jitter
  const std::vector<Tick> again = injected(fault(Type::kStampJitter, 4e-4));
  for (int k = 0; k < kTicks; ++k) {
    EXPECT_EQ(again[static_cast<std::size_t>(k)].stamp, got[static_cast<std::size_t>(k)].stamp);
  }
}

TEST(FaultInjector, AnImpactClipsAtTheAccelerometerRange) {
  // the BMI088 preset (±6 g): a 300 m/s² impact on x reads exactly the range on its ticks
  const ImuConfig config = imu_presets::bmi088();
  const double range = config.accelerometer.range;
  ImuModel imu(config, kDt, 3);
  FaultInjector inj({fault(Type::kAccelClipping, 300.0)}, {-1}, 3, 0);
  for (int k = 0; k < kTicks; ++k) {
    inj.beginTick(k * kDt);
    ImuTruth truth;
    truth.I_f = Eigen::Vector3d(0.0, 0.0, 9.81);
    inj.onImuTruth(truth);
    const ImuReading& r = imu.step(k * kDt, truth);
    const bool in_window = k >= kFirst && k < kFirst + kLength;
    EXPECT_EQ(r.I_f.x() == range, in_window) << "tick " << k;
    EXPECT_LT(std::abs(r.I_f.z() - 9.81), 1.0);
  }
}

}  // namespace
}  // namespace ow::sim

// libFuzzer target: ow::ComModule (both CoM estimators) ticked with a standing robot's CoMM inputs
// — CoM pose and twist, IMU, lever arm, kinematic covariance — each record of the input spoiling
// one field for a few ticks (fuzz_support.hpp). After every tick: every output finite, every
// covariance symmetric PSD, a non-finite screened input never answered with a clean status;
// after the input: nominal ticks until both statuses are clean and the filtered CoM and DCM
// are back on the kinematic CoM, within kRecoveryTicks.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "ow/estimator/com_module.hpp"

namespace ow::fuzz {
namespace {

/// the standing CoM in W (m), IMU at rest, level
const Eigen::Vector3d kStandingCom(0.0, 0.0, 0.85);
constexpr int kMaxRecords = 64;
/// 2 s at 1 kHz: ten times the reset timeout, twenty the rejections before a reset
constexpr int kRecoveryTicks = 2000;

/// What one tick feeds the real robot's estimator.
struct Tick {
  /// field 1: the clock advances by this much (s); field 2: the stamp is `glitch`, a sample
  /// stamped wrongly while the clock goes on
  double dt = 1e-3;
  bool glitch = false;
  double glitch_stamp = 0.0;
  ComInput in;
  bool screened_non_finite = false;  // a non-finite value in a field the estimator screens
};

Tick nominalTick() {
  Tick t;
  t.in.W_T_M.topRightCorner<3, 1>() = kStandingCom;
  t.in.imu.linear_acceleration = Eigen::Vector3d(0.0, 0.0, 9.81);
  return t;
}

Eigen::Matrix3d pitched(double angle) {
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY()).toRotationMatrix();
}

/// A record's value in the plausible mode (plausibleOnly()): within the BMI088's full scale
/// (2000 °/s, 24 g), a glitched stamp within 1 s of the clock, a covariance PSD.
double plausible(int field, double v) {
  if (!plausibleOnly() || !std::isfinite(v)) return v;
  constexpr double kGyroRange = 2000.0 * 3.14159265358979323846 / 180.0, kAccelRange = 24 * 9.81;
  if ((field >= 3 && field <= 5) || (field >= 20 && field <= 22) || field == 31) {
    return withinRange(v, kGyroRange);
  }
  if (field == 1) return withinRange(v, 1.0);  // a period within 1 s
  if (field >= 6 && field <= 8) return withinRange(v, kAccelRange);
  if (field >= 9 && field <= 12) return withinRange(v, 2.0);
  if (field >= 14 && field <= 19) return withinRange(v, 10.0);
  if (field == 23 || (field >= 24 && field <= 26)) return withinRange(v, 2.0);
  if (field == 27 || field == 28) return std::abs(withinRange(v, 1.0));
  if (field == 29) return withinRange(v, 1e-6);  // |P03| ≤ √(P00 P33) = 3.2e-6
  if (field == 30) return 0.0;                   // symmetric
  return v;
}

/// the 6×6 kinematic covariance a record sets: a nominal diagonal with one entry changed
void spoilCovariance(int field, double v, Eigen::Matrix<double, 6, 6>& P) {
  P = Eigen::Matrix<double, 6, 6>::Zero();
  P.diagonal() << 1e-8, 1e-8, 1e-8, 1e-3, 1e-3, 1e-3;
  if (field == 27) P = v * Eigen::Matrix<double, 6, 6>::Identity();
  if (field == 28) P(0, 0) = v;
  if (field == 29) P(0, 3) = P(3, 0) = v;
  if (field == 30) P(0, 1) = v;  // not symmetric
}

/// Applies one record's field to the tick (fields 0-31; others leave it nominal).
void spoil(int field, double raw, Tick& t) {
  if (leftNominal(raw, field == 1 || field == 2)) return;
  const double v = plausible(field, raw);
  ComInput& in = t.in;
  ImuSensor& imu = in.imu;
  const bool screened = (field >= 1 && field <= 23) || field == 31;
  if (field == 1) t.dt = v;
  if (field == 2) {
    t.glitch = true;
    t.glitch_stamp = v;
  }
  if (field >= 3 && field <= 5) imu.angular_velocity[field - 3] = v;
  if (field >= 6 && field <= 8) imu.linear_acceleration[field - 6] = v;
  if (field == 9) imu.orientation.w = v;
  if (field == 10) imu.orientation.x = v;
  if (field == 11) imu.orientation.y = v;
  if (field == 12) imu.orientation.z = v;
  if (field == 13) {
    // the robot pitched by v (rad): the IMU's attitude and the kinematic rotation agree
    imu.orientation = Quaternion::fromEigen(Eigen::Quaterniond(pitched(v)));
    in.W_T_M.topLeftCorner<3, 3>() = pitched(v);
  }
  if (field >= 14 && field <= 16) in.W_T_M(field - 14, 3) = v;
  if (field >= 17 && field <= 22) in.W_v_M[field - 17] = v;
  if (field == 23) in.W_T_M(0, 1) = v;
  if (field >= 24 && field <= 26) {
    in.W_r_IM = Eigen::Vector3d::Zero();
    in.W_r_IM[field - 24] = v;
  }
  if (field >= 27 && field <= 30) spoilCovariance(field, v, in.kinematic_covariance);
  if (field == 31) {
    imu.angular_velocity.setConstant(v);
    imu.linear_acceleration.setConstant(v);
  }
  if (screened && !std::isfinite(v)) t.screened_non_finite = true;
}

/// The stamp of a tick on `clock` (s), and the clock after it. A period that would take the clock
/// beyond 1e9 s (32 years) is a wrong stamp, not a clock: the clock goes on by 1 ms.
double stampOf(const Tick& t, double& clock) {
  // a period that is not positive is a sample stamped in the past: the clock does not go back
  const double next = clock + t.dt;
  if (t.glitch || !(t.dt > 0.0) || !(std::abs(next) < 1e9)) {
    clock += 1e-3;
    if (t.glitch && plausibleOnly() && std::isfinite(t.glitch_stamp)) {
      return clock + std::clamp(t.glitch_stamp, -1.0, 1.0);
    }
    return t.glitch ? t.glitch_stamp : next;
  }
  clock = next;
  return next;
}

/// The module, its clock and the tick count: one fuzz input's run.
struct Run {
  explicit Run(const ComModuleConfig& c) : comm(c) {}
  ComModule comm;
  double clock = 0.0;
  int tick = 0;
  UpdateStatus last_real, last_commanded;

  ComModuleOutput step(const Tick& t) {
    ++tick;
    // the estimate's stamp before the tick (not the last stamp without a timestamp flag: a tick
    // after a gap whose measurements cannot re-initialize changes nothing either)
    const double previous = comm.real().estimate().stamp;
    ComInput in = t.in;
    in.stamp = stampOf(t, clock);
    const ComModuleOutput out = comm.update(in, in);
    checkTick(out, t.screened_non_finite || !std::isfinite(in.stamp), previous);
    return out;
  }

  void checkTick(const ComModuleOutput& out, bool non_finite, double previous) const {
    check(out.real != nullptr && out.commanded != nullptr, tick, "no estimate");
    const bool clean = out.real_status.clean() && out.commanded_status.clean();
    check(!(non_finite && clean), tick, "a non-finite input got a clean status");
    if (!out.real_status.accepted()) {
      check(comm.real().estimate().stamp == previous || !comm.real().initialized(), tick,
            "a rejected tick changed the estimate's stamp");
    }
    if (!comm.real().initialized()) return;
    checkEstimate(*out.real, tick, "real");
    checkFilter(comm.real(), tick, "real");
    if (comm.commanded().initialized()) {
      checkEstimate(*out.commanded, tick, "commanded");
      checkFilter(comm.commanded(), tick, "commanded");
    }
  }

  /// nominal ticks until the statuses clear and the estimate is back on the kinematics
  void recover() {
    const Tick nominal = nominalTick();
    for (int k = 0; k < kRecoveryTicks; ++k) {
      const ComModuleOutput out = step(nominal);
      last_real = out.real_status;
      last_commanded = out.commanded_status;
      const bool clean = out.real_status.clean() && out.commanded_status.clean();
      const Eigen::Vector3d c = out.real->pose.head<3>();
      const bool back = (c - kStandingCom).norm() < 0.05 &&
                        (out.real->dcm - kStandingCom).head<2>().norm() < 0.05;
      if (clean && back && comm.real().initialized()) return;
    }
    char real[512], commanded[512], detail[1200];
    const ComEstimate& e = comm.real().estimate();
    std::snprintf(detail, sizeof(detail),
                  "after %d nominal ticks: real %s, commanded %s; CoM %g %g %g, DCM %g %g %g",
                  kRecoveryTicks, describe(last_real, real, 512),
                  describe(last_commanded, commanded, 512), e.pose[0], e.pose[1], e.pose[2],
                  e.dcm[0], e.dcm[1], e.dcm[2]);
    fail(tick, "no recovery: statuses not clean or the estimate not back on the kinematics",
         detail);
  }
};

}  // namespace
}  // namespace ow::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ow::fuzz;
  if (size < 1) return 0;
  ow::ComModuleConfig config;
  config.commanded_uses_imu = (data[0] & 1) != 0;
  Run run(config);
  // five nominal ticks (none when bit 7 of the first byte is set: the first record is the first
  // sample; not in the plausible mode), then the records, then the recovery
  const int start = (data[0] & 0x80) != 0 && !plausibleOnly() ? 0 : 5;
  for (int k = 0; k < start; ++k) run.step(nominalTick());
  RecordReader reader(data + 1, size - 1);
  Record r;
  for (int n = 0; n < kMaxRecords && reader.next(r); ++n) {
    Tick t = nominalTick();
    spoil(r.field, r.value, t);
    for (int k = 0; k < r.ticks; ++k) run.step(t);
  }
  run.recover();
  return 0;
}

// libFuzzer target: the robot-side pipeline (ow::robot::RobotPipeline) of the robot tests' inline
// biped (tests/robot/biped.hpp) standing on both feet, each record of the input spoiling one of
// its sensor readings — stamp, gyro, accelerometer, IMU attitude, joint angles and rates,
// commanded joints, ankle wrenches — for a few ticks (fuzz_support.hpp). After every tick: every
// output and state finite, the CoMMs' covariances symmetric PSD, a non-finite reading never
// answered with a clean status; after the input: nominal ticks until every status is clean and
// the filtered CoM and DCM are back on the kinematic CoM, within kRecoveryTicks.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "biped.hpp"
#include "fuzz_support.hpp"
#include "ow/robot/robot_pipeline.hpp"

namespace ow::fuzz {
namespace {

constexpr int kMaxRecords = 64;
/// 2 s at 1 kHz: ten times the CoMM's reset timeout, twenty its rejections before a reset
constexpr int kRecoveryTicks = 2000;

RobotPipelineConfig bipedConfig(BaseOrientationSource source) {
  RobotPipelineConfig c;
  c.base_orientation = source;
  c.comm.estimator.nominal_com_height = 0.85;
  c.com_offset.enabled = true;  // the CoM offset stage runs too (off by default)
  // 12-bit encoders: LSB²/12, finite differences at 1 kHz (as tests/robot)
  const double lsb = 2.0 * 3.14159265358979323846 / 4096.0;
  c.joint_angle_variance = lsb * lsb / 12.0;
  c.joint_velocity_variance = 2.0 * c.joint_angle_variance / 1e-6;
  return c;
}

/// the model of each base-orientation source, built once per process
const RobotPipelineModel& bipedPipelineModel(int source) {
  static const RobotPipelineModel models[3] = {
      {test::bipedModel(), test::bipedDescription(), test::bipedJoints(),
       bipedConfig(BaseOrientationSource::kStanceFoot)},
      {test::bipedModel(), test::bipedDescription(), test::bipedJoints(),
       bipedConfig(BaseOrientationSource::kImu)},
      {test::bipedModel(), test::bipedDescription(), test::bipedJoints(),
       bipedConfig(BaseOrientationSource::kFused)}};
  return models[source % 3];
}

/// the standing biped's wrench on each foot: half its weight at the sole's centre
Wrench standingWrench(double scale = 1.0) {
  return test::ankleWrench(scale * 0.5 * test::bipedMass() * 9.81, 0.02);
}

/// One tick's readings and how its stamp is made (as com_tick.cpp: a period on the clock, or
/// a wrongly stamped sample while the clock goes on).
struct Tick {
  double dt = 1e-3;
  bool glitch = false;
  double glitch_stamp = 0.0;
  RobotInput in;
  bool non_finite = false;
};

Tick nominalTick(const RobotPipelineModel& model) {
  Tick t;
  t.in = model.makeInput();
  t.in.imu.linear_acceleration = Eigen::Vector3d(0.0, 0.0, 9.81);
  t.in.ankle_wrench = {standingWrench(), standingWrench()};
  return t;
}

/// A record's value in the plausible mode (plausibleOnly()): within the BMI088's full scale
/// (2000 °/s, 24 g) and the F/T sensors' (bipedDescription), joints within ±π and ±20 rad/s.
double plausible(int field, double v) {
  if (!plausibleOnly() || !std::isfinite(v)) return v;
  constexpr double kGyroRange = 2000.0 * 3.14159265358979323846 / 180.0, kAccelRange = 24 * 9.81;
  if ((field >= 3 && field <= 5) || field == 52) return withinRange(v, kGyroRange);
  if (field == 1) return withinRange(v, 1.0);  // a period within 1 s
  if (field >= 6 && field <= 8) return withinRange(v, kAccelRange);
  if (field >= 9 && field <= 12) return withinRange(v, 2.0);
  if ((field >= 14 && field <= 21) || (field >= 30 && field <= 37)) return withinRange(v, 3.2);
  if ((field >= 22 && field <= 29) || field == 38) return withinRange(v, 20.0);
  if (field >= 39 && field <= 50) {
    const Wrench range = test::bipedDescription().wrench_range;
    return withinRange(v, range[(field - 39) % 6]);
  }
  if (field == 51) return withinRange(v, 3.0);
  return v;
}

/// Applies one record's field to the tick (fields 1-52; others leave it nominal).
void spoil(int field, double raw, Tick& t) {
  if (leftNominal(raw, field == 1 || field == 2)) return;
  const double v = plausible(field, raw);
  RobotInput& in = t.in;
  ImuSensor& imu = in.imu;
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
    imu.orientation =
        Quaternion::fromEigen(Eigen::Quaterniond(Eigen::AngleAxisd(v, Eigen::Vector3d::UnitY())));
  }
  if (field >= 14 && field <= 21) in.q[field - 14] = v;
  if (field >= 22 && field <= 29) in.dq[field - 22] = v;
  if (field >= 30 && field <= 37) in.q_cmd[field - 30] = v;
  if (field == 38) in.dq_cmd[0] = v;
  if (field >= 39 && field <= 50) in.ankle_wrench[(field - 39) / 6][(field - 39) % 6] = v;
  if (field == 51) in.ankle_wrench = {standingWrench(v), standingWrench(v)};
  if (field == 52) {
    imu.angular_velocity.setConstant(v);
    imu.linear_acceleration.setConstant(v);
  }
  if (field >= 1 && field <= 52 && !std::isfinite(v)) t.non_finite = true;
}

/// The stamp of a tick on `clock` (s), and the clock after it (as com_tick.cpp).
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

/// Every output and every piece of state that could hold a NaN finite (as
/// tests/robot's expectFinite), the CoMMs' estimates and covariances checked.
void checkPipeline(const RobotPipeline& p, int tick) {
  const RobotOutput& o = p.output();
  check(o.W_T_B.allFinite() && o.W_v_B.allFinite() && o.W_T_M.allFinite() && o.W_v_M.allFinite() &&
            o.W_T_Mc.allFinite() && o.W_v_Mc.allFinite() && o.W_r_IM.allFinite(),
        tick, "odometry output not finite");
  for (const FootState& f : o.feet) {
    check(std::isfinite(f.load) && std::isfinite(f.weight) && f.F_p_cop.allFinite() &&
              f.W_p_cop.allFinite() && f.F_tilt.allFinite(),
          tick, "foot state not finite");
  }
  check(p.attitude().baseOrientation().allFinite(), tick, "base attitude not finite");
  // the CoM offset: finite, within its bound, its covariance symmetric and positive
  const Eigen::Matrix2d& P = o.com_offset_covariance;
  check(o.com_offset.allFinite() && o.zmp.allFinite() && P.allFinite() &&
            o.com_offset.cwiseAbs().maxCoeff() <= p.model().config().com_offset.max_offset &&
            P(0, 1) == P(1, 0) && P(0, 0) > 0.0 && P(1, 1) > 0.0 && P.determinant() > 0.0,
        tick, "CoM offset not finite, beyond its bound or its covariance not PD");
  for (int i = 0; i < 2; ++i) {
    check(p.realOdometry().footPosition(i).allFinite() &&
              p.realOdometry().footOrientation(i).allFinite(),
          tick, "foot anchor not finite");
  }
  check(o.real != nullptr && o.commanded != nullptr, tick, "no CoMM estimate");
  if (p.comm().real().initialized()) {
    checkEstimate(*o.real, tick, "real");
    checkFilter(p.comm().real(), tick, "real");
  }
  if (p.comm().commanded().initialized()) {
    checkEstimate(*o.commanded, tick, "commanded");
    checkFilter(p.comm().commanded(), tick, "commanded");
  }
}

/// the pipeline's flags that are events, not answers to a reading
constexpr std::uint32_t kEvents = static_cast<std::uint32_t>(RobotFlag::kAttitudeInitialized) |
                                  static_cast<std::uint32_t>(RobotFlag::kAttitudeRestarted) |
                                  static_cast<std::uint32_t>(RobotFlag::kFootReanchored) |
                                  static_cast<std::uint32_t>(RobotFlag::kFootLevelled) |
                                  static_cast<std::uint32_t>(RobotFlag::kFeetPlaced);

/// The pipeline, its clock and the tick count: one fuzz input's run.
struct Run {
  explicit Run(const RobotPipelineModel& m) : model(m), pipeline(m) {}
  const RobotPipelineModel& model;
  RobotPipeline pipeline;
  double clock = 0.0;
  int tick = 0;

  const RobotOutput& step(Tick& t) {
    ++tick;
    const double previous = pipeline.output().stamp;
    t.in.stamp = stampOf(t, clock);
    const RobotOutput& out = pipeline.update(t.in);
    const bool clean = (out.status.bits() & ~kEvents) == 0 && out.real_status.clean() &&
                       out.commanded_status.clean();
    check(!((t.non_finite || !std::isfinite(t.in.stamp)) && clean), tick,
          "a non-finite reading got a clean status");
    check(out.status.accepted() || out.stamp == previous, tick,
          "a rejected tick changed the output's stamp");
    checkPipeline(pipeline, tick);
    return out;
  }

  /// nominal ticks until the statuses clear and the estimate is back on the kinematics
  void recover() {
    Tick nominal = nominalTick(model);
    for (int k = 0; k < kRecoveryTicks; ++k) {
      const RobotOutput& out = step(nominal);
      const bool clean =
          out.status.bits() == 0 && out.real_status.clean() && out.commanded_status.clean();
      const Eigen::Vector3d c = out.W_T_M.topRightCorner<3, 1>();
      const bool back = (out.real->pose.head<3>() - c).norm() < 0.05 &&
                        (out.real->dcm - c).head<2>().norm() < 0.05;
      if (clean && back && pipeline.comm().real().initialized()) return;
    }
    const RobotOutput& o = pipeline.output();
    char robot[512], real[512], commanded[512], detail[1800];
    std::snprintf(detail, sizeof(detail),
                  "after %d nominal ticks: pipeline %s, real %s, commanded %s; CoM %g %g %g, "
                  "kinematic CoM %g %g %g",
                  kRecoveryTicks, describe(o.status, robot, 512),
                  describe(o.real_status, real, 512), describe(o.commanded_status, commanded, 512),
                  o.real->pose[0], o.real->pose[1], o.real->pose[2], o.W_T_M(0, 3), o.W_T_M(1, 3),
                  o.W_T_M(2, 3));
    fail(tick, "no recovery: statuses not clean or the estimate not back on the kinematics",
         detail);
  }
};

}  // namespace
}  // namespace ow::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ow::fuzz;
  if (size < 1) return 0;
  Run run(bipedPipelineModel(data[0] & 0x7f));
  // five nominal ticks (none when bit 7 of the first byte is set: the first record is the first
  // sample; not in the plausible mode), then the records (each held for its ticks), then the
  // recovery
  const int start = (data[0] & 0x80) != 0 && !plausibleOnly() ? 0 : 5;
  for (int k = 0; k < start; ++k) {
    Tick t = nominalTick(run.model);
    run.step(t);
  }
  RecordReader reader(data + 1, size - 1);
  Record r;
  for (int n = 0; n < kMaxRecords && reader.next(r); ++n) {
    Tick t = nominalTick(run.model);
    spoil(r.field, r.value, t);
    for (int k = 0; k < r.ticks; ++k) run.step(t);
  }
  run.recover();
  return 0;
}

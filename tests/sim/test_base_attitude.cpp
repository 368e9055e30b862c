// The fused base attitude (gyro + flat stance foot + IMU attitude) and the F/T centre of pressure
// it relies on, both against MuJoCo: the F/T CoP against the CoP of MuJoCo's contact forces, and
// the anchored CoM with the fused attitude against MuJoCo's CoM, compared with the two plain
// sources (the IMU attitude and the stance foot) on the same pushes.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "ow/robot/robot_pipeline.hpp"
#include "ow/sim/harness.hpp"

namespace ow::sim {
namespace {

HarnessConfig config() {
  return defaultHarnessConfig(OWCOMM_HUMANOID_MJCF, OWCOMM_HUMANOID_URDF);
}

/// Angle (rad) between the harness's fused base attitude and MuJoCo's pelvis orientation.
double attitudeError(const Harness& h, const StepRecord& r) {
  const Eigen::Vector4d& q = r.truth.pelvis_quaternion;  // w, x, y, z
  const Eigen::Matrix3d W_R_B_true = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix();
  return Eigen::AngleAxisd(h.robotSide().attitude().baseOrientation() * W_R_B_true.transpose())
      .angle();
}

TEST(FootCop, FromAnkleSensorsMatchesMujocoContactCop) {
  // MuJoCo's own ankle force/torque sensors (noise-free) through footCop, combined over both
  // feet, against the ground-truth CoP from the contact forces; standing and through a push
  HarnessConfig c = config();
  c.duration = 2.0;
  c.pushes = {Push::fromImpulse("pelvis", {0.0, 15.0, 0.0}, 0.5, 0.1)};
  Harness h(c);
  const mjModel* m = h.world().model();
  const char* force[2] = {"l_ankle_force", "r_ankle_force"};
  const char* torque[2] = {"l_ankle_torque", "r_ankle_torque"};
  const char* site[2] = {"l_ankle_ft", "r_ankle_ft"};
  double worst = 0.0, worst_standing = 0.0, sum = 0.0;
  int n = 0;
  for (int k = 0; k < 2000; ++k) {
    const StepRecord& r = h.step();
    if (k < 100) continue;
    const mjData* d = h.world().data();
    Eigen::Vector3d num = Eigen::Vector3d::Zero();
    double fz_sum = 0.0;
    for (int i = 0; i < 2; ++i) {
      const int fa = m->sensor_adr[mj_name2id(m, mjOBJ_SENSOR, force[i])];
      const int ta = m->sensor_adr[mj_name2id(m, mjOBJ_SENSOR, torque[i])];
      const int s = mj_name2id(m, mjOBJ_SITE, site[i]);
      Eigen::Matrix<double, 6, 1> w;
      w << Eigen::Map<const Eigen::Vector3d>(d->sensordata + fa),
          Eigen::Map<const Eigen::Vector3d>(d->sensordata + ta);
      Eigen::Vector2d cop;
      if (!footCop(w, 0.04, 30.0, cop)) continue;
      const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(d->site_xmat + 9 * s);
      const Eigen::Vector3d W_cop = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * s) +
                                    R * Eigen::Vector3d(cop.x(), cop.y(), -0.04);
      num += std::abs(w[2]) * W_cop;
      fz_sum += std::abs(w[2]);
    }
    ASSERT_GT(fz_sum, 0.0);
    const double e = (num / fz_sum - r.truth.cop).head<2>().norm();
    if (r.t < 0.45) worst_standing = std::max(worst_standing, e);
    worst = std::max(worst, e);
    sum += e * e;
    ++n;
  }
  const double rms = std::sqrt(sum / n);
  std::printf("F/T CoP vs contact CoP: standing worst %.2f mm, run RMS %.2f mm, worst %.2f mm\n",
              1e3 * worst_standing, 1e3 * rms, 1e3 * worst);
  // footCop neglects the 1.6 kg foot below the sensor (its weight at 2 cm from the sensor axis
  // and its acceleration): ≈ 1 mm while standing, a few mm while the push rocks the robot and a
  // foot is lightly loaded (measured 3.8 / 2.6 / 14.8 mm; a sign error in footCop gives
  // centimetres); the attitude's edge margin (10 mm) is
  // chosen with that in view
  EXPECT_LT(worst_standing, 5e-3);
  EXPECT_LT(rms, 4e-3);
  EXPECT_LT(worst, 3e-2);
}

TEST(FootCop, SoleTiltFromComplianceMatchesMujoco) {
  // the default sole compliance (identified on this model's MuJoCo contact) through footContact
  // and the sole's time constant, fed with MuJoCo's own ankle sensors (noise-free, unsaturated),
  // against the feet's true tilt from their orientation at t = 0; forward and sideways pushes
  HarnessConfig c = config();
  c.duration = 3.0;
  c.dcm_source = DcmSource::kTrue;  // the robot's motion independent of any estimator
  c.pushes = {Push::fromImpulse("pelvis", {15.0, 0.0, 0.0}, 1.0, 0.1),
              Push::fromImpulse("pelvis", {0.0, 15.0, 0.0}, 2.0, 0.1)};
  Harness h(c);
  const mjModel* m = h.world().model();
  const char* force[2] = {"l_ankle_force", "r_ankle_force"};
  const char* torque[2] = {"l_ankle_torque", "r_ankle_torque"};
  const char* body[2] = {"l_foot", "r_foot"};
  const ow::ContactConfig ba;
  const double beta = m->opt.timestep / (m->opt.timestep + ba.sole_time_constant);
  Eigen::Matrix<double, 6, 1> unsaturated = Eigen::Matrix<double, 6, 1>::Constant(1e9);
  std::array<Eigen::Matrix3d, 2> R0;
  std::array<Eigen::Vector3d, 2> tilt{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  Eigen::Vector2d err_model = Eigen::Vector2d::Zero(), err_flat = Eigen::Vector2d::Zero();
  int n = 0;
  for (int k = 0; k < 3000; ++k) {
    const StepRecord& r = h.step();
    const mjData* d = h.world().data();
    for (int i = 0; i < 2; ++i) {
      const int b = mj_name2id(m, mjOBJ_BODY, body[i]);
      const Eigen::Matrix3d R =
          Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * b);
      if (k == 0) R0[i] = R;
      const int fa = m->sensor_adr[mj_name2id(m, mjOBJ_SENSOR, force[i])];
      const int ta = m->sensor_adr[mj_name2id(m, mjOBJ_SENSOR, torque[i])];
      Eigen::Matrix<double, 6, 1> w;
      w << Eigen::Map<const Eigen::Vector3d>(d->sensordata + fa),
          Eigen::Map<const Eigen::Vector3d>(d->sensordata + ta);
      const FootContact fc =
          footContact(w, SoleGeometry{}, unsaturated, 30.0, ba.cop_edge_margin, ba.sole_compliance);
      // the same first-order settling as the harness, restarted while the foot is not flat
      tilt[i] = fc.flat ? Eigen::Vector3d(tilt[i] + beta * (fc.F_tilt - tilt[i])) : fc.F_tilt;
      if (r.t < 0.5 || !fc.loaded || !fc.flat) continue;
      const Eigen::AngleAxisd aa(R0[i].transpose() * R);  // the tilt in the foot's frame
      const Eigen::Vector3d truth = aa.angle() * aa.axis();
      err_model += (truth - tilt[i]).head<2>().cwiseAbs2();
      err_flat += truth.head<2>().cwiseAbs2();
      ++n;
    }
  }
  ASSERT_GT(n, 1000);
  err_model = (err_model / n).cwiseSqrt();
  err_flat = (err_flat / n).cwiseSqrt();
  std::printf(
      "sole tilt RMS (roll, pitch): flat-foot assumption %.3f, %.3f mrad; compliance "
      "model %.3f, %.3f mrad\n",
      1e3 * err_flat.x(), 1e3 * err_flat.y(), 1e3 * err_model.x(), 1e3 * err_model.y());
  // the linear model leaves 0.15–0.21 of the pitch tilt and 0.31–0.44 of the roll tilt (the
  // narrow sole's edges lift early: roll is less linear) in the identification runs and here; a
  // wrong sign leaves more than all of it, a doubled compliance about all of it
  EXPECT_LT(err_model.x(), 0.55 * err_flat.x());
  EXPECT_LT(err_model.y(), 0.3 * err_flat.y());
}

/// Horizontal RMS error (m) of the real FKM's anchored CoM against MuJoCo's over a 3 s run with a
/// 0.1 s pelvis push of `impulse` at 1 s; `flat_share` gets the fraction of ticks the fused
/// attitude used the stance foot; `sole_compliance` replaces the default one; `attitude_rms` gets
/// the fused base attitude's RMS error (rad) against MuJoCo's pelvis orientation.
double anchoredComRms(ow::BaseOrientationSource source, const Eigen::Vector3d& impulse,
                      double* flat_share = nullptr,
                      const Eigen::Vector2d* sole_compliance = nullptr,
                      double* attitude_rms = nullptr, std::uint64_t seed = 1) {
  HarnessConfig c = config();
  c.seed = seed;
  c.duration = 3.0;
  c.robot.base_orientation = source;
  if (sole_compliance != nullptr) c.robot.contacts.sole_compliance = *sole_compliance;
  c.dcm_source = DcmSource::kTrue;  // the same closed loop for every source
  c.pushes = {Push::fromImpulse("pelvis", impulse, 1.0, 0.1)};
  Harness h(c);
  double sum = 0.0, sum_attitude = 0.0;
  int n = 0, flat = 0;
  h.run([&](const StepRecord& r) {
    if (r.t < 0.5) return;
    sum += (r.raw_com - r.truth.com).head<2>().squaredNorm();
    flat += r.stance_foot_flat ? 1 : 0;
    if (source == ow::BaseOrientationSource::kFused) {
      sum_attitude += std::pow(attitudeError(h, r), 2);
    }
    ++n;
  });
  if (flat_share) *flat_share = static_cast<double>(flat) / n;
  if (attitude_rms) *attitude_rms = std::sqrt(sum_attitude / n);
  return std::sqrt(sum / n);
}

TEST(BaseAttitude, ImuDropoutPropagatesWithTheLegsRate) {
  // the IMU drops out for 50 ms at the start of a 20 N s forward push, while the pelvis pitches
  // and no foot is flat: the attitude runs on the legs' rate (stance foot at rest) instead of the
  // last gyro sample, which it held before (13 mrad of pitch error at the end of the dropout).
  // Over seeds 1-8: the closed loop makes each seed's push a different motion (one seed's worst
  // ranges 2.5-7.8 mrad, and moved by 3 mrad when the DCM's b began to follow the CoM height)
  constexpr int kSeeds = 8;
  double mean = 0.0, worst_seed = 0.0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    HarnessConfig c = config();
    c.seed = static_cast<std::uint64_t>(seed);
    c.duration = 1.2;
    c.pushes = {Push::fromImpulse("pelvis", {20.0, 0.0, 0.0}, 1.0, 0.1)};
    SensorFault dropout;
    dropout.type = SensorFault::Type::kImuDropout;
    dropout.start = 1.03;
    dropout.duration = 0.05;
    c.faults = {dropout};
    Harness h(c);
    double worst = 0.0;
    h.run([&](const StepRecord& r) {
      if (r.t < 1.03 || r.t > 1.1) return;
      worst = std::max(worst, attitudeError(h, r));
    });
    mean += worst / kSeeds;
    worst_seed = std::max(worst_seed, worst);
  }
  std::printf(
      "attitude error through a 50 ms IMU dropout in a push, seeds 1-8: mean %.2f, "
      "worst %.2f mrad\n",
      1e3 * mean, 1e3 * worst_seed);
  // the legs' rate integrates the 12-bit encoders' angles (LSB 1.5 mrad) and ignores the soles'
  // rolling (measured mean 4.7, worst 7.8 mrad); the held gyro sample gave 13 mrad: require at
  // most half that on average, and less than it on every seed
  EXPECT_LT(mean, 6.5e-3);
  EXPECT_LT(worst_seed, 13e-3);
}

TEST(BaseAttitude, FusedAnchoringBeatsImuAttitudeAndStanceFootOnPushes) {
  // default sensors (BMI088 attitude ±0.5°, 12-bit encoders): the fused attitude must give a
  // better anchored CoM than either plain source on a push that rolls the feet (35 N s sideways)
  // and on one that does not (15 N s forward)
  for (const Eigen::Vector3d& J :
       {Eigen::Vector3d(15.0, 0.0, 0.0), Eigen::Vector3d(0.0, 35.0, 0.0)}) {
    double flat = 0.0;
    const double fused = anchoredComRms(ow::BaseOrientationSource::kFused, J, &flat);
    const double imu = anchoredComRms(ow::BaseOrientationSource::kImu, J);
    const double foot = anchoredComRms(ow::BaseOrientationSource::kStanceFoot, J);
    std::printf(
        "push %s N s: anchored CoM RMS fused %.2f mm, IMU attitude %.2f mm, stance foot "
        "%.2f mm; stance foot flat %.0f %% of ticks\n",
        J.x() > 0 ? "15 forward" : "35 sideways", 1e3 * fused, 1e3 * imu, 1e3 * foot, 100.0 * flat);
    EXPECT_LT(fused, imu) << J.transpose();
    EXPECT_LT(fused, foot) << J.transpose();
    // the 15 N s push leaves the stance foot flat most of the time (measured 87 %); the 35 N s one
    // puts its CoP on an edge (or saturates the ankle torque) often (measured 71 % of ticks)
    if (J.x() > 0) {
      EXPECT_GT(flat, 0.5) << J.transpose();
    } else {
      EXPECT_LT(flat, 0.9) << J.transpose();
    }
  }
}

TEST(BaseAttitude, SoleComplianceImprovesTheFusedAttitude) {
  // the flat stance foot corrects the attitude through its orientation tilted by the sole's
  // compliance, not the anchored one: the fused attitude against MuJoCo's pelvis orientation with
  // the default compliance and with a rigid sole, default sensors, forward and sideways pushes
  // (means over seeds 1-3: one seed's noise moves the forward CoM figures by ±10 %)
  const Eigen::Vector2d rigid = Eigen::Vector2d::Zero();
  constexpr int kSeeds = 3;
  for (const Eigen::Vector3d& J :
       {Eigen::Vector3d(15.0, 0.0, 0.0), Eigen::Vector3d(0.0, 15.0, 0.0)}) {
    double attitude_compliant = 0.0, attitude_rigid = 0.0, com_compliant = 0.0, com_rigid = 0.0;
    for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
      double a_compliant = 0.0, a_rigid = 0.0;
      com_compliant += anchoredComRms(ow::BaseOrientationSource::kFused, J, nullptr, nullptr,
                                      &a_compliant, seed) /
                       kSeeds;
      com_rigid +=
          anchoredComRms(ow::BaseOrientationSource::kFused, J, nullptr, &rigid, &a_rigid, seed) /
          kSeeds;
      attitude_compliant += a_compliant / kSeeds;
      attitude_rigid += a_rigid / kSeeds;
    }
    std::printf(
        "push %s 15 N s: base attitude RMS with sole compliance %.3f mrad, rigid %.3f mrad; "
        "anchored CoM RMS %.2f vs %.2f mm\n",
        J.x() > 0 ? "forward" : "sideways", 1e3 * attitude_compliant, 1e3 * attitude_rigid,
        1e3 * com_compliant, 1e3 * com_rigid);
    EXPECT_LT(attitude_compliant, attitude_rigid) << J.transpose();
    // the CoM gains too where the attitude error dominates it (sideways: measured 0.89 vs
    // 1.18 mm); forward the feet's creep in MuJoCo's soft friction (≈ 0.5 mm, which no foot
    // model here sees) dominates and the compliant sole costs the CoM some (measured 0.65 vs
    // 0.59 mm, +10 %; with the polar-method noise of earlier versions 0.64 vs 0.60): at most 15 %
    if (J.y() > 0) {
      EXPECT_LT(com_compliant, com_rigid) << J.transpose();
    } else {
      EXPECT_LT(com_compliant, 1.15 * com_rigid) << J.transpose();
    }
  }
}

}  // namespace
}  // namespace ow::sim

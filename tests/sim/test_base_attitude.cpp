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

#include "ow/sim/base_attitude.hpp"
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
  return Eigen::AngleAxisd(h.baseAttitude()->baseOrientation() * W_R_B_true.transpose()).angle();
}

TEST(FootCop, ClosedFormOfAWrench) {
  // a 600 N load at (0.03, −0.02) in S on a sole 0.04 m below the sensor, plus a 20 N shear in x:
  // the wrench the leg exerts on a light foot is f = −F_ground, τ = (p − s) × f
  const Eigen::Vector3d F_ground(20.0, 0.0, 600.0), p(0.03, -0.02, -0.04);
  const Eigen::Vector3d f = -F_ground, tau = p.cross(f);
  Eigen::Matrix<double, 6, 1> w;
  w << f, tau;
  Eigen::Vector2d cop;
  ASSERT_TRUE(footCop(w, 0.04, 30.0, cop));
  EXPECT_NEAR(cop.x(), 0.03, 1e-12);
  EXPECT_NEAR(cop.y(), -0.02, 1e-12);
  // the opposite sign convention gives the same CoP; too light a load gives none
  ASSERT_TRUE(footCop(-w, 0.04, 30.0, cop));
  EXPECT_NEAR(cop.x(), 0.03, 1e-12);
  EXPECT_FALSE(footCop(w * 0.01, 0.04, 30.0, cop));
  SoleGeometry sole;  // x ∈ [−0.09, 0.13], y ∈ [−0.06, 0.06]
  EXPECT_NEAR(copMargin(sole, Eigen::Vector2d(0.03, -0.02)), 0.04, 1e-12);
  EXPECT_NEAR(copMargin(sole, Eigen::Vector2d(0.125, 0.0)), 0.005, 1e-12);
  EXPECT_LT(copMargin(sole, Eigen::Vector2d(0.0, 0.07)), 0.0);
}

TEST(FootCop, ContactFlatInsideRollingAtAnEdgeOrWhenTheTorqueSaturates) {
  SoleGeometry sole;  // x ∈ [−0.09, 0.13], y ∈ [−0.06, 0.06] in S, sensor 0.04 above the sole
  Eigen::Matrix<double, 6, 1> range;
  range << 500.0, 500.0, 900.0, 20.0, 20.0, 20.0;  // the Axia80-M20's
  // the leg's wrench on a light foot with the ground force F at p (S frame): f = −F, τ = p × f
  auto wrench = [](double fz, double x, double y) {
    const Eigen::Vector3d f(0.0, 0.0, -fz), p(x, y, -0.04);
    Eigen::Matrix<double, 6, 1> w;
    w << f, p.cross(f);
    return w;
  };
  // 300 N at (0.02, 0.01): 40 mm from the nearest edge, torques 3 and 6 N m
  FootContact c = footContact(wrench(300.0, 0.02, 0.01), sole, range, 30.0, 0.01);
  EXPECT_TRUE(c.loaded);
  EXPECT_TRUE(c.flat);
  EXPECT_NEAR(c.F_p_cop.x(), 0.02 + sole.F_p_S.x(), 1e-12);
  EXPECT_NEAR(c.F_p_cop.z(), sole.F_p_S.z() - 0.04, 1e-12);
  // 5 mm from the +y edge: inside the sole but within the 10 mm margin
  c = footContact(wrench(300.0, 0.0, 0.055), sole, range, 30.0, 0.01);
  EXPECT_TRUE(c.loaded);
  EXPECT_FALSE(c.flat);
  // 720 N at y = 0.06: τ_x = 43 N m, clipped to the 20 N m range as the sensor reports it; the
  // CoP the clipped wrench gives (28 mm) is inside the margin test, the saturation is not
  Eigen::Matrix<double, 6, 1> w = wrench(720.0, 0.0, 0.06);
  w[3] = std::copysign(20.0, w[3]);
  c = footContact(w, sole, range, 30.0, 0.01);
  EXPECT_TRUE(c.loaded);
  EXPECT_FALSE(c.flat);
  EXPECT_NEAR(c.F_p_cop.y(), sole.y_max + sole.F_p_S.y(), 1e-12);  // taken on that edge
  // too light for a CoP
  EXPECT_FALSE(footContact(wrench(10.0, 0.0, 0.0), sole, range, 30.0, 0.01).loaded);
  // the sole's compliance tilts the foot by c·M, M the load's moment about the sole's centre
  // (0.02, 0) in S: 300 N at (0.05, −0.02) is 30 mm ahead of it (toe down: +pitch) and 20 mm to
  // the right (right edge down: +roll)
  c = footContact(wrench(300.0, 0.05, -0.02), sole, range, 30.0, 0.01, Eigen::Vector2d(2e-4, 1e-4));
  EXPECT_NEAR(c.F_tilt.x(), 2e-4 * 300.0 * 0.02, 1e-12);
  EXPECT_NEAR(c.F_tilt.y(), 1e-4 * 300.0 * 0.03, 1e-12);
  EXPECT_EQ(c.F_tilt.z(), 0.0);
  EXPECT_EQ(footContact(wrench(300.0, 0.05, -0.02), sole, range, 30.0, 0.01).F_tilt,
            Eigen::Vector3d::Zero());  // rigid by default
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
  const BaseAttitudeConfig ba;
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
double anchoredComRms(BaseOrientationSource source, const Eigen::Vector3d& impulse,
                      double* flat_share = nullptr,
                      const Eigen::Vector2d* sole_compliance = nullptr,
                      double* attitude_rms = nullptr, std::uint64_t seed = 1) {
  HarnessConfig c = config();
  c.seed = seed;
  c.duration = 3.0;
  c.real_base_orientation = source;
  if (sole_compliance != nullptr) c.base_attitude.sole_compliance = *sole_compliance;
  c.dcm_source = DcmSource::kTrue;  // the same closed loop for every source
  c.pushes = {Push::fromImpulse("pelvis", impulse, 1.0, 0.1)};
  Harness h(c);
  double sum = 0.0, sum_attitude = 0.0;
  int n = 0, flat = 0;
  h.run([&](const StepRecord& r) {
    if (r.t < 0.5) return;
    sum += (r.raw_com - r.truth.com).head<2>().squaredNorm();
    flat += r.stance_foot_flat ? 1 : 0;
    if (h.baseAttitude() != nullptr) sum_attitude += std::pow(attitudeError(h, r), 2);
    ++n;
  });
  if (flat_share) *flat_share = static_cast<double>(flat) / n;
  if (attitude_rms) *attitude_rms = std::sqrt(sum_attitude / n);
  return std::sqrt(sum / n);
}

TEST(BaseAttitude, RestartsFromTheStanceFootWhenTheGateLocksItOut) {
  // a gyro bias far beyond what the filter expects (0.3 rad/s, prior 0.001 rad/s) walks the
  // attitude away from the flat foot faster than the bias can be learnt; once the foot's
  // orientation is beyond the gate it is never used again, and soon the IMU's neither — unless
  // the filter restarts from the foot when the IMU sides with it
  BaseAttitudeConfig c;
  c.initial_gyro_bias_stddev = 1e-3;
  c.gyro_bias_random_walk = 1e-6;
  auto final_error = [&](int max_rejections, int* restarts) {
    c.max_kinematic_rejections = max_rejections;
    BaseAttitudeFilter f(c, Eigen::Matrix3d::Identity());
    const Eigen::Matrix3d level = Eigen::Matrix3d::Identity();
    f.reset(level);
    const Eigen::Quaterniond imu = Eigen::Quaterniond::Identity();  // the IMU's attitude: level
    for (int k = 0; k < 3000; ++k) {
      f.predict(Eigen::Vector3d(0.3, 0.0, 0.0), 1e-3);  // the robot stands still
      f.correct(&imu, &level);
    }
    *restarts = f.restarts();
    return Eigen::AngleAxisd(f.baseOrientation()).angle();
  };
  int restarts = 0;
  const double locked = final_error(1 << 30, &restarts);
  EXPECT_EQ(restarts, 0);
  EXPECT_GT(locked, 0.5);  // 0.3 rad/s for 3 s, less what was learnt before the lock-out
  const double recovering = final_error(100, &restarts);
  EXPECT_GT(restarts, 0);
  // a restart comes once the filter is 0.05 rad (imu_orientation_stddev) from the IMU and the
  // foot has been rejected for 100 ticks: at most 0.05 + 100 × 0.3e-3 = 0.08 rad at any time
  EXPECT_LT(recovering, 0.1);
  std::printf("attitude error after 3 s: %.3f rad without restarts, %.4f rad with (%d restarts)\n",
              locked, recovering, restarts);
}

TEST(BaseAttitude, ImuDropoutPropagatesWithTheLegsRate) {
  // the IMU drops out for 50 ms at the start of a 20 N s forward push, while the pelvis pitches
  // and no foot is flat: the attitude runs on the legs' rate (stance foot at rest) instead of the
  // last gyro sample, which it held before (13 mrad of pitch error at the end of the dropout)
  HarnessConfig c = config();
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
  std::printf("attitude error through a 50 ms IMU dropout in a push: worst %.2f mrad\n",
              1e3 * worst);
  // the legs' rate integrates the 12-bit encoders' angles (LSB 1.5 mrad) and ignores the soles'
  // rolling (measured 5.2 mrad); the held gyro sample gave 13 mrad: require at most half that
  EXPECT_LT(worst, 6.5e-3);
}

TEST(BaseAttitude, FusedAnchoringBeatsImuAttitudeAndStanceFootOnPushes) {
  // default sensors (BMI088 attitude ±0.5°, 12-bit encoders): the fused attitude must give a
  // better anchored CoM than either plain source on a push that rolls the feet (35 N s sideways)
  // and on one that does not (15 N s forward)
  for (const Eigen::Vector3d& J :
       {Eigen::Vector3d(15.0, 0.0, 0.0), Eigen::Vector3d(0.0, 35.0, 0.0)}) {
    double flat = 0.0;
    const double fused = anchoredComRms(BaseOrientationSource::kFused, J, &flat);
    const double imu = anchoredComRms(BaseOrientationSource::kGiven, J);
    const double foot = anchoredComRms(BaseOrientationSource::kStanceFoot, J);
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
      com_compliant +=
          anchoredComRms(BaseOrientationSource::kFused, J, nullptr, nullptr, &a_compliant, seed) /
          kSeeds;
      com_rigid +=
          anchoredComRms(BaseOrientationSource::kFused, J, nullptr, &rigid, &a_rigid, seed) /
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

namespace ow::sim {
namespace {

// A foot re-anchored with a tilt (it landed on its toe) and then levelled keeps its heading and
// its anchored position and loses the tilt: the CoM through that foot moves only by the tilt
// taken out of the leg's orientation.
TEST(Fkm, LevelFootKeepsHeadingAndPositionAndDropsTheTilt) {
  Harness h(config());
  const ow::RobotModel robot = ow::loadUrdfFile(OWCOMM_HUMANOID_URDF);
  const std::vector<std::string> names = hingeJointNames(h.world().model());
  Fkm fkm(robot, names);
  const Eigen::Matrix3d yaw = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d tilted =
      yaw * Eigen::AngleAxisd(0.05, Eigen::Vector3d(0.6, 0.8, 0.0)).toRotationMatrix();
  const Eigen::Vector3d p(0.1, -0.2, 0.08);
  fkm.setFootAnchors(p, tilted, p + Eigen::Vector3d(0.0, -0.2, 0.0), yaw);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(names.size()));
  const std::array<double, 2> left_only{500.0, 0.0};  // the left foot is the stance foot
  const FkmOutput before = fkm.update(q, q, left_only, BaseOrientationSource::kStanceFoot);
  EXPECT_TRUE(before.W_R_F_stance.isApprox(tilted, 1e-12));
  fkm.levelFoot(0);
  const FkmOutput after = fkm.update(q, q, left_only, BaseOrientationSource::kStanceFoot);
  EXPECT_TRUE(after.W_R_F_stance.isApprox(yaw, 1e-12));  // 0.4 rad heading kept, tilt gone
  // the anchored origin stays: the base is the foot's anchor less R·B_p_F either way
  const Eigen::Vector3d B_p_F_before =
      before.W_T_B.topLeftCorner<3, 3>().transpose() * (p - before.W_T_B.topRightCorner<3, 1>());
  const Eigen::Vector3d B_p_F_after =
      after.W_T_B.topLeftCorner<3, 3>().transpose() * (p - after.W_T_B.topRightCorner<3, 1>());
  EXPECT_TRUE(B_p_F_after.isApprox(B_p_F_before, 1e-12));
  const Eigen::Matrix3d R = after.W_T_B.topLeftCorner<3, 3>();
  const Eigen::Matrix3d B_R_F = R.transpose() * after.W_R_F_stance;
  EXPECT_TRUE(B_R_F.isApprox(before.W_T_B.topLeftCorner<3, 3>().transpose() * tilted, 1e-12));
  // the base orientation follows the levelled foot: it turned by exactly the tilt removed
  const Eigen::AngleAxisd turn(R * before.W_T_B.topLeftCorner<3, 3>().transpose());
  EXPECT_NEAR(turn.angle(), 0.05, 1e-12);
}

// The FKM reuses its base-frame pass when q and q̇ repeat bit for bit (docs/harness.md): the
// output must be what a fresh computation gives, and a changed input must be recomputed.
TEST(Fkm, ReusedPassGivesTheSameOutputAndAChangeRecomputes) {
  Harness h(config());
  const ow::RobotModel robot = ow::loadUrdfFile(OWCOMM_HUMANOID_URDF);
  const std::vector<std::string> names = hingeJointNames(h.world().model());
  Fkm reusing(robot, names), fresh(robot, names);
  const int n = static_cast<int>(names.size());
  Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(n, -0.3, 0.3),
                  dq = Eigen::VectorXd::Constant(n, 0.1);
  const std::array<double, 2> w{300.0, 200.0};
  const FkmOutput first = reusing.update(q, dq, w, BaseOrientationSource::kStanceFoot);
  const FkmOutput second = reusing.update(q, dq, w, BaseOrientationSource::kStanceFoot);
  EXPECT_EQ(reusing.reusedPasses(), 1);
  EXPECT_EQ(first.W_T_M, second.W_T_M);
  EXPECT_EQ(first.W_v_M, second.W_v_M);
  q[3] += 1e-3;
  const FkmOutput changed = reusing.update(q, dq, w, BaseOrientationSource::kStanceFoot);
  EXPECT_EQ(reusing.reusedPasses(), 1);
  const FkmOutput& expected = fresh.update(q, dq, w, BaseOrientationSource::kStanceFoot);
  EXPECT_EQ(changed.W_T_M, expected.W_T_M);
  EXPECT_EQ(changed.W_v_M, expected.W_v_M);
  EXPECT_NE(changed.W_T_M, first.W_T_M);
}

}  // namespace
}  // namespace ow::sim

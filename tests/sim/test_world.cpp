// World, ground truth and pushes: load errors, MuJoCo warnings as errors, push torque at a point
// (cross-checked with MuJoCo's mj_applyFT), CoM velocity/acceleration against finite differences,
// the true DCM's b from the CoM height against MuJoCo's subtree_com / subtree_linvel,
// CoP against the ankle force/torque sensors, support polygon.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "ow/sim/ground_truth.hpp"
#include "ow/sim/harness.hpp"
#include "ow/sim/push.hpp"
#include "ow/sim/world.hpp"

namespace ow::sim {
namespace {

WorldConfig humanoid() {
  return WorldConfig{OWCOMM_HUMANOID_MJCF, 1e-3, "stand", {}};
}

TEST(World, LoadErrorNamesTheFileAndMujocosReason) {
  try {
    World w(WorldConfig{"/nonexistent/robot.xml", 1e-3, "stand", {}});
    FAIL() << "expected WorldLoadError";
  } catch (const WorldLoadError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.xml"), std::string::npos) << e.what();
  }
}

TEST(World, MissingKeyframeIsAnError) {
  WorldConfig c = humanoid();
  c.keyframe = "crouch";
  EXPECT_THROW(World w(c), WorldLoadError);
}

TEST(World, ResetsToStandKeyframeWithConfiguredTimestep) {
  WorldConfig c = humanoid();
  c.timestep = 5e-4;
  World w(c);
  EXPECT_EQ(w.timestep(), 5e-4);
  EXPECT_EQ(w.data()->qpos[2], 0.8963734405000901);  // pelvis height of the keyframe, exactly
  EXPECT_EQ(w.data()->time, 0.0);
}

// rootMomentum must give mj_subtreeVel's root values: 50 random states (fixed seed) with random
// joint and base velocities; 1e-10 relative: both are a few dozen floating-point sums
TEST(GroundTruth, RootMomentumEqualsMjSubtreeVel) {
  World w(humanoid());
  const mjModel* m = w.model();
  mjData* d = w.data();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    for (int i = 7; i < m->nq; ++i) d->qpos[i] = 0.5 * u(rng);
    for (int i = 0; i < m->nv; ++i) d->qvel[i] = 2.0 * u(rng);
    mj_forward(m, d);
    Eigen::Vector3d v, h;
    rootMomentum(m, d, 1, v, h);
    mj_subtreeVel(m, d);
    const Eigen::Map<const Eigen::Vector3d> v_mj(d->subtree_linvel + 3);
    const Eigen::Map<const Eigen::Vector3d> h_mj(d->subtree_angmom + 3);
    ASSERT_LT((v - v_mj).norm(), 1e-10 * (1.0 + v_mj.norm())) << trial;
    ASSERT_LT((h - h_mj).norm(), 1e-10 * (1.0 + h_mj.norm())) << trial;
  }
}

// The true DCM uses the true CoM height: ζ = c + √(c_z / g) ċ with c and ċ from MuJoCo itself
// (subtree_com, mj_subtreeVel's subtree_linvel), the floor plane at z = 0 and g = 9.81 (the
// model's option), over 50 random states whose pelvis height spans 0.55-1.05 m. 1e-12 m: the
// same few products in double precision. A nominal b (0.870 m) would be off by up to
// |√(z/g) − √(0.87/g)|·|ċ| ≈ 1 cm at these speeds (checked, so the test can tell the two apart);
// a CoM below the floor takes the configured b.
TEST(GroundTruth, TrueDcmUsesTheTrueCoMHeightAboveTheFloor) {
  World w(humanoid());
  const mjModel* m = w.model();
  mjData* d = w.data();
  ASSERT_EQ(m->geom_pos[3 * mj_name2id(m, mjOBJ_GEOM, "floor") + 2], 0.0);
  ASSERT_EQ(m->opt.gravity[2], -9.81);
  GroundTruthConfig config;
  config.dcm_time_constant = std::sqrt(0.87 / 9.81);
  const GroundTruthComputer truth(m, config);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0.0, worst_nominal = 0.0;
  GroundTruth g;
  for (int trial = 0; trial < 50; ++trial) {
    d->qpos[2] = 0.8 + 0.25 * u(rng);
    for (int i = 7; i < m->nq; ++i) d->qpos[i] = 0.3 * u(rng);
    for (int i = 0; i < m->nv; ++i) d->qvel[i] = u(rng);
    mj_forward(m, d);
    truth.compute(m, d, 0.0, g);
    mj_subtreeVel(m, d);
    const Eigen::Vector3d c(d->subtree_com + 3);
    const Eigen::Vector3d v(d->subtree_linvel + 3);
    const double b = std::sqrt(c.z() / 9.81);
    EXPECT_NEAR(g.dcm_time_constant, b, 1e-15) << trial;
    worst = std::max(worst, (g.dcm - (c + b * v)).norm());
    worst_nominal = std::max(worst_nominal, (g.dcm - (c + config.dcm_time_constant * v)).norm());
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_GT(worst_nominal, 5e-3);
  // below the floor there is no height to take b from: the configured one
  d->qpos[2] = -2.0;
  mj_forward(m, d);
  truth.compute(m, d, 0.0, g);
  EXPECT_EQ(g.dcm_time_constant, config.dcm_time_constant);
}

TEST(World, HugeForceRaisesBadQaccAsAnError) {
  World w(humanoid());
  const int pelvis = w.bodyId("pelvis");
  w.stepPositionsVelocities();
  // 1e12 N on 10 kg gives |qacc| ≈ 1e11 > mjMAXVAL (1e10): MuJoCo flags mjWARN_BADQACC
  w.data()->xfrc_applied[6 * pelvis + 0] = 1e12;
  try {
    w.stepAccelerationsIntegrate();
    FAIL() << "expected MujocoWarningError";
  } catch (const MujocoWarningError& e) {
    EXPECT_EQ(e.warning(), mjWARN_BADQACC);
    EXPECT_NE(std::string(e.what()).find("mjWARN_BADQACC"), std::string::npos) << e.what();
  }
}

TEST(World, NanControlRaisesAnError) {
  World w(humanoid());
  w.data()->ctrl[0] = std::nan("");
  EXPECT_THROW(
      {
        for (int i = 0; i < 3; ++i) w.step();
      },
      MujocoWarningError);
}

TEST(Push, ForceAtAPointGivesTheSameGeneralizedForceAsMjApplyFT) {
  World w(humanoid());
  const mjModel* m = w.model();
  mjData* d = w.data();
  const Eigen::Vector3d point(0.1, -0.05, 0.2);  // in the pelvis frame, off the body CoM
  const Eigen::Vector3d force(40.0, -25.0, 10.0);
  PushSchedule pushes(m, {Push{"pelvis", point, 0.0, 0.1, force}});
  mj_forward(m, d);
  const Eigen::Vector3d total = pushes.apply(m, d, 0.05);
  EXPECT_EQ(total, force);

  // MuJoCo's own force-at-a-point (Jacobian of the point transposed) against ours (force + torque
  // about xipos through the CoM Jacobian): the same generalized force
  const int b = w.bodyId("pelvis");
  Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(d->xmat + 9 * b);
  const Eigen::Vector3d W_p = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * b) + R * point;
  std::vector<mjtNum> expected(static_cast<std::size_t>(m->nv), 0.0), ours(expected);
  mjtNum f[3] = {force.x(), force.y(), force.z()}, zero[3] = {0, 0, 0};
  mjtNum p[3] = {W_p.x(), W_p.y(), W_p.z()};
  mj_applyFT(m, d, f, zero, p, b, expected.data());
  mj_applyFT(m, d, d->xfrc_applied + 6 * b, d->xfrc_applied + 6 * b + 3, d->xipos + 3 * b, b,
             ours.data());
  for (int i = 0; i < m->nv; ++i) {
    // two evaluations of the same product, N m: rounding only
    EXPECT_NEAR(ours[static_cast<std::size_t>(i)], expected[static_cast<std::size_t>(i)], 1e-10)
        << "dof " << i;
  }
  // and the torque about the body CoM is (p − xipos) × F
  const Eigen::Vector3d torque(d->xfrc_applied + 6 * b + 3);
  const Eigen::Vector3d lever = W_p - Eigen::Map<const Eigen::Vector3d>(d->xipos + 3 * b);
  EXPECT_LT((torque - lever.cross(force)).norm(), 1e-12);
  // outside its window the push is cleared
  EXPECT_EQ(pushes.apply(m, d, 0.2), Eigen::Vector3d::Zero());
  EXPECT_EQ(d->xfrc_applied[6 * b], 0.0);
}

TEST(Push, FromImpulseAndValidation) {
  const Push p = Push::fromImpulse("torso", {12.0, 0, 0}, 1.0, 0.1);
  EXPECT_NEAR(p.force.x(), 120.0, 1e-12);
  EXPECT_NEAR(p.impulse().x(), 12.0, 1e-12);
  World w(humanoid());
  EXPECT_THROW(PushSchedule(w.model(), {Push{"nobody", {}, 0, 0.1, {}}}), std::invalid_argument);
  EXPECT_THROW(Push::fromImpulse("pelvis", {1, 0, 0}, 0.0, 0.0), std::invalid_argument);
}

TEST(ConvexHull, DropsInteriorPointsAndIsCounterClockwise) {
  std::vector<Eigen::Vector2d> pts = {{0, 0},     {1, 0},     {1, 1}, {0, 1},
                                      {0.5, 0.5}, {0.2, 0.7}, {1, 0}, {0.5, 0}};
  SupportPolygon hull;
  convexHull(pts.data(), static_cast<int>(pts.size()), hull);
  ASSERT_EQ(hull.size, 4);
  double area = 0.0;
  for (int i = 0; i < hull.size; ++i) {
    const auto& a = hull.vertices[static_cast<std::size_t>(i)];
    const auto& c = hull.vertices[static_cast<std::size_t>((i + 1) % hull.size)];
    area += 0.5 * (a.x() * c.y() - c.x() * a.y());
  }
  EXPECT_NEAR(area, 1.0, 1e-15);  // positive: counter-clockwise
  EXPECT_NEAR(hull.signedDistance({0.5, 0.5}), 0.5, 1e-15);
  EXPECT_NEAR(hull.signedDistance({1.5, 0.5}), -0.5, 1e-15);
  EXPECT_FALSE(hull.contains({1.01, 0.5}));
}

/// Harness with ideal sensors, standing, stepped to `t_end` with `on_step` called each tick.
template <class F>
void standWithIdealSensors(double t_end, std::vector<Push> pushes, F on_step) {
  HarnessConfig c = defaultHarnessConfig(OWCOMM_HUMANOID_MJCF, OWCOMM_HUMANOID_URDF);
  c.imu = imu_presets::ideal();
  c.encoders = encoder_presets::ideal();
  c.force_torque = ft_presets::ideal();
  c.pushes = std::move(pushes);
  Harness h(c);
  while (h.world().data()->time < t_end - 1e-9) on_step(h, h.step());
}

TEST(GroundTruth, StandingWeightCopInsidePolygonAndEqualToAnkleForceTorqueCop) {
  int checked = 0;
  standWithIdealSensors(1.5, {}, [&](Harness& h, const StepRecord& r) {
    if (r.t < 1.0) return;  // let the contact settle
    const GroundTruth& g = r.truth;
    const mjModel* m = h.world().model();
    const mjData* d = h.world().data();
    // at rest the floor carries the weight: m g within 0.5 % (the robot still sways slightly)
    const double weight = 74.2 * 9.81;
    EXPECT_NEAR(g.ground_force.z(), weight, 0.005 * weight);
    EXPECT_TRUE(g.left_contact && g.right_contact);
    // both soles flat: their 8 corners span 0.22 m × 0.32 m
    ASSERT_GE(g.support_polygon.size, 4);
    EXPECT_TRUE(g.support_polygon.contains(g.cop.head<2>()));
    EXPECT_GT(g.support_polygon.signedDistance(g.cop.head<2>()), 0.05);

    // independent CoP: MuJoCo's ankle force/torque sensors (the wrench the leg exerts on each
    // foot) plus the foot's weight balance the ground reaction, whose moment vanishes at the CoP
    double sum_fz = 0.0, sum_x = 0.0, sum_y = 0.0;
    for (const char* side : {"l", "r"}) {
      const int site = h.world().siteId(std::string(side) + "_ankle_ft");
      const int foot = h.world().bodyId(std::string(side) + "_foot");
      const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(d->site_xmat +
                                                                             9 * site);
      const Eigen::Vector3d s(d->site_xpos + 3 * site);
      const Eigen::Vector3d F_s =
          R * Eigen::Vector3d(d->sensordata +
                              h.world().sensorAddress(std::string(side) + "_ankle_force"));
      const Eigen::Vector3d T_s =
          R * Eigen::Vector3d(d->sensordata +
                              h.world().sensorAddress(std::string(side) + "_ankle_torque"));
      const Eigen::Vector3d W_g(0.0, 0.0, -9.81 * m->body_mass[foot]);
      const Eigen::Vector3d c_f(d->xipos + 3 * foot);
      const Eigen::Vector3d F_g = -F_s - W_g;
      const Eigen::Vector3d M = -T_s - (c_f - s).cross(W_g);  // = (p − s) × F_g
      const double rz = 0.0 - s.z();                          // floor plane z = 0
      const double rx = (rz * F_g.x() - M.y()) / F_g.z();
      const double ry = (M.x() + rz * F_g.y()) / F_g.z();
      sum_fz += F_g.z();
      sum_x += (s.x() + rx) * F_g.z();
      sum_y += (s.y() + ry) * F_g.z();
    }
    // the feet are quasi-static (µm/s); 1 mm covers their inertia and the contact's softness
    EXPECT_NEAR(sum_x / sum_fz, g.cop.x(), 1e-3);
    EXPECT_NEAR(sum_y / sum_fz, g.cop.y(), 1e-3);
    ++checked;
  });
  EXPECT_EQ(checked, 500);
}

TEST(GroundTruth, VelocityAndAccelerationMatchFiniteDifferencesDuringAPush) {
  std::vector<StepRecord> rec;
  standWithIdealSensors(1.3, {Push::fromImpulse("pelvis", {15.0, 5.0, 0.0}, 1.0, 0.1)},
                        [&](Harness&, const StepRecord& r) { rec.push_back(r); });
  double worst_v = 0.0, worst_a = 0.0, peak_a = 0.0;
  for (std::size_t k = 1001; k + 1 < rec.size(); ++k) {
    const double dt = rec[k + 1].t - rec[k].t;
    // position: central difference (smooth); acceleration: forward difference, which is exactly
    // what the semi-implicit Euler step does to qvel (only the Jacobian's change remains)
    const Eigen::Vector3d v_fd = (rec[k + 1].truth.com - rec[k - 1].truth.com) / (2.0 * dt);
    const Eigen::Vector3d a_fd = (rec[k + 1].truth.com_velocity - rec[k].truth.com_velocity) / dt;
    worst_v = std::max(worst_v, (v_fd - rec[k].truth.com_velocity).norm());
    worst_a = std::max(worst_a, (a_fd - rec[k].truth.com_acceleration).norm());
    peak_a = std::max(peak_a, rec[k].truth.com_acceleration.head<2>().norm());
  }
  // the push (158 N on 74.2 kg ≈ 2.1 m/s²) is visible, i.e. cfrc_ext includes xfrc_applied
  EXPECT_GT(peak_a, 1.5);
  // central difference at 1 kHz: where the push starts or ends the acceleration jumps by
  // Δa ≈ 2 m/s², and the difference errs by up to dt·Δa/2 = 1 mm/s (measured 1.1 mm/s)
  EXPECT_LT(worst_v, 2e-3);
  // measured 2e-3 m/s²: 1 % of the push's acceleration
  EXPECT_LT(worst_a, 0.02);
}

}  // namespace
}  // namespace ow::sim

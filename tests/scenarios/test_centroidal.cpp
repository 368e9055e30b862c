// The centroidal DCM jump reference (scenarios/include/ow/scenarios/centroidal.hpp) against its
// closed forms (the LIPM limit, the planar pivot impulse), MuJoCo's angular momentum of the
// humanoid, and a MuJoCo simulation of a pushed rigid body pivoting on two hinges.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <memory>
#include <random>

#include "mujoco_test_util.hpp"
#include "ow/scenarios/centroidal.hpp"
#include "ow/scenarios/lipm.hpp"

namespace {

using ow::centroidal::PivotPush;

using ow::test::DataPtr;
using ow::test::loadXmlString;
using ow::test::ModelPtr;

/// A body of mass m, inertia diag(ixx, iyy, izz) rotated by `yaw` about z, CoM at height z above
/// the pivot at the origin.
PivotPush uprightBody(double mass, const Eigen::Vector3d& principal, double yaw, double height) {
  PivotPush p;
  p.body.mass = mass;
  p.body.com = Eigen::Vector3d(0.0, 0.0, height);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  p.body.inertia = R * principal.asDiagonal() * R.transpose();
  return p;
}

// A point mass pushed at its own height is the LIPM: (C6) must reduce to (L7), in any direction.
TEST(Centroidal, PointMassPushedAtTheCoMIsTheLipm) {
  const double z0 = 0.87, g = 9.81, mass = 75.0;
  const double omega = std::sqrt(g / z0);
  PivotPush p = uprightBody(mass, Eigen::Vector3d::Zero(), 0.0, z0);
  p.gravity = g;
  p.point = p.body.com;
  for (const Eigen::Vector3d& force :
       {Eigen::Vector3d(300.0, 0.0, 0.0), Eigen::Vector3d(0.0, -350.0, 0.0),
        Eigen::Vector3d(120.0, 200.0, 0.0)}) {
    p.force = force;
    for (const double duration : {0.02, 0.1, 0.3}) {
      const Eigen::Vector2d lipm =
          ow::lipm::pushDcmJumpFinite(force.head<2>(), duration, mass, omega);
      const Eigen::Vector2d centroidal = ow::centroidal::pivotDcmJump(p, duration, omega);
      // 1e-12: both are closed forms of the same solution, only rounding differs
      EXPECT_LT((centroidal - lipm).norm(), 1e-12 * lipm.norm()) << force.transpose();
    }
  }
}

// The planar pivot bound of docs/scenarios.md, and its 2-D form with a yawed inertia (a cross
// term I_xy couples the axes): δċ = r_z s_z J / det · (a, b) for I_hh = [[a + ·, b], [b, ·]].
TEST(Centroidal, ImpulseAboutThePivotMatchesTheHandFormula) {
  const double mass = 75.0, rz = 0.87, sz = 0.896, impulse = 30.0;
  for (const double yaw : {0.0, 0.5}) {
    PivotPush p = uprightBody(mass, Eigen::Vector3d(12.86, 11.81, 3.0), yaw, rz);
    p.point = Eigen::Vector3d(0.0, 0.0, sz);
    p.force = Eigen::Vector3d(impulse / 0.1, 0.0, 0.0);
    // by hand: I_hh = I_c,hh + m r_z² 1 (the CoM straight above the pivot)
    const double a = p.body.inertia(0, 0) + mass * rz * rz;
    const double b = p.body.inertia(0, 1);
    const double d = p.body.inertia(1, 1) + mass * rz * rz;
    const double det = a * d - b * b;
    const Eigen::Vector2d expected = rz * sz * impulse / det * Eigen::Vector2d(a, b);
    const Eigen::Vector2d velocity = ow::centroidal::pivotVelocityJump(p, 0.1);
    EXPECT_LT((velocity - expected).norm(), 1e-12 * expected.norm()) << "yaw " << yaw;
    if (yaw == 0.0) {
      // the docs' 0.85 forward: m z h / (I_yy + m z²)
      EXPECT_NEAR(velocity.x() / (impulse / mass), mass * rz * sz / (11.81 + mass * rz * rz),
                  1e-12);
    }
    // a short push: the DCM jump is that velocity over ω (the shift is second order in T)
    const double omega = 3.36, short_push = 1e-6;
    p.force = Eigen::Vector3d(impulse / short_push, 0.0, 0.0);
    const Eigen::Vector2d dcm = ow::centroidal::pivotDcmJump(p, short_push, omega);
    EXPECT_LT((dcm - expected / omega).norm(), 1e-5 * expected.norm() / omega);
  }
}

TEST(Centroidal, NoReferenceWithoutACoMAboveThePivot) {
  PivotPush p = uprightBody(75.0, Eigen::Vector3d(12.0, 11.0, 3.0), 0.0, 0.87);
  p.force = Eigen::Vector3d(100.0, 0.0, 0.0);
  p.pivot.z() = 1.0;  // above the CoM
  EXPECT_FALSE(ow::centroidal::pivotDcmJump(p, 0.1, 3.0).allFinite());
  EXPECT_FALSE(ow::centroidal::pivotVelocityJump(p, 0.1).allFinite());
}

// (C1) against MuJoCo: rotating the whole humanoid rigidly at ω (free joint only), its angular
// momentum about the CoM (mj_subtreeVel) is I_c ω; mass and CoM are subtree_com's.
TEST(Centroidal, HumanoidInertiaGivesMujocoAngularMomentum) {
  char error[1000] = "";
  const ModelPtr m(
      mj_loadXML(OWCOMM_SOURCE_DIR "/models/owcomm_humanoid.xml", nullptr, error, sizeof(error)));
  ASSERT_TRUE(m) << error;
  const DataPtr d(mj_makeData(m.get()));
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    mj_resetData(m.get(), d.get());
    // random joint angles inside their ranges, a random base orientation
    for (int j = 0; j < m->njnt; ++j) {
      if (m->jnt_type[j] != mjJNT_HINGE) continue;
      const double lo = m->jnt_range[2 * j], hi = m->jnt_range[2 * j + 1];
      d->qpos[m->jnt_qposadr[j]] = lo + (hi - lo) * 0.5 * (1.0 + unit(rng));
    }
    const Eigen::Quaterniond q = Eigen::Quaterniond::UnitRandom();
    d->qpos[3] = q.w(), d->qpos[4] = q.x(), d->qpos[5] = q.y(), d->qpos[6] = q.z();
    const Eigen::Vector3d w_local(unit(rng), unit(rng), unit(rng));
    for (int k = 0; k < 3; ++k) d->qvel[3 + k] = w_local[k];  // free joint: body-frame ω
    mj_forward(m.get(), d.get());
    mj_subtreeVel(m.get(), d.get());
    const ow::centroidal::CentroidalInertia c = ow::centroidal::centroidalInertia(m.get(), d.get());
    const Eigen::Vector3d w_world = q.toRotationMatrix() * w_local;
    const Eigen::Map<const Eigen::Vector3d> L(d->subtree_angmom + 3);
    const Eigen::Map<const Eigen::Vector3d> com(d->subtree_com + 3);
    // 1e-9: sums of ~20 bodies' products, against MuJoCo's own recursion
    EXPECT_LT((c.inertia * w_world - L).norm(), 1e-9 * L.norm()) << "trial " << trial;
    EXPECT_LT((c.com - com).norm(), 1e-12);
    EXPECT_NEAR(c.mass, m->body_subtreemass[1], 1e-12);
  }
}

/// A rigid body on two hinges (x, y) at the ground origin, made of two welded parts with
/// different orientations (so (C1) has off-diagonal terms), no contacts.
constexpr const char* kPivotingBody = R"(
<mujoco>
  <option timestep="0.0001" integrator="RK4"/>
  <worldbody>
    <body name="body" pos="0 0 0">
      <joint name="pitch" type="hinge" axis="0 1 0"/>
      <joint name="roll" type="hinge" axis="1 0 0"/>
      <inertial pos="0.01 -0.005 0.8" mass="50" diaginertia="3 2.5 1.5"
                quat="0.9659258 0 0 0.2588190"/>
      <body name="upper" pos="0 0 1.2" quat="0.9238795 0.3826834 0 0">
        <inertial pos="0 0 0" mass="20" diaginertia="1.2 0.6 0.9"/>
      </body>
    </body>
  </worldbody>
</mujoco>)";

/// The horizontal DCM c + ċ/ω of the model's moving bodies after `steps` steps from rest, pushed
/// by `force` at the point `point_local` of body "body" (its frame) for the first `push_steps`.
Eigen::Vector2d simulatedDcm(const mjModel* m, mjData* d, const Eigen::Vector3d& force,
                             const Eigen::Vector3d& point_local, int push_steps, double omega) {
  mj_resetData(m, d);
  const int b = mj_name2id(m, mjOBJ_BODY, "body");
  for (int step = 0; step < push_steps; ++step) {
    mj_step1(m, d);
    const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(d->xmat + 9 * b);
    const Eigen::Vector3d point =
        Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * b) + R * point_local;
    const Eigen::Vector3d lever = point - Eigen::Map<const Eigen::Vector3d>(d->xipos + 3 * b);
    Eigen::Map<Eigen::Vector3d>(d->xfrc_applied + 6 * b) = force;
    Eigen::Map<Eigen::Vector3d>(d->xfrc_applied + 6 * b + 3) = lever.cross(force);
    mj_step2(m, d);
  }
  mj_forward(m, d);
  mj_subtreeVel(m, d);
  const Eigen::Map<const Eigen::Vector3d> com(d->subtree_com + 3 * b);
  const Eigen::Map<const Eigen::Vector3d> velocity(d->subtree_linvel + 3 * b);
  return (com + velocity / omega).head<2>();
}

// (C3)–(C6) against MuJoCo: a 0.1 s push on the pivoting body, the pushed minus the unpushed run
// (its CoM 8 mm off the pivot, so it falls on its own too). Measured agreement 0.5–1.5e-4 (the
// linearization: second order in the tilt); without the toppling term (C3's m g r_z θ) the
// prediction is 1.5 % off, so 1e-3 tells the two apart.
TEST(Centroidal, PivotingBodyMatchesMujoco) {
  const ModelPtr m = loadXmlString(kPivotingBody);
  ASSERT_TRUE(m);
  const DataPtr d(mj_makeData(m.get()));
  const double omega = std::sqrt(9.81 / 0.9), duration = 0.1;
  const int steps = static_cast<int>(std::lround(duration / m->opt.timestep));
  const Eigen::Vector3d point_local(0.05, 0.02, 0.95);
  for (const Eigen::Vector3d& force :
       {Eigen::Vector3d(40.0, 0.0, 0.0), Eigen::Vector3d(0.0, -40.0, 0.0),
        Eigen::Vector3d(25.0, 30.0, 5.0)}) {
    const Eigen::Vector2d pushed = simulatedDcm(m.get(), d.get(), force, point_local, steps, omega);
    const Eigen::Vector2d unpushed =
        simulatedDcm(m.get(), d.get(), Eigen::Vector3d::Zero(), point_local, steps, omega);
    const Eigen::Vector2d simulated = pushed - unpushed;
    // the prediction from the state at the push's start
    mj_resetData(m.get(), d.get());
    mj_forward(m.get(), d.get());
    PivotPush p;
    p.body = ow::centroidal::centroidalInertia(m.get(), d.get());
    p.point = point_local;  // the body frame is W at rest
    p.force = force;
    p.gravity = -m->opt.gravity[2];
    const Eigen::Vector2d predicted = ow::centroidal::pivotDcmJump(p, duration, omega);
    EXPECT_LT((predicted - simulated).norm(), 1e-3 * simulated.norm())
        << "force " << force.transpose() << ": predicted " << predicted.transpose()
        << ", simulated " << simulated.transpose();
  }
}

}  // namespace

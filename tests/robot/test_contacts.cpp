// Foot contacts from an ankle wrench: the CoP's closed form, and flat / rolling / unloaded.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "ow/robot/contacts.hpp"

namespace ow {
namespace {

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

TEST(FootCop, NonFiniteOrUnloadedWrenchGivesNoCop) {
  SoleGeometry sole;
  Wrench range = Wrench::Constant(1e3);
  Wrench w = Wrench::Zero();
  w[3] = 5.0;  // a torque without a normal force: no CoP, not a division by zero
  Eigen::Vector2d cop(7.0, 7.0);
  EXPECT_FALSE(footCop(w, 0.04, 30.0, cop));
  const FootContact none = footContact(w, sole, range, 30.0, 0.01);
  EXPECT_FALSE(none.loaded);
  EXPECT_TRUE(none.F_p_cop.allFinite());
  w << 0.0, 0.0, -300.0, std::nan(""), 0.0, 0.0;
  EXPECT_FALSE(footCop(w, 0.04, 30.0, cop));
  EXPECT_FALSE(footContact(w, sole, range, 30.0, 0.01).loaded);
  w << 0.0, 0.0, std::nan(""), 1.0, 1.0, 0.0;
  EXPECT_FALSE(footContact(w, sole, range, 30.0, 0.01).loaded);
}

}  // namespace
}  // namespace ow

// The estimator's own elementary functions against the standard library and Eigen: roundNearest,
// ow::sinCos,
// the small-angle series of rotationVector / quaternionFromRotationVector, and the H = [I 0]
// path of KalmanFilter against its general path.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>

#include "ow/estimator/fast_math.hpp"
#include "ow/estimator/kalman_filter.hpp"
#include "ow/estimator/orientation_filter.hpp"

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// units in the last place of `want` (the spacing of doubles at |want|, at least that at 2^-1022)
double ulps(double got, double want) {
  const double spacing = std::max(std::abs(std::nextafter(want, 2.0 * want + 1.0) - want),
                                  std::numeric_limits<double>::denorm_min());
  return std::abs(got - want) / spacing;
}

TEST(RoundNearest, EqualsNearbyintIncludingTiesAndLargeValues) {
  // ties go to even, as std::nearbyint's default mode does; beyond 2⁵¹ and for non-finite values
  // it is std::nearbyint itself
  for (double x : {0.5, 1.5, 2.5, -0.5, -1.5, -2.5, 0.49999999999999994, -0.0, 0.0, 1e-300,
                   4503599627370495.5, 0x1.0p51 - 0.5, 0x1.0p51, 0x1.0p52 + 1.0, 1e300, -1e300}) {
    EXPECT_EQ(ow::roundNearest(x), std::nearbyint(x)) << x;
  }
  EXPECT_TRUE(std::isnan(ow::roundNearest(std::numeric_limits<double>::quiet_NaN())));
  EXPECT_EQ(ow::roundNearest(std::numeric_limits<double>::infinity()),
            std::numeric_limits<double>::infinity());
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-1e6, 1e6);
  std::uniform_int_distribution<int> e(-60, 60);
  for (int i = 0; i < 200000; ++i) {
    const double x = std::ldexp(u(rng), e(rng));  // values from 1e-12 to 1e24
    ASSERT_EQ(ow::roundNearest(x), std::nearbyint(x)) << x;
  }
}

TEST(SinCos, WithinThreeUlpOfTheStandardLibrary) {
  // a dense grid over ±4π (joint angles, several turns of a continuous joint) and random angles
  // up to 1e6 rad. Measured: 2.0 ulp at worst (cos at x ≈ ±8.1: the reduced argument's own
  // rounding, ½ ulp, plus the series'); std::sin/cos are themselves within 1 ulp of the truth,
  // so the bound is 3
  double worst_s = 0.0, worst_c = 0.0;
  auto check = [&](double x) {
    double s, c;
    ow::sinCos(x, s, c);
    // near a zero of sin or cos the ulp of the result shrinks while the error of the reduced
    // argument (≈ ulp(x)) does not: compare there in absolute terms against ulp(1)
    const double es =
        std::abs(std::sin(x)) < 1e-3 ? std::abs(s - std::sin(x)) / kEps : ulps(s, std::sin(x));
    const double ec =
        std::abs(std::cos(x)) < 1e-3 ? std::abs(c - std::cos(x)) / kEps : ulps(c, std::cos(x));
    worst_s = std::max(worst_s, es);
    worst_c = std::max(worst_c, ec);
  };
  const double range = 4.0 * M_PI;
  for (int i = -200000; i <= 200000; ++i) check(range * i / 200000.0);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1e6, 1e6);
  for (int i = 0; i < 100000; ++i) check(u(rng));
  for (double x : {0.0, -0.0, 1e-300, -1e-20, M_PI / 4, M_PI / 2, M_PI, -M_PI}) check(x);
  EXPECT_LE(worst_s, 3.0);
  EXPECT_LE(worst_c, 3.0);
  // and tiny angles keep full relative precision (sin x = x, cos x = 1)
  double s, c;
  ow::sinCos(1e-200, s, c);
  EXPECT_EQ(s, 1e-200);
  EXPECT_EQ(c, 1.0);
}

TEST(SinCos, LargeAndNonFiniteAnglesFallBackToTheStandardLibrary) {
  double s, c;
  ow::sinCos(3e9, s, c);
  EXPECT_EQ(s, std::sin(3e9));
  EXPECT_EQ(c, std::cos(3e9));
  ow::sinCos(std::numeric_limits<double>::quiet_NaN(), s, c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
  ow::sinCos(std::numeric_limits<double>::infinity(), s, c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
}

// angles from 1e-9 to 3 rad about random axes, straddling the series' thresholds
TEST(RotationVector, SeriesAndClosedFormAgreeWithEigenAcrossTheThresholds) {
  std::mt19937_64 rng(9);
  std::normal_distribution<double> n(0.0, 1.0);
  double worst_q = 0.0, worst_v = 0.0;
  for (int i = 0; i < 4000; ++i) {
    const double angle = std::pow(10.0, -9.0 + 9.5 * (i / 4000.0));  // 1e-9 … 3.2 rad
    if (angle >= M_PI) continue;
    Eigen::Vector3d axis(n(rng), n(rng), n(rng));
    axis.normalize();
    const Eigen::Vector3d v = angle * axis;
    // reference: Eigen's angle-axis quaternion (sin and cos of the half angle)
    const Eigen::Quaterniond want(Eigen::AngleAxisd(angle, axis));
    const Eigen::Quaterniond got = ow::quaternionFromRotationVector(v);
    worst_q = std::max(worst_q, (got.coeffs() - want.coeffs()).cwiseAbs().maxCoeff());
    // back: the rotation vector of Eigen's quaternion, relative to the angle
    const Eigen::Vector3d back = ow::rotationVector(want);
    worst_v = std::max(worst_v, (back - v).norm() / angle);
  }
  // a few ulp of 1 (the quaternion) and of the angle (the vector): the series' truncation is
  // below 1e-16 relative by construction, the rest is rounding
  EXPECT_LT(worst_q, 4.0 * kEps);
  EXPECT_LT(worst_v, 8.0 * kEps);
}

// The filter with H = [I 0] (its fast path) and the same filter with the states permuted, so that
// H is a general matrix (the general path): the same estimates to rounding, over steps that
// include a gated component and a soft-inflated R.
TEST(KalmanFilter, LeadingStatePathEqualsTheGeneralPath) {
  using Kf = ow::KalmanFilter<3, 1, 2>;
  // permutation: fast-path state (c, ċ, b) is general-path state (b, c, ċ)
  Eigen::Matrix3d Pm;
  Pm << 0, 0, 1,  //
      1, 0, 0,    //
      0, 1, 0;    // x_general = Pm x_fast
  const double dt = 1e-3;
  Kf::StateMatrix F;
  F << 1.0, dt, -0.5 * dt * dt, 0.0, 1.0, -dt, 0.0, 0.0, 1.0;
  const Kf::InputMatrix B(0.5 * dt * dt, dt, 0.0);
  Kf::StateMatrix Q;
  Q << 3e-9, 4e-7, -1e-9, 4e-7, 8e-4, -2e-7, -1e-9, -2e-7, 1e-6;
  Kf::MeasurementMatrix H = Kf::MeasurementMatrix::Zero();
  H(0, 0) = 1.0;
  H(1, 1) = 1.0;
  const Kf::MeasurementMatrix Hg = H * Pm.transpose();
  Kf fast, general;
  Kf::StateMatrix P0;
  P0 << 1e-4, 1e-6, 0.0, 1e-6, 1e-2, 0.0, 0.0, 0.0, 4e-2;
  const Kf::State x0(0.01, -0.2, 0.05);
  fast.reset(x0, P0);
  general.reset(Pm * x0, Pm * P0 * Pm.transpose());
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  Kf::MeasurementCovariance R;
  R << 2e-6, 1e-7, 1e-7, 5e-4;
  for (int k = 0; k < 300; ++k) {
    const Kf::Input u(0.3 * n(rng));
    fast.predict(F, B, u, Q);
    general.predict(Pm * F * Pm.transpose(), Pm * B, u, Pm * Q * Pm.transpose());
    const Kf::Measurement z(0.01 + 1e-3 * n(rng), -0.2 + 2e-2 * n(rng));
    // every 7th tick the velocity is dropped after innovate (a gated group), every 5th R is
    // inflated (the soft gate)
    const Kf::MeasurementCovariance Rk = k % 5 == 0 ? Kf::MeasurementCovariance(9.0 * R) : R;
    ASSERT_EQ(fast.innovate(z, H, Rk, {true, true}), ow::KalmanUpdateResult::kAccepted);
    ASSERT_EQ(general.innovate(z, Hg, Rk, {true, true}), ow::KalmanUpdateResult::kAccepted);
    EXPECT_NEAR(fast.nis(), general.nis(), 1e-12 * (1.0 + general.nis()));
    const Kf::Mask m = k % 7 == 0 ? Kf::Mask{true, false} : Kf::Mask{true, true};
    fast.correct(m);
    general.correct(m);
    const Kf::State xg = Pm.transpose() * general.state();
    const Kf::StateMatrix Pg = Pm.transpose() * general.covariance() * Pm;
    // rounding of a few dozen products of well-conditioned 3×3 matrices
    ASSERT_LT((fast.state() - xg).norm(), 1e-12 * (1.0 + xg.norm())) << k;
    ASSERT_LT((fast.covariance() - Pg).norm(), 1e-12 * Pg.norm()) << k;
    ASSERT_LT((fast.postFitResidual() - general.postFitResidual()).norm(), 1e-12) << k;
    ASSERT_EQ(fast.covariance(), fast.covariance().transpose()) << k;
  }
}

}  // namespace

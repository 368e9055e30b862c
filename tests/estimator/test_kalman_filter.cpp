// ow::KalmanFilter against independent computations: a plain 2x2 implementation, hand-derived
// scalar numbers, the reduced filter for masking, and the DARE solution for the steady state.
#include "ow/estimator/chi_squared.hpp"
#include "ow/estimator/kalman_filter.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <random>

namespace {

using ow::KalmanFilter;
using ow::KalmanUpdateResult;

// ---------------------------------------------------------------------------------------------
// a deliberately plain 2-state / 1-input / 2-measurement Kalman filter: scalars, explicit 2x2
// products, the explicit inverse of S and the textbook (I − KH)P update (equal to the Joseph form
// for the optimal gain). It shares no code with ow::KalmanFilter.
using M2 = std::array<std::array<double, 2>, 2>;
using V2 = std::array<double, 2>;

M2 mul(const M2& a, const M2& b) {
  return {{{a[0][0] * b[0][0] + a[0][1] * b[1][0], a[0][0] * b[0][1] + a[0][1] * b[1][1]},
           {a[1][0] * b[0][0] + a[1][1] * b[1][0], a[1][0] * b[0][1] + a[1][1] * b[1][1]}}};
}
M2 tr(const M2& a) {
  return {{{a[0][0], a[1][0]}, {a[0][1], a[1][1]}}};
}
M2 add(const M2& a, const M2& b) {
  return {{{a[0][0] + b[0][0], a[0][1] + b[0][1]}, {a[1][0] + b[1][0], a[1][1] + b[1][1]}}};
}
V2 mul(const M2& a, const V2& v) {
  return {a[0][0] * v[0] + a[0][1] * v[1], a[1][0] * v[0] + a[1][1] * v[1]};
}
M2 inv(const M2& a) {
  const double det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
  return {{{a[1][1] / det, -a[0][1] / det}, {-a[1][0] / det, a[0][0] / det}}};
}

struct NaiveKf {
  V2 x;
  M2 P;
  // workspace of the last step, for comparison
  V2 x_prior, y, y_post;
  M2 P_prior, S, K;
  double nis = 0.0;

  void step(const M2& F, const V2& B, double u, const M2& Q, const V2& z, const M2& H,
            const M2& R) {
    const V2 Fx = mul(F, x);
    x_prior = {Fx[0] + B[0] * u, Fx[1] + B[1] * u};
    P_prior = add(mul(mul(F, P), tr(F)), Q);
    const V2 Hx = mul(H, x_prior);
    y = {z[0] - Hx[0], z[1] - Hx[1]};
    S = add(mul(mul(H, P_prior), tr(H)), R);
    const M2 S_inv = inv(S);
    K = mul(mul(P_prior, tr(H)), S_inv);
    const V2 Ky = mul(K, y);
    x = {x_prior[0] + Ky[0], x_prior[1] + Ky[1]};
    const M2 KH = mul(K, H);
    const M2 I_KH = {{{1.0 - KH[0][0], -KH[0][1]}, {-KH[1][0], 1.0 - KH[1][1]}}};
    P = mul(I_KH, P_prior);
    const V2 Hx_post = mul(H, x);
    y_post = {z[0] - Hx_post[0], z[1] - Hx_post[1]};
    const V2 Siy = mul(S_inv, y);
    nis = y[0] * Siy[0] + y[1] * Siy[1];
  }
};

Eigen::Matrix2d toEigen(const M2& a) {
  Eigen::Matrix2d m;
  m << a[0][0], a[0][1], a[1][0], a[1][1];
  return m;
}
Eigen::Vector2d toEigen(const V2& v) {
  return {v[0], v[1]};
}

template <typename A, typename B>
double relErr(const Eigen::MatrixBase<A>& got, const Eigen::MatrixBase<B>& want) {
  return (got - want).norm() / want.norm();
}

TEST(KalmanFilter, MatchesPlainTwoStateImplementationOverSeveralSteps) {
  // constant-velocity model (state [position m, velocity m/s], input acceleration m/s²),
  // measuring position and velocity with correlated noise
  const double dt = 0.1;
  const M2 F = {{{1.0, dt}, {0.0, 1.0}}};
  const V2 B = {0.5 * dt * dt, dt};
  const double q = 0.8;  // white acceleration PSD, (m/s²)²/Hz
  const M2 Q = {{{q * dt * dt * dt / 3.0, q * dt * dt / 2.0}, {q * dt * dt / 2.0, q * dt}}};
  const M2 H = {{{1.0, 0.0}, {0.0, 1.0}}};
  const M2 R = {{{0.04, 0.006}, {0.006, 0.09}}};

  NaiveKf naive;
  naive.x = {0.3, -0.2};
  naive.P = {{{0.5, 0.1}, {0.1, 0.7}}};
  KalmanFilter<2, 1, 2> kf;
  kf.reset(toEigen(naive.x), toEigen(naive.P));

  // the two implementations differ only in rounding (LDLT solve vs explicit inverse, Joseph vs
  // (I−KH)P); cond(S) < 10 here, so they agree to ~1e-15; 1e-12 leaves margin, while any wrong
  // term would show at O(1e-2) or more
  const double tol = 1e-12;
  for (int k = 0; k < 8; ++k) {
    const double u = std::sin(0.7 * k);
    const V2 z = {0.3 + 0.1 * k + 0.05 * std::cos(1.3 * k), 0.4 - 0.2 * std::sin(0.9 * k)};
    naive.step(F, B, u, Q, z, H, R);

    kf.predict(toEigen(F), Eigen::Vector2d(B[0], B[1]), Eigen::Matrix<double, 1, 1>(u), toEigen(Q));
    EXPECT_LT(relErr(kf.state(), toEigen(naive.x_prior)), tol) << "x̂ₖ|ₖ₋₁ at step " << k;
    EXPECT_LT(relErr(kf.covariance(), toEigen(naive.P_prior)), tol) << "Pₖ|ₖ₋₁ at step " << k;

    ASSERT_EQ(kf.update(toEigen(z), toEigen(H), toEigen(R)), KalmanUpdateResult::kAccepted);
    EXPECT_LT(relErr(kf.innovation(), toEigen(naive.y)), tol) << "ỹ at step " << k;
    EXPECT_LT(relErr(kf.innovationCovariance(), toEigen(naive.S)), tol) << "S at step " << k;
    EXPECT_LT(relErr(kf.gain(), toEigen(naive.K)), tol) << "K at step " << k;
    EXPECT_LT(relErr(kf.state(), toEigen(naive.x)), tol) << "x̂ₖ|ₖ at step " << k;
    EXPECT_LT(relErr(kf.covariance(), toEigen(naive.P)), tol) << "Pₖ|ₖ at step " << k;
    EXPECT_LT(relErr(kf.postFitResidual(), toEigen(naive.y_post)), tol) << "post-fit at " << k;
    EXPECT_NEAR(kf.nis(), naive.nis, tol * naive.nis) << "NIS at step " << k;
    EXPECT_EQ(kf.dof(), 2);
  }
}

TEST(KalmanFilter, ScalarStepsMatchHandDerivedNumbers) {
  // Scalar filter, two steps, numbers chosen dyadic so every intermediate is exact in binary:
  // step 1: x₀ = 0, P₀ = 1, F = 1, B = 1, u = 0.5, Q = 1, H = 1, R = 2, z = 2.5
  //   x̂⁻ = 1·0 + 1·0.5 = 0.5            P⁻ = 1·1·1 + 1 = 2
  //   ỹ = 2.5 − 0.5 = 2                   S = 1·2·1 + 2 = 4
  //   K = 2·1/4 = 0.5                     x̂⁺ = 0.5 + 0.5·2 = 1.5
  //   P⁺ = (1−0.5)²·2 + 0.5²·2 = 1        (= (1−KH)P⁻ = 0.5·2, optimal gain)
  //   post-fit z − H x̂⁺ = 2.5 − 1.5 = 1   NIS = ỹ²/S = 4/4 = 1
  // step 2: F = 2, B = 1, u = −1, Q = 0.5, H = 3, R = 13.5, z = 10
  //   x̂⁻ = 2·1.5 − 1 = 2                  P⁻ = 2·1·2 + 0.5 = 4.5
  //   ỹ = 10 − 3·2 = 4                    S = 3·4.5·3 + 13.5 = 54
  //   K = 4.5·3/54 = 0.25                 x̂⁺ = 2 + 0.25·4 = 3
  //   P⁺ = (1−0.75)²·4.5 + 0.25²·13.5 = 0.28125 + 0.84375 = 1.125   (= 0.25·4.5)
  //   post-fit = 10 − 3·3 = 1             NIS = 16/54 = 8/27
  using Kf = KalmanFilter<1, 1, 1>;
  using M1 = Eigen::Matrix<double, 1, 1>;
  Kf kf;
  kf.reset(M1(0.0), M1(1.0));

  kf.predict(M1(1.0), M1(1.0), M1(0.5), M1(1.0));
  EXPECT_DOUBLE_EQ(kf.state()(0), 0.5);
  EXPECT_DOUBLE_EQ(kf.covariance()(0), 2.0);
  ASSERT_EQ(kf.update(M1(2.5), M1(1.0), M1(2.0)), KalmanUpdateResult::kAccepted);
  EXPECT_DOUBLE_EQ(kf.innovation()(0), 2.0);
  EXPECT_DOUBLE_EQ(kf.innovationCovariance()(0), 4.0);
  EXPECT_DOUBLE_EQ(kf.gain()(0), 0.5);
  EXPECT_DOUBLE_EQ(kf.state()(0), 1.5);
  EXPECT_DOUBLE_EQ(kf.covariance()(0), 1.0);
  EXPECT_DOUBLE_EQ(kf.postFitResidual()(0), 1.0);
  EXPECT_DOUBLE_EQ(kf.nis(), 1.0);

  kf.predict(M1(2.0), M1(1.0), M1(-1.0), M1(0.5));
  EXPECT_DOUBLE_EQ(kf.state()(0), 2.0);
  EXPECT_DOUBLE_EQ(kf.covariance()(0), 4.5);
  ASSERT_EQ(kf.update(M1(10.0), M1(3.0), M1(13.5)), KalmanUpdateResult::kAccepted);
  EXPECT_DOUBLE_EQ(kf.innovation()(0), 4.0);
  EXPECT_DOUBLE_EQ(kf.innovationCovariance()(0), 54.0);
  EXPECT_DOUBLE_EQ(kf.gain()(0), 0.25);
  EXPECT_DOUBLE_EQ(kf.state()(0), 3.0);
  EXPECT_DOUBLE_EQ(kf.covariance()(0), 1.125);
  EXPECT_DOUBLE_EQ(kf.postFitResidual()(0), 1.0);
  EXPECT_DOUBLE_EQ(kf.nis(), 8.0 / 27.0);
}

// a 3-state / 1-input / 3-measurement test system with correlated R
struct System3 {
  Eigen::Matrix3d F, Q, H, R;
  Eigen::Vector3d B;
  System3() {
    F << 1.0, 0.1, 0.005, 0.0, 0.98, 0.1, 0.02, 0.0, 0.9;
    B << 0.005, 0.1, 0.3;
    Q << 0.02, 0.003, 0.001, 0.003, 0.05, 0.004, 0.001, 0.004, 0.08;
    H << 1.0, 0.0, 0.2, 0.0, 1.0, 0.0, 0.3, -0.5, 1.0;
    R << 0.09, 0.01, -0.02, 0.01, 0.04, 0.005, -0.02, 0.005, 0.16;
  }
};

TEST(KalmanFilter, CovarianceStaysExactlySymmetricAndPositiveDefinite) {
  const System3 s;
  KalmanFilter<3, 1, 3> kf;
  Eigen::Matrix3d P0;
  P0 << 4.0, 0.3, -0.2, 0.3, 2.0, 0.1, -0.2, 0.1, 9.0;
  kf.reset(Eigen::Vector3d(1.0, -2.0, 0.5), P0);
  for (int k = 0; k < 2000; ++k) {
    kf.predict(s.F, s.B, Eigen::Matrix<double, 1, 1>(std::cos(0.01 * k)), s.Q);
    const Eigen::Vector3d z(std::sin(0.03 * k), 0.1 * std::cos(0.05 * k), 0.2);
    ASSERT_EQ(kf.update(z, s.H, s.R), KalmanUpdateResult::kAccepted);
  }
  const Eigen::Matrix3d& P = kf.covariance();
  // exactly symmetric: the filter symmetrizes after every predict and correct
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) EXPECT_EQ(P(i, j), P(j, i)) << i << "," << j;
  }
  Eigen::LLT<Eigen::Matrix3d> llt(P);
  EXPECT_EQ(llt.info(), Eigen::Success);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(P);
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
}

// the rows {0, 2} of the 3-measurement system, as a 2-measurement filter
struct Reduced {
  Eigen::Vector2d z;
  Eigen::Matrix<double, 2, 3> H;
  Eigen::Matrix2d R;
};
Reduced dropRow1(const Eigen::Vector3d& z, const Eigen::Matrix3d& H, const Eigen::Matrix3d& R) {
  Reduced r;
  r.z << z(0), z(2);
  r.H.row(0) = H.row(0);
  r.H.row(1) = H.row(2);
  r.R << R(0, 0), R(0, 2), R(2, 0), R(2, 2);
  return r;
}

TEST(KalmanFilter, MaskedUpdateEqualsUpdateOfReducedMeasurement) {
  const System3 s;
  Eigen::Matrix3d P0;
  P0 << 1.0, 0.2, 0.1, 0.2, 2.0, -0.3, 0.1, -0.3, 1.5;
  const Eigen::Vector3d x0(0.1, 0.2, -0.3);
  const Eigen::Matrix<double, 1, 1> u(0.7);
  // a NaN in the masked component must not leak into anything
  const Eigen::Vector3d z(0.5, std::numeric_limits<double>::quiet_NaN(), -0.4);
  const Reduced red = dropRow1(Eigen::Vector3d(z(0), 0.0, z(2)), s.H, s.R);
  const KalmanFilter<3, 1, 3>::Mask mask = {true, false, true};
  // different elimination orders of the same 2x2 problem: agreement to ~1e-15; 1e-12 margin
  const double tol = 1e-12;

  KalmanFilter<3, 1, 2> reduced;
  reduced.reset(x0, P0);
  reduced.predict(s.F, s.B, u, s.Q);
  ASSERT_EQ(reduced.update(red.z, red.H, red.R), KalmanUpdateResult::kAccepted);

  // masked in innovate (through update with gates disabled)
  {
    KalmanFilter<3, 1, 3> kf;
    kf.reset(x0, P0);
    kf.predict(s.F, s.B, u, s.Q);
    std::array<double, 4> no_gate;
    no_gate.fill(std::numeric_limits<double>::infinity());
    ASSERT_EQ(kf.update(z, s.H, s.R, mask, no_gate), KalmanUpdateResult::kAccepted);
    EXPECT_EQ(kf.dof(), 2);
    EXPECT_LT(relErr(kf.state(), reduced.state()), tol);
    EXPECT_LT(relErr(kf.covariance(), reduced.covariance()), tol);
    EXPECT_NEAR(kf.nis(), reduced.nis(), tol * reduced.nis());
    EXPECT_EQ(kf.innovation()(1), 0.0);
    EXPECT_NEAR(kf.innovation()(0), reduced.innovation()(0), tol);
    EXPECT_NEAR(kf.innovation()(2), reduced.innovation()(1), tol);
    EXPECT_EQ(kf.postFitResidual()(1), 0.0);
    EXPECT_NEAR(kf.postFitResidual()(0), reduced.postFitResidual()(0), tol);
    EXPECT_NEAR(kf.postFitResidual()(2), reduced.postFitResidual()(1), tol);
    EXPECT_LT(relErr(kf.gain().col(0), reduced.gain().col(0)), tol);
    EXPECT_LT(relErr(kf.gain().col(2), reduced.gain().col(1)), tol);
    EXPECT_EQ(kf.gain().col(1).norm(), 0.0);
  }
  // masked only in correct (a group dropped after innovate, as a per-group gate does)
  {
    KalmanFilter<3, 1, 3> kf;
    kf.reset(x0, P0);
    kf.predict(s.F, s.B, u, s.Q);
    const Eigen::Vector3d z_finite(z(0), 123.0, z(2));
    KalmanFilter<3, 1, 3>::Mask all;
    all.fill(true);
    ASSERT_EQ(kf.innovate(z_finite, s.H, s.R, all), KalmanUpdateResult::kAccepted);
    kf.correct(mask);
    EXPECT_LT(relErr(kf.state(), reduced.state()), tol);
    EXPECT_LT(relErr(kf.covariance(), reduced.covariance()), tol);
    EXPECT_LT(relErr(kf.gain().col(2), reduced.gain().col(1)), tol);
    // a component left out of the correction has no post-fit residual, like an innovate-masked one
    EXPECT_EQ(kf.postFitResidual()(1), 0.0);
    EXPECT_NEAR(kf.postFitResidual()(0), reduced.postFitResidual()(0), tol);
    EXPECT_NEAR(kf.postFitResidual()(2), reduced.postFitResidual()(1), tol);
  }
}

TEST(KalmanFilter, BlockNisUsesTheMatchingBlockOfS) {
  const System3 s;
  KalmanFilter<3, 1, 3> kf;
  kf.reset(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
  KalmanFilter<3, 1, 3>::Mask all;
  all.fill(true);
  ASSERT_EQ(kf.innovate(Eigen::Vector3d(1.0, -2.0, 0.5), s.H, s.R, all),
            KalmanUpdateResult::kAccepted);
  const Eigen::Vector3d y = kf.innovation();
  const Eigen::Matrix3d S = kf.innovationCovariance();
  // explicit 2x2 inverse of the trailing block
  const double det = S(1, 1) * S(2, 2) - S(1, 2) * S(2, 1);
  const double nis12 =
      (y(1) * y(1) * S(2, 2) - 2.0 * y(1) * y(2) * S(1, 2) + y(2) * y(2) * S(1, 1)) / det;
  // rounding only: 1e-12 relative
  EXPECT_NEAR(kf.blockNis<2>(1), nis12, 1e-12 * nis12);
  EXPECT_NEAR(kf.blockNis<1>(0), y(0) * y(0) / S(0, 0), 1e-12 * y(0) * y(0) / S(0, 0));
  EXPECT_NEAR(kf.blockNis<3>(0), kf.nis(), 1e-12 * kf.nis());
}

TEST(KalmanFilter, GatedUpdateLeavesStateAndCovarianceUnchanged) {
  const System3 s;
  KalmanFilter<3, 1, 3> kf;
  kf.reset(Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Matrix3d::Identity() * 0.01);
  std::array<double, 4> gate;
  gate[0] = std::numeric_limits<double>::infinity();
  for (int dof = 1; dof <= 3; ++dof) gate[dof] = ow::chiSquaredQuantile(0.999, dof);
  KalmanFilter<3, 1, 3>::Mask all;
  all.fill(true);

  // an outlier far beyond the 99.9 % gate (S ≈ R, innovation ~ 30 σ)
  const Eigen::Vector3d x_before = kf.state();
  const Eigen::Matrix3d P_before = kf.covariance();
  EXPECT_EQ(kf.update(Eigen::Vector3d(10.0, 0.2, 0.4), s.H, s.R, all, gate),
            KalmanUpdateResult::kGated);
  EXPECT_GT(kf.nis(), gate[3]);
  EXPECT_EQ(kf.dof(), 3);
  EXPECT_EQ(kf.state(), x_before);
  EXPECT_EQ(kf.covariance(), P_before);

  // a non-finite innovation in an unmasked component is never accepted
  const Eigen::Vector3d z_nan(0.1, std::numeric_limits<double>::quiet_NaN(), 0.4);
  EXPECT_NE(kf.update(z_nan, s.H, s.R, all, gate), KalmanUpdateResult::kAccepted);
  EXPECT_EQ(kf.state(), x_before);
  EXPECT_EQ(kf.covariance(), P_before);

  // the threshold is picked by the number of unmasked components: masking the outlier leaves
  // dof = 2, whose gate is +inf here, while the dof = 3 gate is 0
  std::array<double, 4> by_dof = {0.0, 0.0, std::numeric_limits<double>::infinity(), 0.0};
  const KalmanFilter<3, 1, 3>::Mask mask = {false, true, true};
  EXPECT_EQ(kf.update(Eigen::Vector3d(10.0, 0.2, 0.4), s.H, s.R, mask, by_dof),
            KalmanUpdateResult::kAccepted);
  EXPECT_EQ(kf.dof(), 2);
  EXPECT_NE(kf.state(), x_before);
  const Eigen::Vector3d x_accepted = kf.state();
  by_dof = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), 0.0,
            std::numeric_limits<double>::infinity()};
  EXPECT_EQ(kf.update(Eigen::Vector3d(10.0, 0.2, 0.4), s.H, s.R, mask, by_dof),
            KalmanUpdateResult::kGated);
  EXPECT_EQ(kf.state(), x_accepted);
}

TEST(KalmanFilter, SingularOrEmptyUpdateLeavesStateAndCovarianceUnchanged) {
  const System3 s;
  KalmanFilter<3, 1, 3> kf;
  kf.reset(Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Matrix3d::Identity());
  const Eigen::Vector3d x_before = kf.state();
  const Eigen::Matrix3d P_before = kf.covariance();
  const Eigen::Vector3d z(1.0, 2.0, 3.0);

  // S = 0: nothing is measured and the noise is zero
  EXPECT_EQ(kf.update(z, Eigen::Matrix3d::Zero(), Eigen::Matrix3d::Zero()),
            KalmanUpdateResult::kSingular);
  EXPECT_EQ(kf.state(), x_before);
  EXPECT_EQ(kf.covariance(), P_before);

  // S indefinite: a negative noise variance larger than H P Hᵀ
  Eigen::Matrix3d R_bad = s.R;
  R_bad(1, 1) = -10.0;
  EXPECT_EQ(kf.update(z, s.H, R_bad), KalmanUpdateResult::kSingular);
  EXPECT_EQ(kf.state(), x_before);
  EXPECT_EQ(kf.covariance(), P_before);

  // NaN noise
  Eigen::Matrix3d R_nan = s.R;
  R_nan(2, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(kf.update(z, s.H, R_nan), KalmanUpdateResult::kSingular);
  EXPECT_EQ(kf.state(), x_before);
  EXPECT_EQ(kf.covariance(), P_before);

  // everything masked
  const KalmanFilter<3, 1, 3>::Mask none = {false, false, false};
  std::array<double, 4> gate;
  gate.fill(std::numeric_limits<double>::infinity());
  EXPECT_EQ(kf.update(z, s.H, s.R, none, gate), KalmanUpdateResult::kEmpty);
  EXPECT_EQ(kf.state(), x_before);
  EXPECT_EQ(kf.covariance(), P_before);
}

// ---------------------------------------------------------------------------------------------
// steady state against the discrete algebraic Riccati equation (DARE) of the a-priori covariance
//   P = F P Fᵀ − F P Hᵀ (H P Hᵀ + R)⁻¹ H P Fᵀ + Q,
// solved without iterating: it is the control DARE with A = Fᵀ, B = Hᵀ, whose stabilizing
// solution spans the stable invariant subspace of the symplectic matrix (Laub 1979)
//   Z = [A + G A⁻ᵀ Q, −G A⁻ᵀ; −A⁻ᵀ Q, A⁻ᵀ],  G = B R⁻¹ Bᵀ:   X = U₂ U₁⁻¹ for [U₁; U₂] the
// eigenvectors of the n eigenvalues inside the unit circle.
template <int N, int M>
Eigen::Matrix<double, N, N> solveDareByEigenvectors(const Eigen::Matrix<double, N, N>& F,
                                                    const Eigen::Matrix<double, M, N>& H,
                                                    const Eigen::Matrix<double, N, N>& Q,
                                                    const Eigen::Matrix<double, M, M>& R) {
  using MatN = Eigen::Matrix<double, N, N>;
  const MatN A = F.transpose();
  const Eigen::Matrix<double, N, M> Bm = H.transpose();
  const MatN G = Bm * R.inverse() * Bm.transpose();
  const MatN A_invT = A.inverse().transpose();
  Eigen::MatrixXd Z(2 * N, 2 * N);
  Z.topLeftCorner(N, N) = A + G * A_invT * Q;
  Z.topRightCorner(N, N) = -G * A_invT;
  Z.bottomLeftCorner(N, N) = -A_invT * Q;
  Z.bottomRightCorner(N, N) = A_invT;
  Eigen::EigenSolver<Eigen::MatrixXd> es(Z);
  EXPECT_EQ(es.info(), Eigen::Success);
  Eigen::MatrixXcd U(2 * N, N);
  int n = 0;
  for (int i = 0; i < 2 * N; ++i) {
    if (std::abs(es.eigenvalues()(i)) < 1.0) {
      EXPECT_LT(n, N) << "more than N stable eigenvalues";
      if (n < N) U.col(n++) = es.eigenvectors().col(i);
    }
  }
  EXPECT_EQ(n, N) << "expected N eigenvalues inside the unit circle";
  const Eigen::MatrixXcd U1 = U.topRows(N);
  const Eigen::MatrixXcd U2 = U.bottomRows(N);
  const Eigen::MatrixXcd X = U2 * U1.inverse();
  EXPECT_LT(X.imag().norm(), 1e-10 * X.real().norm());
  return X.real();
}

template <int N, int M>
void expectSteadyStateMatchesDare(const Eigen::Matrix<double, N, N>& F,
                                  const Eigen::Matrix<double, M, N>& H,
                                  const Eigen::Matrix<double, N, N>& Q,
                                  const Eigen::Matrix<double, M, M>& R) {
  using MatN = Eigen::Matrix<double, N, N>;
  const MatN X = solveDareByEigenvectors<N, M>(F, H, Q, R);
  // the solution solves the DARE (so the symplectic construction above is right)
  const Eigen::Matrix<double, M, M> Sx = H * X * H.transpose() + R;
  const MatN residual =
      F * X * F.transpose() - F * X * H.transpose() * Sx.inverse() * H * X * F.transpose() + Q - X;
  ASSERT_LT(residual.norm(), 1e-12 * X.norm());

  // the contraction rate of the Riccati iteration is ρ², ρ the spectral radius of the closed loop
  // F (I − K H); run long enough for ρ^(2k) < 1e-16, so what is left is rounding
  const Eigen::Matrix<double, N, M> K_ss = X * H.transpose() * Sx.inverse();
  const MatN closed_loop = F * (MatN::Identity() - K_ss * H);
  const double rho = Eigen::MatrixXd(closed_loop).eigenvalues().cwiseAbs().maxCoeff();
  ASSERT_LT(rho, 1.0);
  const int steps = static_cast<int>(std::ceil(std::log(1e-16) / (2.0 * std::log(rho)))) + 10;
  ASSERT_LT(steps, 100000);

  KalmanFilter<N, 1, M> kf;
  kf.reset(Eigen::Matrix<double, N, 1>::Zero(), 10.0 * MatN::Identity());
  const Eigen::Matrix<double, N, 1> B = Eigen::Matrix<double, N, 1>::Zero();
  const Eigen::Matrix<double, M, 1> z = Eigen::Matrix<double, M, 1>::Ones();
  for (int k = 0; k < steps; ++k) {
    kf.predict(F, B, Eigen::Matrix<double, 1, 1>::Zero(), Q);
    ASSERT_EQ(kf.update(z, H, R), KalmanUpdateResult::kAccepted);
  }
  kf.predict(F, B, Eigen::Matrix<double, 1, 1>::Zero(), Q);
  // a-priori P after convergence vs the DARE: the gap after `steps` is below 1e-16 relative, the
  // eigenvector solution carries ~cond(U₁)·eps ≈ 1e-14 and the filter's rounding stays at
  // ~eps/(1 − ρ²); 1e-9 is well above all three and far below any modelling error (O(1))
  EXPECT_LT(relErr(kf.covariance(), X), 1e-9) << "filter P⁻:\n"
                                              << kf.covariance() << "\nDARE:\n"
                                              << X;
  ASSERT_EQ(kf.update(z, H, R), KalmanUpdateResult::kAccepted);
  EXPECT_LT(relErr(kf.gain(), K_ss), 1e-9);
}

TEST(KalmanFilter, SteadyStateCovarianceSolvesDareConstantVelocity) {
  // position measured, white acceleration PSD q
  const double dt = 0.1;
  const double q = 0.5;
  Eigen::Matrix2d F;
  F << 1.0, dt, 0.0, 1.0;
  Eigen::Matrix2d Q;
  Q << q * dt * dt * dt / 3.0, q * dt * dt / 2.0, q * dt * dt / 2.0, q * dt;
  const Eigen::Matrix<double, 1, 2> H(1.0, 0.0);
  const Eigen::Matrix<double, 1, 1> R(0.04);
  expectSteadyStateMatchesDare<2, 1>(F, H, Q, R);
}

TEST(KalmanFilter, SteadyStateCovarianceSolvesDareThreeStates) {
  // position-velocity-acceleration with a decaying acceleration, measuring position and
  // acceleration with correlated noise
  const double dt = 0.05;
  Eigen::Matrix3d F;
  F << 1.0, dt, 0.5 * dt * dt, 0.0, 1.0, dt, 0.0, 0.0, 0.95;
  Eigen::Matrix3d L;
  L << 0.02, 0.0, 0.0, 0.01, 0.05, 0.0, 0.0, 0.03, 0.2;
  const Eigen::Matrix3d Q = L * L.transpose() + 1e-6 * Eigen::Matrix3d::Identity();
  Eigen::Matrix<double, 2, 3> H;
  H << 1.0, 0.0, 0.0, 0.0, 0.0, 1.0;
  Eigen::Matrix2d R;
  R << 0.01, 0.002, 0.002, 0.25;
  expectSteadyStateMatchesDare<3, 2>(F, H, Q, R);
}

}  // namespace

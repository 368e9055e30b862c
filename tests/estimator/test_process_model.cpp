// discretizeComProcess against matrix exponentials of the continuous model (Van Loan 1978).
#include "ow/estimator/com_process_model.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>
#include <random>
#include <utility>

namespace {

using Mat9 = Eigen::Matrix<double, 9, 9>;

// the continuous model of the header, written out again here: x = [c, ċ, b_a],
//   ċ = v,  v̇ = a_in − W_R_I b_a + w_a,  ḃ_a = w_b,   E[w_a w_aᵀ] = q_a I δ,  E[w_b w_bᵀ] = q_b I δ
struct Continuous {
  Mat9 A = Mat9::Zero();
  Eigen::Matrix<double, 9, 3> Bc = Eigen::Matrix<double, 9, 3>::Zero();
  Mat9 GQcGt = Mat9::Zero();  // G Qc Gᵀ
  Continuous(const Eigen::Matrix3d& W_R_I, double q_a, double q_b) {
    A.block<3, 3>(0, 3) = Eigen::Matrix3d::Identity();
    A.block<3, 3>(3, 6) = -W_R_I;
    Bc.block<3, 3>(3, 0) = Eigen::Matrix3d::Identity();
    GQcGt.block<3, 3>(3, 3) = q_a * Eigen::Matrix3d::Identity();
    GQcGt.block<3, 3>(6, 6) = q_b * Eigen::Matrix3d::Identity();
  }
};

// the matrix exponential of a dynamic-size copy: one instantiation of Eigen's Padé code serves
// every size below (five fixed sizes had taken most of this file's compile time)
Eigen::MatrixXd expm(const Eigen::MatrixXd& a) { return a.exp(); }

struct Discrete {
  Mat9 F, Q;
  Eigen::Matrix<double, 9, 3> B;
};

// F = expm(AΔt); B = top-right block of expm([A, Bc; 0, 0]Δt); Van Loan: with
// C = expm([−A, G Qc Gᵀ; 0, Aᵀ]Δt), F = C₂₂ᵀ and Q = C₂₂ᵀ C₁₂
Discrete byMatrixExponential(const Continuous& c, double dt) {
  Discrete d;
  const Mat9 Adt = c.A * dt;
  d.F = expm(Adt);
  Eigen::Matrix<double, 12, 12> aug = Eigen::Matrix<double, 12, 12>::Zero();
  aug.topLeftCorner<9, 9>() = c.A * dt;
  aug.topRightCorner<9, 3>() = c.Bc * dt;
  const Eigen::Matrix<double, 12, 12> aug_exp = expm(aug);
  d.B = aug_exp.topRightCorner<9, 3>();
  Eigen::Matrix<double, 18, 18> vl = Eigen::Matrix<double, 18, 18>::Zero();
  vl.topLeftCorner<9, 9>() = -c.A * dt;
  vl.topRightCorner<9, 9>() = c.GQcGt * dt;
  vl.bottomRightCorner<9, 9>() = c.A.transpose() * dt;
  const Eigen::Matrix<double, 18, 18> C = expm(vl);
  const Mat9 F_vl = C.bottomRightCorner<9, 9>().transpose();
  d.Q = F_vl * C.topRightCorner<9, 9>();
  // Van Loan's F must be the same F
  EXPECT_LT((F_vl - d.F).norm(), 1e-14);
  return d;
}

// worst error over the 3x3 blocks (i, j), each relative to its own scale: ‖ref_ij‖ where that
// block is nonzero, else √(‖ref_ii‖‖ref_jj‖) (the Cauchy–Schwarz scale of a covariance block),
// else 1. The entries of Q span dt … dt⁵, so one norm over the whole matrix would hide the
// small blocks.
template <int C>
double blockRelativeError(const Eigen::Matrix<double, 9, C>& got,
                          const Eigen::Matrix<double, 9, C>& ref) {
  double worst = 0.0;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < C / 3; ++j) {
      double scale = ref.template block<3, 3>(3 * i, 3 * j).norm();
      if (scale == 0.0 && C == 9) {
        scale = std::sqrt(ref.template block<3, 3>(3 * i, 3 * i).norm() *
                          ref.template block<3, 3>(3 * j, 3 * j).norm());
      }
      if (scale == 0.0) scale = 1.0;
      const double err =
          (got.template block<3, 3>(3 * i, 3 * j) - ref.template block<3, 3>(3 * i, 3 * j)).norm() /
          scale;
      worst = std::max(worst, err);
    }
  }
  return worst;
}

Eigen::Matrix3d randomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  q.normalize();
  return q.toRotationMatrix();
}

// Why 1e-10: the closed form is exact, and so is Padé for this A in exact arithmetic (A, the
// augmented and the Van Loan matrices are nilpotent of index ≤ 6, and the [m/m] Padé approximant
// that Eigen uses, m ≥ 3, matches exp through order 2m ≥ 6). What is left is rounding, about
// 1e-15 of each block's scale; 1e-10 leaves five orders of margin while a wrong coefficient
// (dt⁴/6 for dt⁴/8, say) or a wrong sign or transpose of W_R_I shows at O(0.1–1).
constexpr double kTol = 1e-10;

void expectMatchesExpm(double dt, const Eigen::Matrix3d& W_R_I, double q_a, double q_b) {
  const Continuous c(W_R_I, q_a, q_b);
  const Discrete ref = byMatrixExponential(c, dt);
  ow::ComProcessMatrices m;
  ow::discretizeComProcess(dt, W_R_I, q_a, q_b, m);
  EXPECT_LT(blockRelativeError<9>(m.F, ref.F), kTol) << "F, dt = " << dt;
  EXPECT_LT(blockRelativeError<3>(m.B, ref.B), kTol) << "B, dt = " << dt;
  EXPECT_LT(blockRelativeError<9>(m.Q, ref.Q), kTol)
      << "Q, dt = " << dt << ", q_a = " << q_a << ", q_b = " << q_b << "\nclosed form:\n"
      << m.Q << "\nVan Loan:\n"
      << ref.Q;
}

TEST(ComProcessModel, SystemMatrixIsTheDocumentedModel) {
  std::mt19937_64 rng(7);
  const Eigen::Matrix3d R = randomRotation(rng);
  EXPECT_EQ(ow::comProcessSystemMatrix(R), Continuous(R, 1.0, 1.0).A);
}

TEST(ComProcessModel, MatchesMatrixExponentialForManyStepsAndRotations) {
  std::mt19937_64 rng(20240601);
  for (double dt : {1e-4, 5e-4, 1e-3, 2e-3, 5e-3, 0.01, 0.02, 0.05}) {
    for (int r = 0; r < 4; ++r) {
      const Eigen::Matrix3d W_R_I = randomRotation(rng);
      // Q is linear in (q_a, q_b): each part alone, so that neither hides the other (at dt =
      // 1e-4 the q_b part of the position block is 1e-8 of the q_a part), then both together
      expectMatchesExpm(dt, W_R_I, 0.04, 0.0);
      expectMatchesExpm(dt, W_R_I, 0.0, 2.5e-3);
      expectMatchesExpm(dt, W_R_I, 0.04, 2.5e-3);
    }
  }
}

TEST(ComProcessModel, NoiseCovarianceIsSymmetricPositiveDefinite) {
  std::mt19937_64 rng(3);
  ow::ComProcessMatrices m;
  ow::discretizeComProcess(0.005, randomRotation(rng), 0.04, 2.5e-3, m);
  EXPECT_EQ(m.Q, m.Q.transpose());
  Eigen::LLT<Mat9> llt(m.Q);
  EXPECT_EQ(llt.info(), Eigen::Success);
}

TEST(ComProcessModel, AxisModelMatchesMatrixExponential) {
  // one axis with the bias in W: x = [c, ċ, b], ċ = v, v̇ = a_in − b + w_a, ḃ = w_b
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  A(0, 1) = 1.0;
  A(1, 2) = -1.0;
  for (double dt : {1e-4, 1e-3, 5e-3, 0.02, 0.05}) {
    for (const auto& [q_a, q_b] : {std::pair{0.04, 0.0}, {0.0, 2.5e-3}, {0.04, 2.5e-3}}) {
      Eigen::Matrix3d W = Eigen::Matrix3d::Zero();
      W(1, 1) = q_a;
      W(2, 2) = q_b;
      Eigen::Matrix4d aug = Eigen::Matrix4d::Zero();
      aug.topLeftCorner<3, 3>() = A * dt;
      aug(1, 3) = dt;
      const Eigen::Vector3d B_ref = expm(aug).topRightCorner<3, 1>();
      Eigen::Matrix<double, 6, 6> vl = Eigen::Matrix<double, 6, 6>::Zero();
      vl.topLeftCorner<3, 3>() = -A * dt;
      vl.topRightCorner<3, 3>() = W * dt;
      vl.bottomRightCorner<3, 3>() = A.transpose() * dt;
      const Eigen::Matrix<double, 6, 6> C = expm(vl);
      const Eigen::Matrix3d F_ref = C.bottomRightCorner<3, 3>().transpose();
      const Eigen::Matrix3d Q_ref = F_ref * C.topRightCorner<3, 3>();
      ow::ComAxisProcessMatrices m;
      ow::discretizeComAxis(dt, q_a, q_b, m);
      // entry-wise relative (same reasoning as kTol); exact zeros must come out (near) zero
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(m.B(i), B_ref(i), kTol * std::abs(B_ref(i)) + 1e-300) << "dt = " << dt;
        for (int j = 0; j < 3; ++j) {
          EXPECT_NEAR(m.F(i, j), F_ref(i, j), kTol * std::abs(F_ref(i, j)) + 1e-300);
          // Cauchy–Schwarz scale of the entry; where a variance is 0 (q_b = 0), rounding of
          // the other entries (≲ 1e-15 ‖Q‖) is all that may show
          const double scale = std::sqrt(std::abs(Q_ref(i, i) * Q_ref(j, j)));
          const double tol = scale > 0.0 ? kTol * scale : 1e-15 * Q_ref.norm();
          EXPECT_NEAR(m.Q(i, j), Q_ref(i, j), tol)
              << "dt = " << dt << ", q_a = " << q_a << ", q_b = " << q_b << ", (" << i << "," << j
              << ")";
        }
      }
      // and it is the 9-state model with W_R_I = I, restricted to axis 1 (y)
      ow::ComProcessMatrices full;
      ow::discretizeComProcess(dt, Eigen::Matrix3d::Identity(), q_a, q_b, full);
      const int idx[3] = {1, 4, 7};
      for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(m.B(i), full.B(idx[i], 1));
        for (int j = 0; j < 3; ++j) {
          EXPECT_EQ(m.F(i, j), full.F(idx[i], idx[j]));
          EXPECT_EQ(m.Q(i, j), full.Q(idx[i], idx[j]));
        }
      }
    }
  }
}

}  // namespace

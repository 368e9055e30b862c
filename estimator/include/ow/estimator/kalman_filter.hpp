// Fixed-size linear Kalman filter (seed §2.4.1, equations 2.1-2.8, with DESIGN.md's corrections).
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>

#include <array>

namespace ow {

/// Outcome of one measurement update of a KalmanFilter.
enum class KalmanUpdateResult {
  kAccepted,  ///< the state and covariance were corrected
  kGated,     ///< the normalized innovation squared exceeded the gate; nothing changed
  kSingular,  ///< the innovation covariance was not positive definite; nothing changed
  kEmpty,     ///< every measurement component was masked out; nothing changed
};

/// Linear Kalman filter with compile-time sizes: NX states, NU inputs, NZ measurements.
///
/// Holds x̂ and P and the workspace of the last update (innovation, its covariance, the gain, the
/// post-fit residual) so callers and tests can inspect them. Nothing here allocates: every matrix
/// is fixed-size and the gain is obtained by an LDLT solve, never by an explicit inverse.
///
/// Measurement components can be masked out per update (a NaN component, say): a masked
/// component's row of H is zeroed, its innovation set to 0 and its variance to 1, which makes the
/// update exactly the one computed without that component.
template <int NX, int NU, int NZ>
class KalmanFilter {
  static_assert(NX > 0 && NU > 0 && NZ > 0, "sizes must be positive");

 public:
  using State = Eigen::Matrix<double, NX, 1>;
  using StateMatrix = Eigen::Matrix<double, NX, NX>;
  using Input = Eigen::Matrix<double, NU, 1>;
  using InputMatrix = Eigen::Matrix<double, NX, NU>;
  using Measurement = Eigen::Matrix<double, NZ, 1>;
  using MeasurementMatrix = Eigen::Matrix<double, NZ, NX>;
  using MeasurementCovariance = Eigen::Matrix<double, NZ, NZ>;
  using Gain = Eigen::Matrix<double, NX, NZ>;
  /// true where a measurement component takes part in the update
  using Mask = std::array<bool, NZ>;

  static constexpr int kStates = NX;
  static constexpr int kInputs = NU;
  static constexpr int kMeasurements = NZ;

  KalmanFilter() { reset(State::Zero(), StateMatrix::Identity()); }

  /// Sets the state estimate x̂ and its covariance P (also: the result of a prediction (2.1, 2.2)
  /// that a caller computed exploiting the structure of its F).
  void reset(const State& x0, const StateMatrix& P0) noexcept {
    x_ = x0;
    P_ = P0;
    y_.setZero();
    S_.setIdentity();
    K_.setZero();
    y_post_.setZero();
    nis_ = 0.0;
    dof_ = 0;
  }

  /// Prediction x̂ₖ|ₖ₋₁ = F x̂ₖ₋₁|ₖ₋₁ + B u (2.1, corrected) and Pₖ|ₖ₋₁ = F P Fᵀ + Q (2.2).
  void predict(const StateMatrix& F, const InputMatrix& B, const Input& u,
               const StateMatrix& Q) noexcept {
    // state prediction (2.1)
    x_ = F * x_ + B * u;
    // covariance prediction (2.2)
    predictCovariance(F, Q, P_);
  }

  /// Covariance prediction P ← F P Fᵀ + Q (2.2), kept symmetric: the filter's own, and that of
  /// any other covariance of the same state (see correctCovariance()).
  static void predictCovariance(const StateMatrix& F, const StateMatrix& Q,
                                StateMatrix& P) noexcept {
    const StateMatrix FP = F * P;
    P.noalias() = FP * F.transpose();
    P += Q;
    symmetrize(P);
  }

  /// Computes the innovation ỹ = z − H x̂ (2.3), its covariance S = H P Hᵀ + R (2.4) and the
  /// normalized innovation squared ỹᵀ S⁻¹ ỹ over the unmasked components. Does not change x̂ or P.
  /// Returns kSingular if S is not positive definite, kEmpty if every component is masked out.
  KalmanUpdateResult innovate(const Measurement& z, const MeasurementMatrix& H,
                              const MeasurementCovariance& R, const Mask& mask) noexcept {
    applyMask(z, H, R, mask);
    dof_ = 0;
    for (bool m : mask) dof_ += m ? 1 : 0;
    if (dof_ == 0) return KalmanUpdateResult::kEmpty;
    // innovation (2.3)
    y_ = zm_ - Hm_ * x_;
    // innovation covariance (2.4)
    HP_.noalias() = Hm_ * P_;
    S_.noalias() = HP_ * Hm_.transpose();
    S_ += Rm_;
    symmetrize(S_);
    ldlt_.compute(S_);
    innovate_mask_ = mask;
    if (!positiveDefinite()) return KalmanUpdateResult::kSingular;
    nis_ = y_.dot(ldlt_.solve(y_));
    return KalmanUpdateResult::kAccepted;
  }

  /// Normalized innovation squared ỹᵀ S⁻¹ ỹ of the sub-vector [first, first + N) of the last
  /// innovation, using the matching block of S (for gating groups of components separately).
  template <int N>
  double blockNis(int first) const noexcept {
    const Eigen::Matrix<double, N, 1> y = y_.template segment<N>(first);
    const Eigen::Matrix<double, N, N> S = S_.template block<N, N>(first, first);
    return y.dot(S.ldlt().solve(y));
  }

  /// Applies the last innovate(): gain K = P Hᵀ S⁻¹ (2.5) by LDLT solve, x̂ += K ỹ (2.6), the
  /// Joseph-form covariance update (I−KH)P(I−KH)ᵀ + K R Kᵀ (2.7, symmetrized), and the post-fit
  /// residual z − H x̂ₖ|ₖ (2.8). Components masked in `mask` are left out (mask ⊆ innovate's mask).
  void correct(const Mask& mask) noexcept {
    // components the caller dropped after innovate (gated groups) are masked the same way
    if (mask != innovate_mask_) {
      for (int i = 0; i < NZ; ++i) {
        if (!mask[i]) {
          Hm_.row(i).setZero();
          HP_.row(i).setZero();
          zm_(i) = 0.0;  // so its post-fit residual is 0, as for an innovate-masked one
          y_(i) = 0.0;
          Rm_.row(i).setZero();
          Rm_.col(i).setZero();
          Rm_(i, i) = 1.0;
          S_.row(i).setZero();
          S_.col(i).setZero();
          S_(i, i) = 1.0;
        }
      }
      ldlt_.compute(S_);
      innovate_mask_ = mask;
    }
    // gain (2.5): K = P Hᵀ S⁻¹  ⇔  Kᵀ = S⁻¹ H P  (S and P symmetric), one LDLT solve per column
    // of H P (a matrix right-hand side takes Eigen's blocked triangular solve, made for large
    // systems: half the filter's time at these sizes)
    for (int j = 0; j < NX; ++j) K_.row(j) = ldlt_.solve(Measurement(HP_.col(j))).transpose();
    // state update (2.6)
    x_ += K_ * y_;
    // covariance update (2.7)
    correctCovariance(P_);
    // post-fit residual (2.8)
    y_post_ = zm_ - Hm_ * x_;
  }

  /// The last correct()'s covariance update (2.7) in Joseph form, (I−KH) P (I−KH)ᵀ + K R Kᵀ with
  /// its gain, masked H and R, applied to `P`: to the filter's own covariance, or to another
  /// covariance of the same state — the error covariance of this gain under a fuller noise model
  /// than the one the gain was computed for (a suboptimal filter's covariance analysis).
  void correctCovariance(StateMatrix& P) const noexcept {
    StateMatrix I_KH = StateMatrix::Identity();
    I_KH.noalias() -= K_ * Hm_;
    const StateMatrix AP = I_KH * P;
    P.noalias() = AP * I_KH.transpose();
    P.noalias() += K_ * Rm_ * K_.transpose();
    symmetrize(P);
  }

  /// innovate() then, unless the NIS exceeds gate_threshold[dof], correct(). A gate threshold of
  /// +inf disables gating for that number of degrees of freedom.
  KalmanUpdateResult update(const Measurement& z, const MeasurementMatrix& H,
                            const MeasurementCovariance& R, const Mask& mask,
                            const std::array<double, NZ + 1>& gate_threshold) noexcept {
    const KalmanUpdateResult r = innovate(z, H, R, mask);
    if (r != KalmanUpdateResult::kAccepted) return r;
    // written so that a NaN NIS (a non-finite unmasked component) is gated, not accepted
    if (!(nis_ <= gate_threshold[dof_])) return KalmanUpdateResult::kGated;
    correct(mask);
    return KalmanUpdateResult::kAccepted;
  }

  /// Update with every component and no gate.
  KalmanUpdateResult update(const Measurement& z, const MeasurementMatrix& H,
                            const MeasurementCovariance& R) noexcept {
    Mask all;
    all.fill(true);
    const KalmanUpdateResult r = innovate(z, H, R, all);
    if (r != KalmanUpdateResult::kAccepted) return r;
    correct(all);
    return KalmanUpdateResult::kAccepted;
  }

  /// state estimate x̂
  const State& state() const noexcept { return x_; }
  /// state covariance P
  const StateMatrix& covariance() const noexcept { return P_; }
  /// writable state (for error-state filters that move the error into a nominal state)
  State& mutableState() noexcept { return x_; }
  /// writable covariance (for a caller that runs a step with its structure multiplied out; it
  /// must stay symmetric positive definite)
  StateMatrix& mutableCovariance() noexcept { return P_; }
  /// innovation ỹ of the last innovate() (2.3); masked components are 0
  const Measurement& innovation() const noexcept { return y_; }
  /// innovation covariance S of the last innovate() (2.4)
  const MeasurementCovariance& innovationCovariance() const noexcept { return S_; }
  /// Kalman gain of the last correct() (2.5)
  const Gain& gain() const noexcept { return K_; }
  /// post-fit residual z − H x̂ₖ|ₖ of the last correct() (2.8)
  const Measurement& postFitResidual() const noexcept { return y_post_; }
  /// normalized innovation squared of the last innovate()
  double nis() const noexcept { return nis_; }
  /// number of unmasked components in the last innovate()
  int dof() const noexcept { return dof_; }

  /// Replaces M by (M + Mᵀ)/2.
  template <typename Derived>
  static void symmetrize(Eigen::MatrixBase<Derived>& M) noexcept {
    for (int i = 0; i < M.rows(); ++i) {
      for (int j = i + 1; j < M.cols(); ++j) {
        const double v = 0.5 * (M(i, j) + M(j, i));
        M(i, j) = v;
        M(j, i) = v;
      }
    }
  }

 private:
  /// true if the last factorized S is positive definite: every pivot of its LDLᵀ positive and
  /// finite (Eigen's LDLT pivots, so a pivot of 0 or below means S was not)
  bool positiveDefinite() const noexcept {
    if (ldlt_.info() != Eigen::Success) return false;
    const auto& d = ldlt_.vectorD();
    for (int i = 0; i < NZ; ++i) {
      if (!(d(i) > 0.0) || !std::isfinite(d(i))) return false;
    }
    return true;
  }

  void applyMask(const Measurement& z, const MeasurementMatrix& H, const MeasurementCovariance& R,
                 const Mask& mask) noexcept {
    zm_ = z;
    Hm_ = H;
    Rm_ = R;
    for (int i = 0; i < NZ; ++i) {
      if (!mask[i]) {
        zm_(i) = 0.0;
        Hm_.row(i).setZero();
        Rm_.row(i).setZero();
        Rm_.col(i).setZero();
        Rm_(i, i) = 1.0;
      }
    }
  }

  State x_;
  StateMatrix P_;
  // workspace of the last update
  Measurement zm_ = Measurement::Zero();
  MeasurementMatrix Hm_ = MeasurementMatrix::Zero();
  MeasurementCovariance Rm_ = MeasurementCovariance::Identity();
  Eigen::Matrix<double, NZ, NX> HP_ = Eigen::Matrix<double, NZ, NX>::Zero();
  Mask innovate_mask_{};
  Measurement y_;
  MeasurementCovariance S_;
  Gain K_;
  Measurement y_post_;
  Eigen::LDLT<MeasurementCovariance> ldlt_;
  double nis_ = 0.0;
  int dof_ = 0;
};

}  // namespace ow

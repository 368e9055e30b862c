// Filter consistency by Monte Carlo (Bar-Shalom, Li, Kirubarajan 2001, §5.4): over N runs of
// the exact discrete model the run-averaged NEES and NIS stay inside their two-sided 95 % χ²
// intervals, and a filter with a wrong model fails the same test.
#include "ow/estimator/chi_squared.hpp"
#include "ow/estimator/com_process_model.hpp"
#include "ow/estimator/kalman_filter.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <functional>
#include <iostream>
#include <random>
#include <vector>

namespace {

/// Smallest c with P(X > c) ≤ alpha for X ~ Binomial(n, p).
int binomialUpperBound(int n, double p, double alpha) {
  double cdf = 0.0;
  for (int c = 0; c <= n; ++c) {
    const double log_pmf = std::lgamma(n + 1.0) - std::lgamma(c + 1.0) - std::lgamma(n - c + 1.0) +
                           c * std::log(p) + (n - c) * std::log1p(-p);
    cdf += std::exp(log_pmf);
    if (1.0 - cdf <= alpha) return c;
  }
  return n;
}

/// Two-sided 97.5 % quantile of Student's t with nu degrees of freedom, by the Cornish–Fisher
/// expansion around the normal quantile (A&S 26.7.5); error < 1e-4 for nu ≥ 30.
double studentT975(int nu) {
  const double z = 1.959963984540054;
  const double z3 = z * z * z, z5 = z3 * z * z;
  return z + (z3 + z) / (4.0 * nu) + (5.0 * z5 + 16.0 * z3 + 3.0 * z) / (96.0 * nu * nu);
}

/// Outcome of the NEES/NIS checks of one Monte Carlo experiment.
struct Consistency {
  int steps = 0;
  int allowed_outside = 0;  // binomial bound on steps outside a 95 % interval
  int nees_outside = 0;     // steps whose run-averaged NEES is outside its interval
  int nis_outside = 0;      // same for the NIS
  double nees_mean = 0.0;   // NEES averaged over runs and steps
  double nees_mean_lo = 0.0, nees_mean_hi = 0.0;
  double nis_mean = 0.0;
  double nis_mean_lo = 0.0, nis_mean_hi = 0.0;

  bool neesPerStepOk() const { return nees_outside <= allowed_outside; }
  bool nisPerStepOk() const { return nis_outside <= allowed_outside; }
  bool neesMeanOk() const { return nees_mean >= nees_mean_lo && nees_mean <= nees_mean_hi; }
  bool nisMeanOk() const { return nis_mean >= nis_mean_lo && nis_mean <= nis_mean_hi; }
  bool allOk() const { return neesPerStepOk() && nisPerStepOk() && neesMeanOk() && nisMeanOk(); }
};

std::ostream& operator<<(std::ostream& os, const Consistency& c) {
  return os << "NEES outside at " << c.nees_outside << " and NIS at " << c.nis_outside << " of "
            << c.steps << " steps (allowed " << c.allowed_outside << "); mean NEES " << c.nees_mean
            << " in [" << c.nees_mean_lo << ", " << c.nees_mean_hi << "], mean NIS " << c.nis_mean
            << " in [" << c.nis_mean_lo << ", " << c.nis_mean_hi << "]";
}

/// A linear Gaussian system simulated exactly and the (possibly wrong) model a filter uses.
template <int NX, int NU, int NZ>
struct Experiment {
  using Kf = ow::KalmanFilter<NX, NU, NZ>;
  using StateMatrix = typename Kf::StateMatrix;
  using InputMatrix = typename Kf::InputMatrix;
  /// writes F, B, Q of step k
  using ModelFn = std::function<void(int k, StateMatrix& F, InputMatrix& B, StateMatrix& Q)>;

  int runs = 50;
  int steps = 200;
  std::uint64_t seed = 1;
  typename Kf::State x0_mean = Kf::State::Zero();
  StateMatrix P0 = StateMatrix::Identity();
  ModelFn truth, filter;
  /// if set, the NEES is taken with a second covariance propagated with this model's Q and
  /// corrected with the filter's gain (its error covariance under that model), not the filter's
  ModelFn reported;
  std::function<typename Kf::Input(int k)> input;
  typename Kf::Input unmodelled_input_bias = Kf::Input::Zero();  // added to the truth's input
  typename Kf::MeasurementMatrix H;
  typename Kf::MeasurementCovariance R_truth, R_filter;

  Consistency run() const {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> normal(0.0, 1.0);
    auto draw = [&](auto& v) {
      for (int i = 0; i < v.size(); ++i) v(i) = normal(rng);
    };
    const StateMatrix L0 = P0.llt().matrixL();
    const typename Kf::MeasurementCovariance LR = R_truth.llt().matrixL();
    std::vector<double> nees_sum(steps, 0.0), nis_sum(steps, 0.0), run_mean_nees(runs, 0.0);
    typename Kf::State x, w;
    typename Kf::Measurement z, v;
    StateMatrix F, Q, Ff, Qf, Fr, Qr, Pr;
    InputMatrix B, Bf, Br;
    Kf kf;
    for (int r = 0; r < runs; ++r) {
      // the initial state is drawn from the filter's prior
      draw(w);
      x = x0_mean + L0 * w;
      kf.reset(x0_mean, P0);
      Pr = P0;
      for (int k = 0; k < steps; ++k) {
        const typename Kf::Input u = input(k);
        // truth: x ← F x + B (u + bias) + w,  w ~ N(0, Q);  z = H x + v,  v ~ N(0, R)
        truth(k, F, B, Q);
        const StateMatrix LQ = Q.llt().matrixL();
        draw(w);
        x = F * x + B * (u + unmodelled_input_bias) + LQ * w;
        draw(v);
        z = H * x + LR * v;
        // filter
        filter(k, Ff, Bf, Qf);
        kf.predict(Ff, Bf, u, Qf);
        if (reported) {
          reported(k, Fr, Br, Qr);
          Kf::predictCovariance(Ff, Qr, Pr);
        }
        EXPECT_EQ(kf.update(z, H, R_filter), ow::KalmanUpdateResult::kAccepted);
        if (reported) kf.correctCovariance(Pr);
        const typename Kf::State e = x - kf.state();
        const double nees = e.dot((reported ? Pr : kf.covariance()).ldlt().solve(e));
        nees_sum[k] += nees;
        run_mean_nees[r] += nees / steps;
        nis_sum[k] += kf.nis();
      }
    }

    // N × run-average of NEES ~ χ²(N·NX) at every step for a consistent filter; same for the NIS
    // with N·NZ degrees of freedom
    Consistency c;
    c.steps = steps;
    const double N = runs;
    const double nees_lo = ow::chiSquaredQuantile(0.025, runs * NX) / N;
    const double nees_hi = ow::chiSquaredQuantile(0.975, runs * NX) / N;
    const double nis_lo = ow::chiSquaredQuantile(0.025, runs * NZ) / N;
    const double nis_hi = ow::chiSquaredQuantile(0.975, runs * NZ) / N;
    double nees_total = 0.0, nis_total = 0.0;
    for (int k = 0; k < steps; ++k) {
      const double nees = nees_sum[k] / N;
      const double nis = nis_sum[k] / N;
      c.nees_outside += (nees < nees_lo || nees > nees_hi) ? 1 : 0;
      c.nis_outside += (nis < nis_lo || nis > nis_hi) ? 1 : 0;
      nees_total += nees_sum[k];
      nis_total += nis_sum[k];
    }
    // each step falls outside its 95 % interval with probability 0.05; the count over the steps
    // is (for independent steps) Binomial(steps, 0.05), and we allow its 99.9 % quantile, about
    // 10 % of the steps at 200 steps. Consecutive NEES values are correlated, which widens the
    // count's spread, so this bound is not loose in practice.
    c.allowed_outside = binomialUpperBound(steps, 0.05, 1e-3);
    // time averages. The innovations of a consistent filter are white, so N·steps × mean NIS
    // ~ χ²(N·steps·m) exactly. The estimation errors are not white (the bias state decorrelates
    // over seconds), so χ²(N·steps·n) understates the spread of the mean NEES: it rejected the
    // correct CoM filter here (9.070 against an upper bound of 9.059). The runs are independent,
    // though, so the mean NEES is tested by a two-sided 95 % t-interval around n from the spread
    // of the N per-run time averages.
    const double samples = N * steps;
    c.nees_mean = nees_total / samples;
    c.nis_mean = nis_total / samples;
    double var = 0.0;
    for (double m : run_mean_nees) var += (m - c.nees_mean) * (m - c.nees_mean);
    var /= (N - 1.0);
    const double half_width = studentT975(runs - 1) * std::sqrt(var / N);
    c.nees_mean_lo = NX - half_width;
    c.nees_mean_hi = NX + half_width;
    c.nis_mean_lo = ow::chiSquaredQuantile(0.025, runs * steps * NZ) / samples;
    c.nis_mean_hi = ow::chiSquaredQuantile(0.975, runs * steps * NZ) / samples;
    return c;
  }
};

// --- constant-velocity system: state [position m, velocity m/s], input acceleration, position
// measured ---------------------------------------------------------------------------------------
using Cv = Experiment<2, 1, 1>;

void cvModel(double dt, double q, Cv::StateMatrix& F, Cv::InputMatrix& B, Cv::StateMatrix& Q) {
  F << 1.0, dt, 0.0, 1.0;
  B << 0.5 * dt * dt, dt;
  Q << q * dt * dt * dt / 3.0, q * dt * dt / 2.0, q * dt * dt / 2.0, q * dt;
}

Cv constantVelocityExperiment() {
  const double dt = 0.05;
  const double q = 1.0;  // white acceleration PSD, (m/s²)²/Hz
  Cv e;
  e.runs = 100;
  e.steps = 200;
  e.seed = 0xC0FFEE;
  e.x0_mean << 0.0, 0.5;
  e.P0 << 0.25, 0.0, 0.0, 1.0;
  e.truth = [=](int, Cv::StateMatrix& F, Cv::InputMatrix& B, Cv::StateMatrix& Q) {
    cvModel(dt, q, F, B, Q);
  };
  e.filter = e.truth;
  e.input = [](int k) { return Eigen::Matrix<double, 1, 1>(std::sin(0.05 * k)); };
  e.H << 1.0, 0.0;
  e.R_truth << 0.01;  // 10 cm position noise
  e.R_filter = e.R_truth;
  return e;
}

TEST(Consistency, ConstantVelocityFilterIsConsistent) {
  const Consistency c = constantVelocityExperiment().run();
  std::cout << "[ consistency ] " << c << '\n';
  EXPECT_TRUE(c.neesPerStepOk()) << c;
  EXPECT_TRUE(c.nisPerStepOk()) << c;
  EXPECT_TRUE(c.neesMeanOk()) << c;
  EXPECT_TRUE(c.nisMeanOk()) << c;
}

TEST(Consistency, UnmodelledInputBiasFails) {
  // the truth accelerates by an extra 2 m/s² (an accelerometer offset the filter does not know)
  Cv e = constantVelocityExperiment();
  e.unmodelled_input_bias << 2.0;
  const Consistency c = e.run();
  std::cout << "[ consistency ] " << c << '\n';
  EXPECT_FALSE(c.allOk()) << c;
  EXPECT_FALSE(c.neesPerStepOk()) << c;
  EXPECT_FALSE(c.neesMeanOk()) << c;
  EXPECT_GT(c.nees_mean, c.nees_mean_hi) << c;
}

TEST(Consistency, OverestimatedMeasurementNoiseFails) {
  // a pessimistic filter (R 10× too large) fails the lower bound
  Cv e = constantVelocityExperiment();
  e.R_filter *= 10.0;
  const Consistency c = e.run();
  std::cout << "[ consistency ] " << c << '\n';
  EXPECT_FALSE(c.allOk()) << c;
  EXPECT_FALSE(c.nisPerStepOk()) << c;
  EXPECT_LT(c.nis_mean, c.nis_mean_lo) << c;
  EXPECT_LT(c.nees_mean, c.nees_mean_lo) << c;
}

TEST(Consistency, ReportedCovarianceOfASuboptimalGainIsConsistent) {
  // the truth's acceleration noise is 10× (in PSD) what the gain is computed for: the filter's
  // own covariance is overconfident, the covariance propagated with the truth's Q and corrected
  // with the same gain (KalmanFilter::correctCovariance) describes the error
  Cv e = constantVelocityExperiment();
  const double dt = 0.05;
  e.truth = [=](int, Cv::StateMatrix& F, Cv::InputMatrix& B, Cv::StateMatrix& Q) {
    cvModel(dt, 10.0, F, B, Q);
  };
  const Consistency own = e.run();
  std::cout << "[ consistency ] filter's own: " << own << '\n';
  EXPECT_GT(own.nees_mean, own.nees_mean_hi) << own;
  e.reported = e.truth;
  const Consistency reported = e.run();
  std::cout << "[ consistency ] reported: " << reported << '\n';
  EXPECT_TRUE(reported.neesPerStepOk()) << reported;
  EXPECT_TRUE(reported.neesMeanOk()) << reported;
  // the gain is the same in both: the filter's NIS (its own S) stays as inconsistent
  EXPECT_EQ(reported.nis_mean, own.nis_mean);
}

// --- the 9-state IMU-driven CoM model, position and velocity measured ---------------------------
using Com = Experiment<9, 3, 6>;

// a slowly turning and rocking IMU orientation at time t (s)
Eigen::Matrix3d imuOrientation(double t) {
  return (Eigen::AngleAxisd(0.6 * t, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(0.2 * std::sin(3.0 * t), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(0.15 * std::cos(2.0 * t), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Com comExperiment(double q_a_filter_scale) {
  const double dt = 0.005;  // 200 Hz
  const double q_a = 0.04;  // (m/s²)²/Hz: 0.2 m/s²/√Hz, IMU noise plus unmodelled CoM motion
  const double q_b = 1e-4;  // (m/s³)²/Hz: accelerometer bias random walk
  Com e;
  e.runs = 100;  // the slow bias states make per-run time averages vary; 100 runs halve that
  e.steps = 400;
  e.seed = 0x5EED;
  e.x0_mean << 0.0, 0.0, 0.9, 0.1, 0.0, 0.0, 0.0, 0.0, 0.0;
  e.P0.setZero();
  e.P0.diagonal() << 1e-4, 1e-4, 1e-4, 1e-2, 1e-2, 1e-2, 2.5e-3, 2.5e-3, 2.5e-3;
  e.truth = [=](int k, Com::StateMatrix& F, Com::InputMatrix& B, Com::StateMatrix& Q) {
    ow::ComProcessMatrices m;
    ow::discretizeComProcess(dt, imuOrientation(k * dt), q_a, q_b, m);
    F = m.F;
    B = m.B;
    Q = m.Q;
  };
  e.filter = [=](int k, Com::StateMatrix& F, Com::InputMatrix& B, Com::StateMatrix& Q) {
    ow::ComProcessMatrices m;
    ow::discretizeComProcess(dt, imuOrientation(k * dt), q_a * q_a_filter_scale,
                             q_b * q_a_filter_scale, m);
    F = m.F;
    B = m.B;
    Q = m.Q;
  };
  e.input = [=](int k) {
    const double t = k * dt;
    return Eigen::Vector3d(0.3 * std::sin(2.0 * t), 0.2 * std::cos(1.5 * t), 0.1 * std::sin(t));
  };
  e.H.setZero();
  e.H.block<3, 3>(0, 0).setIdentity();
  e.H.block<3, 3>(3, 3).setIdentity();
  // 2 mm position and 2 cm/s velocity noise (forward kinematics), position–velocity correlated
  e.R_truth.setZero();
  e.R_truth.diagonal() << 4e-6, 4e-6, 4e-6, 4e-4, 4e-4, 4e-4;
  for (int i = 0; i < 3; ++i) {
    e.R_truth(i, i + 3) = 0.3 * 2e-3 * 2e-2;
    e.R_truth(i + 3, i) = e.R_truth(i, i + 3);
  }
  e.R_filter = e.R_truth;
  return e;
}

TEST(Consistency, ComProcessModelFilterIsConsistent) {
  const Consistency c = comExperiment(1.0).run();
  std::cout << "[ consistency ] " << c << '\n';
  EXPECT_TRUE(c.neesPerStepOk()) << c;
  EXPECT_TRUE(c.nisPerStepOk()) << c;
  EXPECT_TRUE(c.neesMeanOk()) << c;
  EXPECT_TRUE(c.nisMeanOk()) << c;
}

TEST(Consistency, ComFilterWithProcessNoiseTenTimesTooSmallFails) {
  const Consistency c = comExperiment(0.1).run();
  std::cout << "[ consistency ] " << c << '\n';
  EXPECT_FALSE(c.allOk()) << c;
  EXPECT_FALSE(c.neesPerStepOk()) << c;
  EXPECT_GT(c.nees_mean, c.nees_mean_hi) << c;
  EXPECT_GT(c.nis_mean, c.nis_mean_hi) << c;
}

}  // namespace

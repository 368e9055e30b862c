// Metrics and the Butterworth baseline filter against closed forms: horizontal RMS / max and the
// CoM's 3-D / vertical RMS on synthetic errors with known values, lag recovery of known shifts
// (integer and sub-sample) of sinusoids and a step, the filter's response vs the analytic
// Butterworth magnitude, the LIPM jump error and expectation evaluation.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "ow/scenarios/butterworth.hpp"
#include "ow/scenarios/metrics.hpp"
#include "ow/scenarios/online_metrics.hpp"

namespace {

using Eigen::Vector3d;
using ow::scenarios::Butterworth2;
using ow::scenarios::Vec3Series;

constexpr double kPi = std::numbers::pi;

std::vector<double> timeAxis(double dt, int n) {
  std::vector<double> t(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) t[static_cast<std::size_t>(i)] = i * dt;
  return t;
}

// a smooth horizontal "DCM" path: two incommensurate sines per axis, z constant
Vector3d path(double t) {
  return {0.05 * std::sin(2 * kPi * 1.3 * t) + 0.02 * std::sin(2 * kPi * 3.1 * t + 0.4),
          0.04 * std::cos(2 * kPi * 0.9 * t) + 0.01 * std::sin(2 * kPi * 4.7 * t), 0.87};
}

TEST(Metrics, HorizontalRmsAndMaxAfterSettle) {
  const std::vector<double> t = timeAxis(0.001, 2000);
  Vec3Series truth, signal;
  for (std::size_t i = 0; i < t.size(); ++i) {
    truth.push_back(path(t[i]));
    // horizontal error magnitude alternates 3 mm and 4 mm in varying directions; z error is large
    // but must not count; before settle the error is 10 cm and must not count either
    const double mag = t[i] < 0.5 ? 0.1 : (i % 2 == 0 ? 0.003 : 0.004);
    const double angle = 0.37 * static_cast<double>(i);
    signal.push_back(truth.back() + Vector3d(mag * std::cos(angle), mag * std::sin(angle), 0.5));
  }
  // 1e-12: sums of 1500 squares of millimetres, double rounding only
  EXPECT_NEAR(ow::scenarios::horizontalErrorRms(t, signal, truth, 0.5),
              std::sqrt((0.003 * 0.003 + 0.004 * 0.004) / 2.0), 1e-12);
  EXPECT_NEAR(ow::scenarios::horizontalErrorMax(t, signal, truth, 0.5), 0.004, 1e-12);
  // with the transient included the numbers must change (the window is really applied)
  EXPECT_NEAR(ow::scenarios::horizontalErrorMax(t, signal, truth, 0.0), 0.1, 1e-12);
  EXPECT_TRUE(std::isnan(ow::scenarios::horizontalErrorRms(t, signal, truth, 10.0)));
  signal.pop_back();
  EXPECT_THROW(ow::scenarios::horizontalErrorRms(t, signal, truth, 0.5), std::invalid_argument);
}

// The CoM's 3-D and vertical RMS on an error of known size: after settle_s the error is
// (3, 0, 4) mm on even samples and (0, −12, 5) mm on odd ones, so the 3-D RMS is
// √((25 + 169)/2) mm and the vertical √((16 + 25)/2) mm; before settle_s a 10 cm error that must
// not count. A horizontal metric would give √((9 + 144)/2) mm: the z part is really in.
TEST(Metrics, ThreeDimensionalAndVerticalRmsAfterSettle) {
  const std::vector<double> t = timeAxis(0.001, 2000);
  Vec3Series truth, signal;
  for (std::size_t i = 0; i < t.size(); ++i) {
    truth.push_back(path(t[i]));
    const Vector3d e = t[i] < 0.5     ? Vector3d(0.1, 0.1, 0.1)
                       : (i % 2 == 0) ? Vector3d(0.003, 0.0, 0.004)
                                      : Vector3d(0.0, -0.012, 0.005);
    signal.push_back(truth.back() + e);
  }
  // 1e-12: sums of 1500 squares of millimetres, double rounding only
  EXPECT_NEAR(ow::scenarios::errorRms(t, signal, truth, 0.5), std::sqrt((25e-6 + 169e-6) / 2.0),
              1e-12);
  EXPECT_NEAR(ow::scenarios::verticalErrorRms(t, signal, truth, 0.5),
              std::sqrt((16e-6 + 25e-6) / 2.0), 1e-12);
  EXPECT_GT(ow::scenarios::errorRms(t, signal, truth, 0.5),
            ow::scenarios::horizontalErrorRms(t, signal, truth, 0.5) + 1e-3);
  // the transient counts once the window includes it
  EXPECT_GT(ow::scenarios::errorRms(t, signal, truth, 0.0), 0.05);
  EXPECT_TRUE(std::isnan(ow::scenarios::errorRms(t, signal, truth, 10.0)));
  EXPECT_TRUE(std::isnan(ow::scenarios::verticalErrorRms(t, signal, truth, 10.0)));
  signal.pop_back();
  EXPECT_THROW(ow::scenarios::errorRms(t, signal, truth, 0.5), std::invalid_argument);
  EXPECT_THROW(ow::scenarios::verticalErrorRms(t, signal, truth, 0.5), std::invalid_argument);
}

// OnlineErrorRms: the same sums in the same order as the whole-series functions, EXPECT_EQ on
// doubles (bit for bit), on noisy series with and without settled samples
TEST(OnlineErrorRms, EqualsTheWholeSeriesMetricsBitForBit) {
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.002);
  for (const int n : {0, 1, 2, 500, 3001}) {
    for (const double settle : {0.0, 0.5, 100.0}) {
      std::vector<double> t;
      Vec3Series truth, signal;
      ow::scenarios::OnlineErrorRms online(settle);
      double time = 0.0;
      for (int i = 0; i < n; ++i) {
        t.push_back(time);
        truth.push_back(path(time));
        signal.push_back(path(time) + Vector3d(noise(rng), noise(rng), noise(rng)));
        online.add(t.back(), signal.back(), truth.back());
        time += 0.001;
      }
      SCOPED_TRACE("n " + std::to_string(n) + ", settle " + std::to_string(settle));
      const auto same = [](double a, double b) {
        return (std::isnan(a) && std::isnan(b)) || a == b;
      };
      EXPECT_PRED2(same, online.rms(), ow::scenarios::errorRms(t, signal, truth, settle));
      EXPECT_PRED2(same, online.verticalRms(),
                   ow::scenarios::verticalErrorRms(t, signal, truth, settle));
    }
  }
}

// signal(t) = truth(t − lag) + optional white noise
void makeDelayed(const std::vector<double>& t, double lag, double noise, Vec3Series& truth,
                 Vec3Series& signal) {
  std::mt19937 rng(42);
  std::normal_distribution<double> n(0.0, noise > 0 ? noise : 1.0);
  for (double ti : t) {
    truth.push_back(path(ti));
    Vector3d s = path(ti - lag);
    if (noise > 0) s += Vector3d(n(rng), n(rng), 0.0);
    signal.push_back(s);
  }
}

TEST(Metrics, LagRecoversAnIntegerShiftOfASinusoid) {
  const std::vector<double> t = timeAxis(0.001, 4000);
  Vec3Series truth, signal;
  makeDelayed(t, 0.007, 0.0, truth, signal);
  const ow::scenarios::LagResult r = ow::scenarios::estimateLag(t, signal, truth, 0.5, 0.1);
  EXPECT_EQ(r.shift_samples, 7);
  // 1 ms: the brief's requirement; the sinusoid is exact so the parabola stays within 1e-6 s
  EXPECT_NEAR(r.lag_s, 0.007, 1e-3);
  EXPECT_NEAR(r.lag_s, 0.007, 1e-6);
  EXPECT_LT(r.rms_at_lag_m, 1e-12);  // exact copy at the right shift

  // the signal ahead of the truth: negative lag
  Vec3Series truth2, lead;
  makeDelayed(t, -0.005, 0.0, truth2, lead);
  EXPECT_NEAR(ow::scenarios::estimateLag(t, lead, truth2, 0.5).lag_s, -0.005, 1e-6);
}

TEST(Metrics, LagRefinesBelowOneSampleWithNoise) {
  const std::vector<double> t = timeAxis(0.001, 4000);
  Vec3Series truth, signal;
  // 7.4 ms shift, 1 mm white noise per axis (a realistic estimator error)
  makeDelayed(t, 0.0074, 0.001, truth, signal);
  const ow::scenarios::LagResult r = ow::scenarios::estimateLag(t, signal, truth, 0.5, 0.1);
  EXPECT_EQ(r.shift_samples, 7);
  // 0.1 ms: the mean-square difference is quadratic in the shift near its minimum, so the
  // parabola is nearly exact; noise adds the same constant to every shift
  EXPECT_NEAR(r.lag_s, 0.0074, 1e-4);
  const ow::scenarios::LagResult coarse =
      ow::scenarios::estimateLag(t, signal, truth, 0.5, 0.1, /*subsample=*/false);
  EXPECT_DOUBLE_EQ(coarse.lag_s, 0.007);
}

TEST(Metrics, LagRecoversTheShiftOfAStep) {
  const std::vector<double> t = timeAxis(0.001, 3000);
  Vec3Series truth, signal;
  for (std::size_t i = 0; i < t.size(); ++i) {
    // truth steps 5 cm at sample 1500 (1.5 s), the signal 7 samples (7 ms) later
    truth.push_back(Vector3d(i >= 1500 ? 0.05 : 0.0, 0.0, 0.87));
    signal.push_back(Vector3d(i >= 1507 ? 0.05 : 0.0, 0.0, 0.87));
  }
  const ow::scenarios::LagResult r = ow::scenarios::estimateLag(t, signal, truth, 0.5, 0.1);
  EXPECT_NEAR(r.lag_s, 0.007, 1e-3);  // the brief's tolerance; the V-shaped minimum is exact
  EXPECT_EQ(r.shift_samples, 7);
}

TEST(Metrics, LagRejectsNonUniformTime) {
  std::vector<double> t = timeAxis(0.001, 1000);
  t[500] += 0.0004;
  Vec3Series a(t.size(), Vector3d::Zero());
  EXPECT_THROW(ow::scenarios::estimateLag(t, a, a, 0.1), std::invalid_argument);
}

// The runner computes RMS, max and lag online (bounded memory); summary.json's gated metrics are
// bit-for-bit expectations, so the online values must equal the whole-series functions exactly:
// EXPECT_EQ on doubles, no tolerance. Series that end early (a fall), start before and after
// settle_s, shorter than the lag window, and with time stamps accumulated as the harness does.
TEST(OnlineHorizontalError, EqualsTheWholeSeriesMetricsBitForBit) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.002);
  for (const int n : {1, 2, 3, 50, 201, 202, 450, 3001, 7777}) {
    for (const double settle : {0.0, 0.05, 0.5, 100.0}) {
      const double dt = 0.001, max_lag = 0.1;
      std::vector<double> t;
      Vec3Series truth, signal;
      ow::scenarios::OnlineHorizontalError online(settle, max_lag, dt);
      double time = 0.0;
      for (int i = 0; i < n; ++i) {
        t.push_back(time);
        truth.push_back(path(time));
        signal.push_back(path(time - 0.0074) + Vector3d(noise(rng), noise(rng), noise(rng)));
        online.add(t.back(), signal.back(), truth.back());
        time += dt;  // accumulated: the steps differ in their last bits
      }
      SCOPED_TRACE("n " + std::to_string(n) + ", settle " + std::to_string(settle));
      const auto same = [](double a, double b) {
        return (std::isnan(a) && std::isnan(b)) || a == b;
      };
      EXPECT_PRED2(same, online.rms(), ow::scenarios::horizontalErrorRms(t, signal, truth, settle));
      EXPECT_PRED2(same, online.max(), ow::scenarios::horizontalErrorMax(t, signal, truth, settle));
      for (const bool subsample : {true, false}) {
        const auto batch = ow::scenarios::estimateLag(t, signal, truth, settle, max_lag, subsample);
        const auto streamed = online.lag(subsample);
        EXPECT_PRED2(same, streamed.lag_s, batch.lag_s);
        EXPECT_PRED2(same, streamed.rms_at_lag_m, batch.rms_at_lag_m);
        EXPECT_EQ(streamed.shift_samples, batch.shift_samples);
      }
    }
  }
}

TEST(OnlineHorizontalError, RejectsNonUniformTimeLikeTheWholeSeries) {
  ow::scenarios::OnlineHorizontalError online(0.0, 0.01, 0.001);
  for (const double t : {0.0, 0.001, 0.002, 0.0035, 0.0045}) online.add(t, path(t), path(t));
  EXPECT_THROW(online.lag(), std::invalid_argument);
}

TEST(Butterworth2, DcGainIsOneAndResetIsSteady) {
  Butterworth2 f(5.0, 1000.0);
  // 1e-12: coefficient sums of order 1e-4 over 1 in double precision
  EXPECT_NEAR((f.b0() + f.b1() + f.b2()) / (1.0 + f.a1() + f.a2()), 1.0, 1e-12);
  EXPECT_NEAR(f.magnitudeSquared(0.0), 1.0, 1e-12);
  double y = 0.0;
  for (int i = 0; i < 3000; ++i) y = f.step(2.5);
  EXPECT_NEAR(y, 2.5, 1e-9);  // 3 s ≫ the 5 Hz filter's settling time (~0.2 s)
  f.reset(-1.25);
  EXPECT_NEAR(f.step(-1.25), -1.25, 1e-12);
  EXPECT_NEAR(f.step(-1.25), -1.25, 1e-12);
  EXPECT_THROW(Butterworth2(600.0, 1000.0), std::invalid_argument);
  EXPECT_THROW(Butterworth2(0.0, 1000.0), std::invalid_argument);
}

TEST(Butterworth2, MagnitudeMatchesTheAnalyticResponse) {
  const double fc = 5.0, fs = 1000.0;
  Butterworth2 f(fc, fs);
  for (double freq : {fc / 2, fc, 2 * fc}) {
    // the digital filter is the analog one at the warped frequency tan(πf/fs): exact to rounding
    EXPECT_NEAR(f.magnitudeSquared(freq), Butterworth2::warpedMagnitudeSquared(freq, fc, fs),
                1e-12);
    // against the analog |H(jω)|² = 1/(1 + (ω/ωc)⁴): at fs = 200 fc the warping moves the
    // response by < 1e-3 (the relative frequency error (πf/fs)²/3 is 3e-4 at 2 fc)
    const double analog = 1.0 / (1.0 + std::pow(freq / fc, 4));
    EXPECT_NEAR(f.magnitudeSquared(freq), analog, 1e-3) << freq << " Hz";
  }
  // pre-warping makes the cut-off exact: −3 dB (|H|² = 1/2) at fc
  EXPECT_NEAR(f.magnitudeSquared(fc), 0.5, 1e-12);

  // the caveat, shown: at fs = 5 fc the analog formula is far off above fc, the warped one not
  Butterworth2 g(20.0, 100.0);
  EXPECT_NEAR(g.magnitudeSquared(40.0), Butterworth2::warpedMagnitudeSquared(40.0, 20.0, 100.0),
              1e-12);
  EXPECT_GT(std::abs(g.magnitudeSquared(40.0) - 1.0 / 17.0), 0.05);
}

TEST(Butterworth2, StreamingStepHasTheAnalyticGain) {
  const double fc = 5.0, fs = 1000.0;
  for (double freq : {fc / 2, fc, 2 * fc}) {
    Butterworth2 f(fc, fs);
    double peak = 0.0;
    for (int i = 0; i < 6000; ++i) {
      const double y = f.step(std::sin(2 * kPi * freq * i / fs));
      if (i >= 4000) peak = std::max(peak, std::abs(y));  // after 4 s the transient is gone
    }
    // 1e-3: the sampled peak misses the true one by at most 1 − cos(π f/fs) ≈ 5e-4 at 10 Hz
    EXPECT_NEAR(peak, std::sqrt(Butterworth2::warpedMagnitudeSquared(freq, fc, fs)), 1e-3)
        << freq << " Hz";
  }
}

TEST(Metrics, LipmJumpErrorIsTheMeanRelativeHorizontalError) {
  const Vec3Series sim{{0.11, 0.0, 0.0}, {0.0, -0.18, 0.5}, {0.0, 0.0, 0.2}};
  const Vec3Series lipm{{0.10, 0.0, 0.0}, {0.0, -0.20, 0.0}, {0.0, 0.0, 0.1}};
  // pushes 1 and 2 are 10 % off horizontally (z ignored); push 3 is vertical and skipped
  EXPECT_NEAR(ow::scenarios::lipmDcmJumpErrorRel(sim, lipm), 0.1, 1e-12);
  EXPECT_TRUE(std::isnan(ow::scenarios::lipmDcmJumpErrorRel({}, {})));
  EXPECT_THROW(ow::scenarios::lipmDcmJumpErrorRel(sim, {}), std::invalid_argument);
}

TEST(Metrics, ExpectationsPassAndFail) {
  using ow::scenarios::ExpectOp;
  const std::vector<ow::scenarios::Expectation> expect{
      {"dcm_est_rmse_m", ExpectOp::kMax, 0.003},        {"dcm_lpf_rmse_m", ExpectOp::kMax, 0.003},
      {"dcm_est_lag_s", ExpectOp::kMin, -0.001},        {"fell", ExpectOp::kEquals, 0.0},
      {"lipm_dcm_jump_error_rel", ExpectOp::kMax, 0.2},
  };
  const ow::scenarios::MetricValues values{{"dcm_est_rmse_m", 0.003},  // equal passes
                                           {"dcm_lpf_rmse_m", 0.0045},
                                           {"dcm_est_lag_s", 0.002},
                                           {"fell", 0.0}};
  const auto r = ow::scenarios::evaluateExpectations(expect, values);
  ASSERT_EQ(r.size(), 5u);
  EXPECT_TRUE(r[0].pass);
  EXPECT_FALSE(r[1].pass);
  EXPECT_DOUBLE_EQ(r[1].value, 0.0045);
  EXPECT_TRUE(r[2].pass);
  EXPECT_TRUE(r[3].pass);
  EXPECT_FALSE(r[4].pass);  // not computed → fails, never passes silently
  EXPECT_TRUE(std::isnan(r[4].value));
  EXPECT_FALSE(ow::scenarios::allPassed(r));
  EXPECT_TRUE(ow::scenarios::allPassed({}));
}

TEST(Metrics, ANonFiniteReferenceJumpMakesTheJumpErrorNaN) {
  const Vec3Series sim{{0.11, 0.0, 0.0}, {0.0, -0.18, 0.0}};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NEAR(ow::scenarios::dcmJumpErrorRel(sim, {{0.10, 0.0, 0.0}, {0.0, -0.2, 0.0}}), 0.1,
              1e-12);
  EXPECT_TRUE(std::isnan(ow::scenarios::dcmJumpErrorRel(sim, {{0.10, 0.0, 0.0}, {nan, nan, 0.0}})));
}

/// The results of one expectation on seeds with these values.
std::vector<ow::scenarios::ExpectationResult> onSeeds(ow::scenarios::ExpectOp op, double threshold,
                                                      const std::vector<double>& values) {
  std::vector<ow::scenarios::ExpectationResult> out;
  for (const double v : values) {
    const auto r = ow::scenarios::evaluateExpectations({{"dcm_est_rmse_m", op, threshold}},
                                                       {{"dcm_est_rmse_m", v}});
    out.push_back(r.front());
  }
  return out;
}

TEST(Metrics, MeanGateOverSeedsIsSeparateFromTheWorstSeed) {
  using ow::scenarios::ExpectOp;
  using ow::scenarios::gateOverSeeds;
  const std::vector<double> seeds{0.003, 0.0035, 0.0055, 0.004};  // mean 0.0040, worst 0.0055
  // every seed passes max 0.006, but their mean fails mean_max 0.0039
  const auto worst = gateOverSeeds(onSeeds(ExpectOp::kMax, 0.006, seeds));
  EXPECT_TRUE(worst.pass);
  EXPECT_DOUBLE_EQ(worst.worst.value, 0.0055);
  EXPECT_NEAR(worst.mean, 0.004, 1e-15);
  const auto mean_fails = gateOverSeeds(onSeeds(ExpectOp::kMeanMax, 0.0039, seeds));
  EXPECT_FALSE(mean_fails.pass);
  EXPECT_EQ(mean_fails.worst.op, ExpectOp::kMeanMax);
  // one seed above mean_max 0.0045 does not fail it when the mean is below
  const auto mean_passes = gateOverSeeds(onSeeds(ExpectOp::kMeanMax, 0.0045, seeds));
  EXPECT_TRUE(mean_passes.pass);
  EXPECT_EQ(mean_passes.failed_seeds, 1);
  // ... while max 0.0045 fails on that seed
  const auto max_fails = gateOverSeeds(onSeeds(ExpectOp::kMax, 0.0045, seeds));
  EXPECT_FALSE(max_fails.pass);
  EXPECT_EQ(max_fails.failed_seeds, 1);
  // mean_min on a signed value (a lag): the mean of -4, +1, +1 ms is -0.67 ms
  EXPECT_TRUE(gateOverSeeds(onSeeds(ExpectOp::kMeanMin, -0.003, {-0.004, 0.001, 0.001})).pass);
  EXPECT_FALSE(gateOverSeeds(onSeeds(ExpectOp::kMeanMin, -0.0005, {-0.004, 0.001, 0.001})).pass);
  // a seed that did not compute the metric fails the mean; no seeds fail every gate
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(gateOverSeeds(onSeeds(ExpectOp::kMeanMax, 1.0, {0.001, nan})).pass);
  EXPECT_FALSE(gateOverSeeds({}).pass);
}

TEST(Metrics, ASingleRunLeavesTheMeanBoundsOut) {
  using ow::scenarios::ExpectOp;
  const auto per_run =
      ow::scenarios::perRunExpectations({{"dcm_est_rmse_m", ExpectOp::kMax, 0.006},
                                         {"dcm_est_rmse_m", ExpectOp::kMeanMax, 0.004},
                                         {"dcm_est_lag_s", ExpectOp::kMeanMin, -0.003},
                                         {"fell", ExpectOp::kEquals, 0.0}});
  ASSERT_EQ(per_run.size(), 2u);
  EXPECT_EQ(per_run[0].op, ExpectOp::kMax);
  EXPECT_EQ(per_run[1].op, ExpectOp::kEquals);
}

}  // namespace

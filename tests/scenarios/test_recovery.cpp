// recoveryTime() on synthetic error series: the recovery instant of an exponentially decaying
// error against the closed-form windowed RMS (solved here by bisection, independently of the
// implementation's running sum), and the null cases with their reasons.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ow/scenarios/recovery.hpp"

namespace ow::scenarios {
namespace {

constexpr double kDt = 1e-3;

std::vector<double> times(int n) {
  std::vector<double> t(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) t[static_cast<std::size_t>(k)] = k * kDt;
  return t;
}

// error a + b·exp(−(t − t0)/τ) after the fault's end t0, a before, 50 mm during [1.0, t0)
constexpr double kA = 1e-3, kB = 0.05, kTau = 0.05, kEnd = 1.1;

double decaying(double t) {
  if (t < 1.0) return kA;
  if (t < kEnd) return 0.05;
  return kA + kB * std::exp(-(t - kEnd) / kTau);
}

// mean of (a + b e^{−s/τ})² over s ∈ [s0, s0 + w), in closed form
double windowMeanSquare(double s0, double w) {
  const double e1 = std::exp(-s0 / kTau), e2 = std::exp(-2.0 * s0 / kTau);
  return kA * kA + 2.0 * kA * kB * kTau / w * e1 * (1.0 - std::exp(-w / kTau)) +
         kB * kB * kTau / (2.0 * w) * e2 * (1.0 - std::exp(-2.0 * w / kTau));
}

TEST(Recovery, DecayingErrorRecoversWhenItsWindowedRmsReachesTwiceNominal) {
  const std::vector<double> t = times(3000);
  std::vector<double> e;
  for (double x : t) e.push_back(decaying(x));
  const RecoveryResult r = recoveryTime(t, e, 0.5, 1.0, kEnd, 3.0);
  EXPECT_NEAR(r.nominal_m, kA, 1e-15);
  EXPECT_NEAR(r.threshold_m, 2.0 * kA, 1e-15);
  // the s0 at which the 0.1 s window's RMS equals 2 a, by bisection on the closed form
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (std::sqrt(windowMeanSquare(mid, 0.1)) > 2.0 * kA ? lo : hi) = mid;
  }
  ASSERT_TRUE(r.reason.empty()) << r.reason;
  EXPECT_GT(hi, 0.05);                            // a meaningful delay, not the first tick
  EXPECT_NEAR(r.recovery_time_s, hi, 1.5 * kDt);  // the samples are 1 ms apart
}

TEST(Recovery, TheFloorKeepsATinyNominalFromMakingTheThresholdNoise) {
  const std::vector<double> t = times(3000);
  std::vector<double> e(t.size(), 1e-5);
  const RecoveryResult r = recoveryTime(t, e, 0.5, 1.0, 1.1, 3.0);
  EXPECT_NEAR(r.nominal_m, 1e-5, 1e-18);
  EXPECT_EQ(r.threshold_m, 2e-3);
  EXPECT_EQ(r.recovery_time_s, 0.0);
}

TEST(Recovery, AnErrorThatStaysHighNeverRecovers) {
  const std::vector<double> t = times(3000);
  std::vector<double> e;
  for (double x : t) e.push_back(x < 1.0 ? 1e-3 : 0.01);
  const RecoveryResult r = recoveryTime(t, e, 0.5, 1.0, 1.1, 3.0);
  EXPECT_TRUE(std::isnan(r.recovery_time_s));
  EXPECT_NE(r.reason.find("never recovers"), std::string::npos) << r.reason;
}

TEST(Recovery, ALaterExcursionOrANanSampleMovesTheRecoveryPastIt) {
  const std::vector<double> t = times(3000);
  std::vector<double> e(t.size(), 1e-3);
  for (std::size_t k = 1000; k < 1100; ++k) e[k] = 0.05;  // the fault
  e[1800] = 1.0;                                          // an excursion at 1.8 s
  RecoveryResult r = recoveryTime(t, e, 0.5, 1.0, 1.1, 3.0);
  // the first window clear of it starts at 1.801 s
  EXPECT_NEAR(r.recovery_time_s, 0.701, 1e-9);
  e[1800] = NAN;
  r = recoveryTime(t, e, 0.5, 1.0, 1.1, 3.0);
  EXPECT_NEAR(r.recovery_time_s, 0.701, 1e-9);
  // observed only until 1.7 s, the excursion does not count
  r = recoveryTime(t, e, 0.5, 1.0, 1.1, 1.7);
  EXPECT_NEAR(r.recovery_time_s, 0.0, 1e-9);
}

TEST(Recovery, NoFaultFreeWindowGivesNoNominal) {
  const std::vector<double> t = times(3000);
  const std::vector<double> e(t.size(), 1e-3);
  const RecoveryResult r = recoveryTime(t, e, 0.5, 0.6, 1.1, 3.0);  // 0.1 s < 0.2 s
  EXPECT_TRUE(std::isnan(r.recovery_time_s));
  EXPECT_NE(r.reason.find("no fault-free window"), std::string::npos);
  EXPECT_THROW(recoveryTime(t, std::vector<double>(3), 0.5, 1.0, 1.1, 3.0), std::invalid_argument);
}

}  // namespace
}  // namespace ow::scenarios

// The CoM offset estimator on hand-made observations: convergence to a constant offset at the
// rate its noise model allows, the quasi-static test, the push gate and its hold, the bound.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "ow/robot/com_offset.hpp"

namespace ow {
namespace {

constexpr double kDt = 1e-3;

// the defaults with the estimation switched on (it is off by default)
ComOffsetConfig enabledConfig() {
  ComOffsetConfig c;
  c.enabled = true;
  return c;
}

// A robot standing still whose model CoM is `offset` away from the true one: the ZMP lies at the
// true CoM's projection plus white noise of the configured per-tick σ.
ComOffsetObservation standing(const Eigen::Vector2d& offset, std::mt19937& rng, double sigma) {
  std::normal_distribution<double> n(0.0, sigma);
  ComOffsetObservation o;
  o.com = Eigen::Vector2d(0.01, -0.02);
  o.zmp = o.com + offset + Eigen::Vector2d(n(rng), n(rng));
  o.dcm_time_constant = 0.3;
  o.observable = true;
  return o;
}

TEST(ComOffset, ConvergesToAConstantOffsetWithAnHonestCovariance) {
  const ComOffsetConfig c = enabledConfig();
  // white ZMP noise whose low-pass through L has the configured σ: per tick σ·√(2τ/dt), so the
  // observation's low-frequency density is the model's D = σ²·2τ
  const double tau = c.observation_time_constant;
  const double D = c.observation_stddev * c.observation_stddev * 2.0 * tau;
  const double per_tick = std::sqrt(D / kDt);
  const Eigen::Vector2d truth(0.02, -0.01);
  std::vector<double> errors;
  double reported = 0.0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    ComOffsetEstimator est(c);
    std::mt19937 rng(seed);
    int updated = 0;
    for (int k = 0; k < 4000; ++k) {
      const ComOffsetResult r = est.update(standing(truth, rng, per_tick), kDt);
      updated += r == ComOffsetResult::kUpdated ? 1 : 0;
    }
    EXPECT_EQ(updated, 4000 - static_cast<int>(std::lround(c.hold_time / kDt)));
    errors.push_back(est.offset().x() - truth.x());
    errors.push_back(est.offset().y() - truth.y());
    reported = std::sqrt(est.covariance()(0, 0));
  }
  // the reported σ_δ is the data's √(D/T) (T the observed time), and the errors over 20 runs
  // have about that spread (a χ² with 40 degrees of freedom: within a factor 0.75-1.3 at 90 %)
  const double T = 4.0 - c.hold_time;
  EXPECT_NEAR(reported, std::sqrt(D / T), 0.1 * std::sqrt(D / T));
  double ss = 0.0;
  for (double e : errors) ss += e * e;
  const double rms = std::sqrt(ss / static_cast<double>(errors.size()));
  EXPECT_GT(rms, 0.6 * reported);
  EXPECT_LT(rms, 1.4 * reported);
}

TEST(ComOffset, FrozenWhileMovingOrUnobservableAndForHoldTimeAfter) {
  const ComOffsetConfig c = enabledConfig();
  ComOffsetEstimator est(c);
  std::mt19937 rng(3);
  ComOffsetObservation o = standing(Eigen::Vector2d(0.02, 0.0), rng, 0.0);
  o.com_velocity = Eigen::Vector2d(c.quasi_static_speed * 1.5, 0.0);
  EXPECT_EQ(est.update(o, kDt), ComOffsetResult::kFrozen);
  o.com_velocity.setZero();
  o.observable = false;
  EXPECT_EQ(est.update(o, kDt), ComOffsetResult::kFrozen);
  // still and observable again: held for hold_time, then used
  o.observable = true;
  int held = 0;
  while (est.update(o, kDt) == ComOffsetResult::kFrozen && held < 10000) ++held;
  EXPECT_NEAR(held * kDt, c.hold_time, 3 * kDt);
  EXPECT_GT(est.offset().x(), 0.0);
  // the variance grew while frozen, never beyond the prior
  ComOffsetEstimator frozen(c);
  o.observable = false;
  for (int k = 0; k < 100000; ++k) frozen.update(o, kDt);
  EXPECT_DOUBLE_EQ(frozen.covariance()(0, 0), c.initial_stddev * c.initial_stddev);
  EXPECT_EQ(frozen.offset(), Eigen::Vector2d::Zero());
}

TEST(ComOffset, APushIsGatedNotAbsorbed) {
  const ComOffsetConfig c = enabledConfig();
  ComOffsetEstimator est(c);
  std::mt19937 rng(5);
  for (int k = 0; k < 3000; ++k) est.update(standing(Eigen::Vector2d::Zero(), rng, 0.01), kDt);
  const Eigen::Vector2d before = est.offset();
  // 300 N on a 40 kg robot with ω² = 11.3: the ZMP relation is off by f/(mω²) = 0.66 m; through
  // the observation's low-pass it crosses the gate within a few ticks
  int gated_at = -1;
  for (int k = 0; k < 20 && gated_at < 0; ++k) {
    if (est.update(standing(Eigen::Vector2d(0.66, 0.0), rng, 0.0), kDt) ==
        ComOffsetResult::kGated) {
      gated_at = k;
    }
  }
  EXPECT_GE(gated_at, 0);
  EXPECT_LE(gated_at, 5);
  EXPECT_LT((est.offset() - before).norm(), 0.002);
  // the robot is back still: nothing is used for hold_time (frozen, or gated while the
  // low-pass forgets the push)
  for (int k = 0; k < static_cast<int>(c.hold_time / kDt) - 1; ++k) {
    const ComOffsetResult r = est.update(standing(Eigen::Vector2d::Zero(), rng, 0.0), kDt);
    ASSERT_TRUE(r == ComOffsetResult::kFrozen || r == ComOffsetResult::kGated) << k;
  }
  EXPECT_LT((est.offset() - before).norm(), 0.002);
}

TEST(ComOffset, BoundedAndDisabled) {
  ComOffsetConfig c = enabledConfig();
  c.max_offset = 0.01;

  ComOffsetEstimator est(c);
  std::mt19937 rng(1);
  ComOffsetResult last = ComOffsetResult::kFrozen;
  for (int k = 0; k < 2000; ++k) {
    last = est.update(standing(Eigen::Vector2d(0.015, 0.0), rng, 0.0), kDt);
  }
  EXPECT_EQ(last, ComOffsetResult::kClamped);
  EXPECT_DOUBLE_EQ(est.offset().x(), 0.01);
  c.enabled = false;
  ComOffsetEstimator off(c);
  EXPECT_EQ(off.update(standing(Eigen::Vector2d(0.05, 0.0), rng, 0.0), kDt),
            ComOffsetResult::kDisabled);
  EXPECT_EQ(off.offset(), Eigen::Vector2d::Zero());
  EXPECT_EQ(off.covariance(), Eigen::Matrix2d::Zero());
}

TEST(ComOffset, ValidateNamesTheBadSetting) {
  ComOffsetConfig c;
  EXPECT_EQ(c.validate(), "");
  c.observation_stddev = -1.0;
  EXPECT_NE(c.validate().find("observation_stddev"), std::string::npos);
  c = ComOffsetConfig{};
  c.gate_probability = 1.0;
  EXPECT_NE(c.validate().find("gate_probability"), std::string::npos);
}

}  // namespace
}  // namespace ow

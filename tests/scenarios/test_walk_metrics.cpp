// The metrics through the gait (walk_metrics.hpp) on a synthetic walk: errors constant per plan
// phase and a different one in the 50 ms after each touchdown give the RMS of each window by
// hand; the touchdown is the swing foot's contact coming back after a lift-off (a foot leaving
// late and landing late); the slip counts a stance foot's creep but not a swing foot's motion
// nor a foot that lost its contact; a landing after the other foot's swing began still counts; a
// run without a walk reports NaN.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "ow/scenarios/planned_walk.hpp"
#include "ow/scenarios/walk_metrics.hpp"

namespace {

using ow::scenarios::MetricValues;
using ow::scenarios::WalkMetrics;
using ow::scenarios::WalkTick;
using ow::walking::Side;

constexpr double kDt = 1e-3;
constexpr double kStart = 0.5;

// 3 footsteps: DS 0.8, then (SS 0.6, DS 0.2) twice, SS 0.6, final DS 0.6 (s)
ow::walking::PlannedWalk synthWalk() {
  ow::walking::WalkGenerator g;
  g.steps = 2;
  g.stride = 0.1;
  g.step_time = 0.6;
  g.double_support_time = 0.2;
  g.initial_double_support_time = 0.8;
  const ow::walking::Stance stance{};
  ow::walking::DcmPlanParams params;
  params.final_double_support_time = 0.6;
  return {stance, g.generate(stance), ow::walking::DcmStart{}, params, kStart};
}

struct Interval {
  double begin, end;
  bool contains(double t) const { return t >= begin && t < end; }
};

}  // namespace

TEST(WalkMetrics, PhaseWindowsTouchdownsAndSlipOnASyntheticWalk) {
  const ow::walking::PlannedWalk walk = synthWalk();
  ASSERT_EQ(walk.footsteps().size(), 3u);
  ASSERT_NEAR(walk.endTime(), kStart + 0.8 + 3 * 0.6 + 2 * 0.2 + 0.6, 1e-12);
  // the single supports, by hand from the timing above
  std::vector<Interval> ss;
  for (int k = 0; k < 3; ++k) ss.push_back({kStart + 0.8 + k * 0.8, kStart + 1.4 + k * 0.8});
  const auto swingOf = [&](int k) {
    return walk.footsteps()[static_cast<std::size_t>(k)].foot == Side::kLeft ? 0 : 1;
  };
  const int first_support = 1 - swingOf(0);
  WalkMetrics metrics(&walk, 0.0, kDt);
  // samples between ticks of the boundaries: none falls on one
  for (int i = 0; (i + 0.5) * kDt < walk.endTime() + 0.3; ++i) {
    const double t = (i + 0.5) * kDt;
    WalkTick k;
    k.t = t;
    int in_ss = -1;
    for (int s = 0; s < 3; ++s) in_ss = ss[static_cast<std::size_t>(s)].contains(t) ? s : in_ss;
    // touchdowns 10 ms after each single support's end, the window 50 ms from there
    bool after_touchdown = false;
    for (const Interval& s : ss)
      after_touchdown |= Interval{s.end + 0.01, s.end + 0.06}.contains(t);
    k.dcm_est = Eigen::Vector3d(after_touchdown ? 0.05 : (in_ss >= 0 ? 0.02 : 0.01), 0.0, 5.0);
    k.dcm_lpf = Eigen::Vector3d(0.0, 0.03, -1.0);
    k.dcm_cmd = Eigen::Vector3d(0.0, 0.004, 0.0);
    k.com_est = Eigen::Vector3d(0.0, 0.0, 0.003);
    k.comvel_est = Eigen::Vector3d(0.01, 0.0, 0.0);
    k.contact = {true, true};
    k.sole = {Eigen::Vector2d(0.0, 0.1), Eigen::Vector2d(0.0, -0.1)};
    // the first support foot creeps 4 mm through the first single support, then stays
    const Interval& s0 = ss[0];
    const double creep = 0.004 * std::clamp((t - s0.begin) / (s0.end - s0.begin), 0.0, 1.0);
    k.sole[static_cast<std::size_t>(first_support)].x() += creep;
    // each swing: in contact for 20 ms into it (a late lift-off), then in the air until 10 ms
    // after the plan's landing, 5 cm ahead of where it left; it lands 10 cm ahead
    for (int s = 0; s < 3; ++s) {
      const Interval& iv = ss[static_cast<std::size_t>(s)];
      const auto f = static_cast<std::size_t>(swingOf(s));
      if (t >= iv.end + 0.01) {
        k.sole[f].x() += 0.1;
      } else if (t >= iv.begin + 0.02) {
        k.sole[f].x() += 0.05;
        k.contact[f] = false;
      }
    }
    // in the final double support the first support foot loses contact for 5 ms and moves 1 cm
    if (t >= ss[2].end + 0.3) k.sole[static_cast<std::size_t>(first_support)].y() += 0.01;
    if (t >= ss[2].end + 0.3 && t < ss[2].end + 0.305) {
      k.contact[static_cast<std::size_t>(first_support)] = false;
    }
    metrics.add(k);
  }
  MetricValues m;
  metrics.write(m);
  EXPECT_EQ(metrics.touchdowns(), 3);
  // 1e-12: sums of a few thousand equal squares
  EXPECT_NEAR(m["walk_dcm_est_rmse_ss_m"], 0.02, 1e-12);
  EXPECT_NEAR(m["walk_dcm_est_rmse_touchdown_m"], 0.05, 1e-12);
  // double supports: 800 + 200 + 200 + 600 samples, 3 × 50 of them after a touchdown
  const double ds = std::sqrt((150 * 0.05 * 0.05 + 1650 * 0.01 * 0.01) / 1800.0);
  EXPECT_NEAR(m["walk_dcm_est_rmse_ds_m"], ds, 1e-12);
  const double all =
      std::sqrt((150 * 0.05 * 0.05 + 1650 * 0.01 * 0.01 + 1800 * 0.02 * 0.02) / 3600.0);
  EXPECT_NEAR(m["walk_dcm_est_rmse_m"], all, 1e-12);
  for (const char* w : {"", "_ds", "_ss", "_touchdown"}) {
    EXPECT_NEAR(m[std::string("walk_dcm_lpf_rmse") + w + "_m"], 0.03, 1e-12) << w;
    EXPECT_NEAR(m[std::string("walk_com_est_rmse") + w + "_m"], 0.003, 1e-12) << w;
    EXPECT_NEAR(m[std::string("walk_comvel_est_rmse") + w + "_mps"], 0.01, 1e-12) << w;
  }
  EXPECT_NEAR(m["walk_dcm_est_to_lpf_rmse_ratio"], all / 0.03, 1e-12);
  // real vs commanded: est (e, 0) against (0, 0.004)
  const double vs_cmd = std::sqrt(
      (150 * 0.05 * 0.05 + 1650 * 0.01 * 0.01 + 1800 * 0.02 * 0.02) / 3600.0 + 0.004 * 0.004);
  EXPECT_NEAR(m["walk_dcm_real_vs_cmd_rmse_m"], vs_cmd, 1e-12);
  // the creep, not the swings (10 cm) nor the 1 cm move without contact
  EXPECT_NEAR(m["walk_foot_slip_max_m"], 0.004, 1e-12);
}

TEST(WalkMetrics, AFootThatNeverLiftsHasNoTouchdown) {
  const ow::walking::PlannedWalk walk = synthWalk();
  WalkMetrics metrics(&walk, 0.0, kDt);
  for (int i = 0; (i + 0.5) * kDt < walk.endTime(); ++i) {
    WalkTick k;
    k.t = (i + 0.5) * kDt;
    k.contact = {true, true};  // shuffling: both soles always on the floor
    metrics.add(k);
  }
  MetricValues m;
  metrics.write(m);
  EXPECT_EQ(metrics.touchdowns(), 0);
  EXPECT_TRUE(std::isnan(m["walk_dcm_est_rmse_touchdown_m"]));
  EXPECT_EQ(m["walk_dcm_est_rmse_ss_m"], 0.0);
  EXPECT_EQ(m["walk_foot_slip_max_m"], 0.0);
}

// walking forward the feet lift during the double support before their swing and land after the
// other foot's swing began (docs/walking.md): the touchdown still counts, its window from there
TEST(WalkMetrics, ALandingAfterTheNextSwingBeganStillCounts) {
  const ow::walking::PlannedWalk walk = synthWalk();
  WalkMetrics metrics(&walk, 0.0, kDt);
  const double ss0_end = kStart + 1.4, ss1_begin = ss0_end + 0.2;
  const auto swing = static_cast<std::size_t>(walk.footsteps()[0].foot == Side::kLeft ? 0 : 1);
  for (int i = 0; (i + 0.5) * kDt < walk.endTime(); ++i) {
    WalkTick k;
    k.t = (i + 0.5) * kDt;
    k.contact = {true, true};
    // the first swing foot: in the air from 50 ms before its swing to 30 ms into the next one;
    // the error is 0.05 in the 50 ms after its landing, else 0
    if (k.t >= kStart + 0.75 && k.t < ss1_begin + 0.03) k.contact[swing] = false;
    if (k.t >= ss1_begin + 0.03 && k.t < ss1_begin + 0.08) k.dcm_est.x() = 0.05;
    metrics.add(k);
  }
  MetricValues m;
  metrics.write(m);
  EXPECT_EQ(metrics.touchdowns(), 1);  // the others never lift
  EXPECT_NEAR(m["walk_dcm_est_rmse_touchdown_m"], 0.05, 1e-12);
}

TEST(WalkMetrics, WithoutAWalkEveryMetricIsNaN) {
  WalkMetrics metrics(nullptr, 0.5, kDt);
  WalkTick k;
  k.t = 1.0;
  k.dcm_est = Eigen::Vector3d(0.1, 0.0, 0.0);
  metrics.add(k);
  MetricValues m;
  metrics.write(m);
  EXPECT_EQ(m.size(), 19u);
  for (const auto& [name, value] : m) EXPECT_TRUE(std::isnan(value)) << name;
}

// The scenario runner end to end: files written atomically, a malformed scenario leaves nothing,
// the shipped push scenario passes its expectations and fails them with a degraded estimator, the
// three DCMs are ordered as physics says, faults and the FKM option reach the harness, and sweep
// points / shards / bisection behave.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "ow/scenarios/capturability.hpp"
#include "ow/scenarios/footsteps.hpp"
#include "ow/scenarios/runner.hpp"
#include "ow/scenarios/scenario_loader.hpp"
#include "ow/scenarios/sweep.hpp"

namespace fs = std::filesystem;
using namespace ow::scenarios;

namespace {

const fs::path kRepo = OWCOMM_SOURCE_DIR;

/// A fresh empty folder under the system temp dir for one test.
fs::path tempDir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("owcomm_test_runner_" + name);
  fs::remove_all(p);
  return p;
}

RunOptions options(const fs::path& out = {}) {
  RunOptions o;
  o.repo_root = kRepo;
  o.out_dir = out;
  return o;
}

/// A short forward push: 2.5 s, 15 N s at 1 s.
const char* kShortPush = R"(
name: short_push
duration_s: 2.5
pushes:
  - {start_s: 1.0, duration_s: 0.1, impulse_ns: [15, 0, 0]}
expect:
  dcm_est_rmse_m: {max: 0.05}
  fell: false
)";

}  // namespace

TEST(Runner, WritesTimeseriesAndSummaryWithEveryMetric) {
  const fs::path out = tempDir("files");
  const ScenarioSpec spec = loadScenarioString(kShortPush, "short_push.yaml");
  const RunResult r = runScenario(spec, options(out / "run"));

  // both files complete, no partial one left
  ASSERT_TRUE(fs::is_regular_file(out / "run" / "timeseries.csv"));
  ASSERT_TRUE(fs::is_regular_file(out / "run" / "summary.json"));
  for (const auto& e : fs::directory_iterator(out / "run")) {
    EXPECT_NE(e.path().extension(), ".partial") << e.path();
  }
  // one header plus one row per 1 ms tick of the 2.5 s run
  std::ifstream csv(out / "run" / "timeseries.csv");
  std::string line;
  std::size_t lines = 0;
  while (std::getline(csv, line)) ++lines;
  EXPECT_EQ(lines, 1u + 2500u);

  const nlohmann::json j = nlohmann::json::parse(std::ifstream(out / "run" / "summary.json"));
  EXPECT_EQ(j["scenario"], "short_push");
  for (const char* k : {"dcm_est_rmse_m", "dcm_est_max_m", "dcm_est_lag_s", "dcm_raw_rmse_m",
                        "dcm_lpf_rmse_m", "dcm_lpf_lag_s", "lipm_dcm_jump_error_rel"}) {
    EXPECT_TRUE(j["metrics"][k].is_number()) << k;
  }
  EXPECT_EQ(j["metrics"]["fell"], false);
  EXPECT_TRUE(j["metrics"]["max_recovered_impulse_ns"].is_null());
  // the scenario does not walk: every metric of the gait is null, and there is no `walk`
  int walk_metrics = 0;
  for (const MetricInfo& info : metricCatalog()) {
    if (info.name.rfind("walk_", 0) != 0) continue;
    ++walk_metrics;
    EXPECT_TRUE(j["metrics"][info.name].is_null()) << info.name;
  }
  EXPECT_EQ(walk_metrics, 23);
  EXPECT_FALSE(j.contains("walk"));
  EXPECT_EQ(j["all_passed"], true);
  ASSERT_EQ(r.simulated_jumps.size(), 1u);
  // the simulated and analytic jumps point the same way (forward): the LIPM is the right yardstick
  EXPECT_GT(r.simulated_jumps[0].x(), 0.0);
  EXPECT_GT(r.lipm_jumps[0].x(), 0.0);
  fs::remove_all(out);
}

TEST(Runner, MalformedScenarioGetsOneErrorAndWritesNothing) {
  const fs::path out = tempDir("malformed");
  // a YAML-level error: the loader says file:line:column
  EXPECT_THROW(
      loadScenarioString("duration_s: 4\npushes: [{start_s: 1, impulse: [1,0,0]}]\n", "bad.yaml"),
      ScenarioError);
  // an error only the model can find (no such body): still a ScenarioError, and no folder at all
  const ScenarioSpec spec = loadScenarioString(
      "pushes: [{body: no_such_body, start_s: 1, impulse_ns: [10, 0, 0]}]\n", "bad_body.yaml");
  try {
    runScenario(spec, options(out / "run"));
    FAIL() << "expected a ScenarioError";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_body"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(out / "run"));
  // an unknown link in model_mismatch and an unknown glitch joint likewise
  EXPECT_THROW(runScenario(loadScenarioString("model_mismatch: {link_mass_scale: {nope: 1.1}}\n",
                                              "bad_link.yaml"),
                           options(out / "run")),
               ScenarioError);
  EXPECT_THROW(runScenario(loadScenarioString("sensors: {faults: [{type: encoder_glitch, "
                                              "start_s: 1, magnitude: 0.1, joint: nope}]}\n",
                                              "bad_joint.yaml"),
                           options(out / "run")),
               ScenarioError);
  EXPECT_FALSE(fs::exists(out / "run"));
}

// The CI gate works: the shipped push scenario passes, and the same run with the estimator's
// accelerometer noise density ×1000 (it then barely uses the IMU) fails, naming the metric.
TEST(Runner, ShippedPushPassesAndADegradedEstimatorFailsItsExpectations) {
  const fs::path file = kRepo / "scenarios" / "push_forward_small.yaml";
  const RunResult good = runScenario(loadScenarioFile(file), options());
  EXPECT_TRUE(good.allPassed()) << formatRunReport(good);

  const RunResult bad =
      runScenario(loadScenarioFile(file, {"estimator.accel_noise_density=1.716"}), options());
  EXPECT_FALSE(bad.allPassed());
  bool rmse_failed = false;
  for (const ExpectationResult& e : bad.summary.expectations) {
    if (e.metric == "dcm_est_rmse_m") rmse_failed = !e.pass;
  }
  EXPECT_TRUE(rmse_failed) << formatRunReport(bad);
}

// The MPU-6050's ±20 °/s zero-rate offset with seed 2: the fused attitude's gyro bias went wrong
// in the first 50 ms (the robot settling onto its feet), the stance foot's orientation fell
// outside the χ² gate for good, and the kinematic CoM drifted 0.1 m in 4 s (81 mm RMS). The
// attitude now restarts from the foot when the IMU sides with the foot against it.
TEST(Runner, MpuGyroOffsetDoesNotLockTheAttitudeOut) {
  const fs::path file = kRepo / "scenarios" / "sensors_mpu6050.yaml";
  for (const char* seed : {"seed=2", "seed=1"}) {
    const RunResult r = runScenario(loadScenarioFile(file, {seed}), options());
    const double rmse = r.summary.metrics.at("dcm_est_rmse_m");
    // the other seeds measure 2.4–3.3 mm; a lock-out gives centimetres
    EXPECT_LT(rmse, 0.008) << seed;
  }
}

// A 10 ms knee-encoder glitch makes the controller kick the left foot down; the right foot's load
// dips below the stance threshold for a tick or two and comes back while the glitch lasts. It was
// re-anchored then, through the glitched leg, and kept the error: 13 of 20 seeds ended 5–9 mm
// off (seeds 1, 5, 6 of these six). The re-anchoring now waits for a tick whose kinematics the
// CoMM accepted. Seeds 1–6, each must stay below 3.5 mm (measured 2.2–2.6 mm on 20 seeds)
TEST(Runner, EncoderGlitchDoesNotReanchorAFootThroughTheGlitch) {
  const fs::path file = kRepo / "scenarios" / "fault_encoder_glitch.yaml";
  for (int seed = 1; seed <= 6; ++seed) {
    const RunResult r =
        runScenario(loadScenarioFile(file, {"seed=" + std::to_string(seed)}), options());
    EXPECT_LT(r.summary.metrics.at("dcm_est_rmse_m"), 0.0035) << "seed " << seed;
  }
}

// Physics ordering on the same sensor stream: the raw DCM (finite-differenced 12-bit encoders) is
// far noisier than either filter; the estimate beats raw by more than 3x.
TEST(Runner, EstimateBeatsRawByThreeTimes) {
  const RunResult r = runScenario(loadScenarioString(kShortPush, "short_push.yaml"), options());
  const MetricValues& m = r.summary.metrics;
  EXPECT_LT(m.at("dcm_est_rmse_m") * 3.0, m.at("dcm_raw_rmse_m"));
  EXPECT_LT(m.at("dcm_lpf_rmse_m"), m.at("dcm_raw_rmse_m"));
}

// The FKM option reaches the harness: with the IMU attitude (0.5 deg error on a 0.87 m lever) the
// kinematic CoM, hence the raw DCM, differs from the stance-foot run.
TEST(Runner, BaseOrientationOptionChangesTheKinematics) {
  const auto spec = [](const char* source) {
    return loadScenarioString(
        std::string("duration_s: 1.5\nfkm: {base_orientation: ") + source + "}\n", "stand.yaml");
  };
  EXPECT_EQ(spec("imu").robot.base_orientation, BaseOrientation::kImu);
  EXPECT_THROW(spec("gyro"), ScenarioError);
  const RunResult foot = runScenario(spec("stance_foot"), options());
  const RunResult imu = runScenario(spec("imu"), options());
  EXPECT_NE(foot.summary.metrics.at("dcm_raw_rmse_m"), imu.summary.metrics.at("dcm_raw_rmse_m"));
}

// An IMU dropout reaches the estimator as missing samples (its status says so) and the run goes on.
TEST(Runner, FaultsReachTheSensorStream) {
  const ScenarioSpec spec = loadScenarioString(
      "duration_s: 1.5\nsensors: {faults: [{type: imu_dropout, start_s: 1.0, duration_s: 0.05}]}\n",
      "dropout.yaml");
  ow::sim::HarnessConfig c = toHarnessConfig(spec, kRepo);
  ASSERT_EQ(c.faults.size(), 1u);
  c.duration = 1.2;
  ow::sim::Harness h(c);
  std::uint32_t during = 0, before = 0;
  h.run([&](const ow::sim::StepRecord& r) {
    if (r.t >= 1.0 && r.t < 1.05) during |= r.real_status;
    if (r.t >= 0.9 && r.t < 1.0) before |= r.real_status;
  });
  EXPECT_NE(during, before);  // the estimator reported the rejected IMU samples
}

TEST(Sweep, GridAndMonteCarloPointsAndShards) {
  SweepPlan plan;
  plan.grid.push_back(parseGridAxis("seed=1..3"));
  plan.grid.push_back(parseGridAxis("pushes[0].impulse_ns=[[10,0,0],[20,0,0]]"));
  plan.uniform.push_back(parseUniformAxis("controller.dcm_gain=1:5"));
  plan.samples = 2;
  const auto points = sweepPoints(plan);
  ASSERT_EQ(points.size(), 3u * 2u * 2u);
  EXPECT_EQ(points[0][0], "seed=1");
  EXPECT_EQ(points[0][1], "pushes[0].impulse_ns=[10, 0, 0]");
  EXPECT_EQ(points[2][1], "pushes[0].impulse_ns=[20, 0, 0]");  // last grid axis varies fastest
  // draw s is the same for every grid point, and depends on nothing else
  EXPECT_EQ(points[0][2], points[4][2]);
  EXPECT_NE(points[0][2], points[1][2]);
  // shards partition the points
  std::set<std::size_t> seen;
  for (int i = 0; i < 5; ++i) {
    const Shard s = parseShard(std::to_string(i) + "/5");
    for (std::size_t p = 0; p < points.size(); ++p) {
      if (s.owns(p)) {
        EXPECT_TRUE(seen.insert(p).second);
      }
    }
  }
  EXPECT_EQ(seen.size(), points.size());
  EXPECT_THROW(parseShard("5/5"), std::invalid_argument);
  EXPECT_THROW(parseGridAxis("seed=[]"), ScenarioError);
  EXPECT_THROW(parseUniformAxis("seed=3:1"), ScenarioError);
  // every point is a valid override
  for (const auto& p : points) EXPECT_NO_THROW(loadScenarioString(kShortPush, "s.yaml", p));
}

TEST(Sweep, ParallelForRunsEveryIndexOnceAndRethrows) {
  std::vector<int> hits(50, 0);
  parallelFor(hits.size(), 3, [&](std::size_t i) { ++hits[i]; });
  for (int h : hits) EXPECT_EQ(h, 1);
  EXPECT_THROW(parallelFor(10, 2,
                           [](std::size_t i) {
                             if (i == 3) throw std::runtime_error("boom");
                           }),
               std::runtime_error);
}

// Bisection brackets the limit: the recovered impulse was tried and did not fall, the failed one
// fell, and they are within the resolution; the LIPM limit is of the same size (the simulated
// humanoid recovers 0.9-1.1x the point-mass bound, docs/scenarios.md).
TEST(Sweep, CapturabilityBisectionBracketsTheLimit) {
  const ScenarioSpec spec = loadScenarioString(R"(
duration_s: 2.5
pushes: [{start_s: 0.8, duration_s: 0.1, impulse_ns: [10, 0, 0]}]
sweep: {min_ns: 20, max_ns: 60, resolution_ns: 2}
)",
                                               "cap.yaml");
  const CapturabilityResult r =
      bisectRecoverableImpulse(spec, Eigen::Vector3d::UnitX(), "forward", options());
  EXPECT_LE(r.failed_ns - r.recovered_ns, 2.0);
  EXPECT_GT(r.recovered_ns, 20.0);
  EXPECT_LT(r.failed_ns, 60.0);
  // 0.7-1.3: a generous band around the measured 1.04 ratio; a wrong mass, ω or polygon is off by
  // far more
  EXPECT_GT(r.recovered_ns / r.lipm_limit_ns, 0.7);
  EXPECT_LT(r.recovered_ns / r.lipm_limit_ns, 1.3);
  const nlohmann::json j = nlohmann::json::parse(capturabilityJsonLine(spec, r));
  EXPECT_EQ(j["direction_label"], "forward");
}

// A tick without a true CoP during a push (no contact force for one tick) used to void the push's
// LIPM jump reference: balancer_raw_dcm seed 2 reported lipm_dcm_jump_error_rel null. The last CoP
// is held over such ticks; the push is left out only beyond 10 % of its ticks, and counted.
TEST(Runner, LipmJumpHoldsTheCopOverATickWithoutContact) {
  const ScenarioSpec spec =
      loadScenarioFile(kRepo / "scenarios" / "balancer_raw_dcm.yaml", {"seed=2"});
  const RunResult r = runScenario(spec, options());
  ASSERT_EQ(r.simulated_jumps.size(), 1u);
  EXPECT_EQ(r.summary.metrics.at("lipm_pushes_skipped"), 0.0);
  // the same size of error as seeds 1 and 3 (0.144, 0.144): the held CoP changes little
  EXPECT_GT(r.summary.metrics.at("lipm_dcm_jump_error_rel"), 0.08);
  EXPECT_LT(r.summary.metrics.at("lipm_dcm_jump_error_rel"), 0.2);
}

TEST(Runner, APushStillActingAtTheEndIsCountedAsSkipped) {
  const ScenarioSpec spec = loadScenarioString(R"(
name: late_push
duration_s: 1.5
pushes:
  - {start_s: 0.5, duration_s: 0.1, impulse_ns: [10, 0, 0]}
  - {start_s: 1.45, duration_s: 0.2, impulse_ns: [10, 0, 0]}
)",
                                               "late_push.yaml");
  const RunResult r = runScenario(spec, options());
  EXPECT_EQ(r.simulated_jumps.size(), 1u);
  EXPECT_EQ(r.summary.metrics.at("lipm_pushes_skipped"), 1.0);
  EXPECT_TRUE(std::isfinite(r.summary.metrics.at("lipm_dcm_jump_error_rel")));
}

namespace {

/// The columns `names` of a CSV file (timeseries.csv, footsteps.csv), by name, as text.
std::map<std::string, std::vector<std::string>> readCells(const fs::path& path,
                                                          const std::vector<std::string>& names) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::stringstream ss(line); std::getline(ss, line, ',');) header.push_back(line);
  std::map<std::string, std::vector<std::string>> out;
  std::vector<int> index;
  for (const std::string& n : names) {
    const auto it = std::find(header.begin(), header.end(), n);
    EXPECT_NE(it, header.end()) << n;
    index.push_back(static_cast<int>(it - header.begin()));
  }
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    for (std::size_t c = 0; c < names.size(); ++c) {
      out[names[c]].push_back(cells.at(static_cast<std::size_t>(index[c])));
    }
  }
  return out;
}

/// The numeric columns `names` of a CSV file, by name ("nan" is NaN).
std::map<std::string, std::vector<double>> readColumns(const fs::path& path,
                                                       const std::vector<std::string>& names) {
  std::map<std::string, std::vector<double>> out;
  for (const auto& [name, cells] : readCells(path, names)) {
    for (const std::string& c : cells) out[name].push_back(std::stod(c));
  }
  return out;
}

}  // namespace

// The gait metrics of the shipped walk in place: every one a number, plausible, and the single
// support and whole-walk DCM RMS recomputed from timeseries.csv with the phases from the footsteps'
// own timing (double support, then single support, per footstep, from walk.start_s)
TEST(Runner, WalkInPlaceReportsTheGaitMetricsTheTimeseriesGives) {
  const fs::path out = tempDir("walk");
  const ScenarioSpec spec = loadScenarioFile(kRepo / "scenarios" / "walk_in_place.yaml");
  ASSERT_TRUE(spec.walk.has_value());
  const RunResult r = runScenario(spec, options(out));
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  const nlohmann::json& m = j["metrics"];
  ASSERT_EQ(m["fell"], false);
  for (const MetricInfo& info : metricCatalog()) {
    if (info.name.rfind("walk_", 0) == 0) {
      EXPECT_TRUE(m[info.name].is_number()) << info.name;
    }
  }
  const std::vector<ow::walking::Footstep> steps =
      spec.walk->generator.generate(ow::walking::Stance{});
  EXPECT_EQ(m["walk_steps_missed"], 0.0);
  EXPECT_EQ(j["walk"]["footsteps_planned"], steps.size());
  EXPECT_EQ(m["walk_touchdowns_missed"], 0.0);
  EXPECT_EQ(j["walk"]["touchdowns"], steps.size());
  // plausible: errors of mm to cm, a slip of millimetres (seed 1: 14.5 mm since the feedback is
  // relative to the feet, 4 mm before; 32 seeds: mean 8.1, worst 26 mm), the landing error's
  // mean below its max
  for (const char* k : {"walk_dcm_est_rmse_m", "walk_dcm_est_rmse_ds_m", "walk_dcm_est_rmse_ss_m",
                        "walk_dcm_est_rmse_touchdown_m", "walk_dcm_lpf_rmse_m",
                        "walk_com_est_rmse_ss_m", "walk_dcm_real_vs_cmd_rmse_m"}) {
    EXPECT_GT(m[k].get<double>(), 1e-4) << k;
    EXPECT_LT(m[k].get<double>(), 0.1) << k;
  }
  EXPECT_GT(m["walk_comvel_est_rmse_mps"].get<double>(), 1e-4);
  EXPECT_LT(m["walk_comvel_est_rmse_mps"].get<double>(), 0.5);
  EXPECT_GE(m["walk_foot_slip_max_m"].get<double>(), 0.0);
  EXPECT_LT(m["walk_foot_slip_max_m"].get<double>(), 0.03);
  EXPECT_LE(m["walk_landing_error_mean_m"].get<double>(), m["walk_landing_error_max_m"]);
  EXPECT_EQ(m["walk_landing_error_max_m"], j["walk"]["landing_error_max_m"]);
  // the phases, independently of the plan's segments
  const double start = spec.walk->start_s;
  std::vector<std::pair<double, double>> single;
  double t = start;
  for (const ow::walking::Footstep& s : steps) {
    t += s.double_support_time;
    single.emplace_back(t, t + s.step_time);
    t += s.step_time;
  }
  const double end = t + spec.walk->final_double_support_s;
  EXPECT_NEAR(j["walk"]["plan_end_s"].get<double>(), end, 1e-9);
  const auto c = readColumns(out / "timeseries.csv",
                             {"t", "dcm_true_x", "dcm_true_y", "dcm_est_x", "dcm_est_y"});
  double sum_ss = 0.0, sum_all = 0.0;
  std::size_t n_ss = 0, n_all = 0;
  for (std::size_t i = 0; i < c.at("t").size(); ++i) {
    // the tick's time (1 ms steps; the CSV's 9 digits are 1e-8 s off on 10 s), and the runner's
    // convention on a boundary: it counts as after it
    const double ti = std::round(c.at("t")[i] * 1e6) / 1e6 + 1e-9;
    if (ti < std::max(start, spec.settle_s) || ti >= end) continue;
    const double ex = c.at("dcm_est_x")[i] - c.at("dcm_true_x")[i];
    const double ey = c.at("dcm_est_y")[i] - c.at("dcm_true_y")[i];
    sum_all += ex * ex + ey * ey;
    ++n_all;
    for (const auto& [a, b] : single) {
      if (ti >= a && ti < b) {
        sum_ss += ex * ex + ey * ey;
        ++n_ss;
      }
    }
  }
  ASSERT_GT(n_ss, 0u);
  const double rms_ss = std::sqrt(sum_ss / static_cast<double>(n_ss));
  const double rms_all = std::sqrt(sum_all / static_cast<double>(n_all));
  std::cout << "walk_dcm_est_rmse_ss_m " << m["walk_dcm_est_rmse_ss_m"] << " from the csv "
            << rms_ss << " (" << n_ss << " samples); whole walk " << m["walk_dcm_est_rmse_m"]
            << " / " << rms_all << "\n";
  // 1e-6: the CSV's 9 significant digits
  double single_time = 0.0;
  for (const auto& [a, b] : single) single_time += b - a;
  EXPECT_EQ(static_cast<double>(n_ss), std::round(single_time / spec.timestep_s));
  EXPECT_NEAR(m["walk_dcm_est_rmse_ss_m"].get<double>(), rms_ss, 1e-6 * rms_ss);
  EXPECT_NEAR(m["walk_dcm_est_rmse_m"].get<double>(), rms_all, 1e-6 * rms_all);
  EXPECT_EQ(r.summary.metrics.at("walk_dcm_est_rmse_ss_m"), m["walk_dcm_est_rmse_ss_m"]);
  fs::remove_all(out);
}

// footsteps.csv and the dcm_plan columns of the shipped walk in place, against what the test
// derives itself: the generator's footsteps from the stance rows, their timing from walk.start_s,
// each landing error from the landed and planned poses, the plan at rest over the last two
// footsteps' mid-point after plan_end_s; a standing run writes neither.
TEST(Runner, WalkWritesItsFootstepsAndThePlannedDcm) {
  const fs::path out = tempDir("walk_footsteps");
  const ScenarioSpec spec = loadScenarioFile(kRepo / "scenarios" / "walk_in_place.yaml");
  const RunResult r = runScenario(spec, options(out));
  const auto text = readCells(out / "footsteps.csv", {"kind", "index", "foot"});
  const auto num = readColumns(
      out / "footsteps.csv", {"lift_s", "land_s", "plan_x_m", "plan_y_m", "plan_yaw_rad", "landed",
                              "landed_x_m", "landed_y_m", "error_m", "sole_half_length_m"});
  ow::walking::Stance stance;
  ASSERT_EQ(text.at("kind").at(0), "stance");
  ASSERT_EQ(text.at("foot").at(0), "left");
  ASSERT_EQ(text.at("foot").at(1), "right");
  stance.left = {{num.at("plan_x_m")[0], num.at("plan_y_m")[0]}, num.at("plan_yaw_rad")[0]};
  stance.right = {{num.at("plan_x_m")[1], num.at("plan_y_m")[1]}, num.at("plan_yaw_rad")[1]};
  const std::vector<ow::walking::Footstep> steps = spec.walk->generator.generate(stance);
  ASSERT_EQ(text.at("kind").size(), 2 + steps.size());
  double t = spec.walk->start_s, max_error = 0.0;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const std::size_t row = 2 + k;
    EXPECT_EQ(text.at("kind")[row], "walk");
    EXPECT_EQ(text.at("index")[row], std::to_string(k));
    EXPECT_EQ(text.at("foot")[row], ow::walking::sideName(steps[k].foot));
    EXPECT_NEAR(num.at("plan_x_m")[row], steps[k].position.x(), 1e-8);
    EXPECT_NEAR(num.at("plan_y_m")[row], steps[k].position.y(), 1e-8);
    t += steps[k].double_support_time;
    EXPECT_NEAR(num.at("lift_s")[row], t, 1e-8);
    t += steps[k].step_time;
    EXPECT_NEAR(num.at("land_s")[row], t, 1e-8);
    EXPECT_EQ(num.at("landed")[row], 1.0);
    const double e = std::hypot(num.at("landed_x_m")[row] - num.at("plan_x_m")[row],
                                num.at("landed_y_m")[row] - num.at("plan_y_m")[row]);
    EXPECT_NEAR(num.at("error_m")[row], e, 1e-8);
    max_error = std::max(max_error, e);
    EXPECT_GT(num.at("sole_half_length_m")[row], 0.05);
  }
  EXPECT_NEAR(r.summary.metrics.at("walk_landing_error_max_m"), max_error, 1e-8);
  ASSERT_EQ(r.footsteps.size(), 2 + steps.size());

  // the planned DCM: every tick; held before the walk starts; at rest over the final feet after
  const auto c = readColumns(out / "timeseries.csv", {"t", "dcm_plan_x", "dcm_plan_y"});
  const double plan_end = r.summary.extra["walk"]["plan_end_s"].get<double>();
  Eigen::Vector2d last[2];
  for (const ow::walking::Footstep& f : steps) last[ow::walking::footIndex(f.foot)] = f.position;
  const Eigen::Vector2d rest = 0.5 * (last[0] + last[1]);
  std::size_t after = 0;
  for (std::size_t i = 0; i < c.at("t").size(); ++i) {
    ASSERT_TRUE(std::isfinite(c.at("dcm_plan_x")[i]) && std::isfinite(c.at("dcm_plan_y")[i])) << i;
    if (c.at("t")[i] < spec.walk->start_s - 1e-6) {
      EXPECT_EQ(c.at("dcm_plan_x")[i], c.at("dcm_plan_x")[0]);
    }
    if (c.at("t")[i] > plan_end + 1e-6) {
      EXPECT_NEAR(c.at("dcm_plan_x")[i], rest.x(), 1e-6);
      EXPECT_NEAR(c.at("dcm_plan_y")[i], rest.y(), 1e-6);
      ++after;
    }
  }
  EXPECT_GT(after, 100u);
  fs::remove_all(out);

  // standing: no footsteps.csv, no planned DCM
  const fs::path still = tempDir("stand_footsteps");
  runScenario(loadScenarioString(kShortPush, "short_push.yaml"), options(still));
  EXPECT_FALSE(fs::exists(still / "footsteps.csv"));
  const auto plan = readColumns(still / "timeseries.csv", {"dcm_plan_x"});  // (the loop's range
  // must not be a member of a temporary: it would dangle)
  ASSERT_FALSE(plan.at("dcm_plan_x").empty());
  for (const double v : plan.at("dcm_plan_x")) ASSERT_TRUE(std::isnan(v));
  fs::remove_all(still);
}

// dcm_feet_est_rmse_m recomputed tick by tick from the records: the DCM against the loaded feet,
// the robot side's foot origins for the estimate and MuJoCo's for the truth. On seed 4 of the
// large forward push the feet slip, so the leg odometry's feet drift in W by millimetres and the
// estimate's error in W grows; relative to the feet it does not.
TEST(Runner, DcmRelativeToTheFeetCancelsTheOdometryDrift) {
  const fs::path file = kRepo / "scenarios" / "push_forward_large.yaml";
  const ScenarioSpec spec = loadScenarioFile(file, {"seed=4"});
  double ss = 0.0, start_gap = -1.0, drift = 0.0;
  std::size_t n = 0;
  RunOptions o = options();
  o.on_step = [&](const ow::sim::StepRecord& r, const mjModel*, const mjData*) {
    double gap = 0.0;
    for (std::size_t i = 0; i < 2; ++i) {
      gap = std::max(gap, (r.est_feet[i] - r.true_feet[i]).head<2>().norm());
    }
    if (start_gap < 0.0) start_gap = gap;
    drift = std::max(drift, gap);
    const double load = r.foot_load[0] + r.foot_load[1];
    if (r.t < spec.settle_s || !(load > 0.0)) return;
    const double wl = r.foot_load[0] / load, wr = r.foot_load[1] / load;
    const Eigen::Vector2d s_est = wl * r.est_feet[0].head<2>() + wr * r.est_feet[1].head<2>();
    const Eigen::Vector2d s_true = wl * r.true_feet[0].head<2>() + wr * r.true_feet[1].head<2>();
    ss += ((r.est_dcm.head<2>() - s_est) - (r.truth.dcm.head<2>() - s_true)).squaredNorm();
    ++n;
  };
  const RunResult r = runScenario(spec, o);
  const double feet = r.summary.metrics.at("dcm_feet_est_rmse_m");
  EXPECT_NEAR(feet, std::sqrt(ss / static_cast<double>(n)), 1e-12);
  // a 4 s run is one minute: its per-minute series (the soak's drift check) is the whole RMS
  const auto& minutes = r.summary.extra.at("dcm_feet_est_rmse_per_minute_m");
  ASSERT_EQ(minutes.size(), 1u);
  EXPECT_NEAR(minutes[0].get<double>(), feet, 1e-12);
  const auto& w_minutes = r.summary.extra.at("dcm_est_rmse_per_minute_m");
  ASSERT_EQ(w_minutes.size(), 1u);
  EXPECT_NEAR(w_minutes[0].get<double>(), r.summary.metrics.at("dcm_est_rmse_m"), 1e-9);
  EXPECT_LT(start_gap, 1e-3);  // the anchors start where MuJoCo's feet are
  EXPECT_GT(drift, 3e-3);      // and drift once the feet slip
  EXPECT_LT(feet, 0.75 * r.summary.metrics.at("dcm_est_rmse_m"));
}

// Before: the commanded robot's leg odometry never re-anchored a landing foot, so walking 2 m
// forward its CoM and DCM stayed within 0.2 m of the start (walk_dcm_real_vs_cmd_rmse_m 1.16 m).
// Now each foot that lands is anchored where the commanded kinematics put it.
TEST(Runner, CommandedRobotWalksWithTheRealOne) {
  const fs::path file = kRepo / "scenarios" / "walk_forward.yaml";
  Eigen::Vector3d last_true = Eigen::Vector3d::Zero(), last_cmd = Eigen::Vector3d::Zero();
  RunOptions o = options();
  o.on_step = [&](const ow::sim::StepRecord& r, const mjModel*, const mjData*) {
    last_true = r.truth.dcm;
    last_cmd = r.cmd_dcm;
  };
  const RunResult r = runScenario(loadScenarioFile(file, {"seed=1"}), o);
  ASSERT_FALSE(r.sim.fell);
  EXPECT_GT(last_true.x(), 1.5);                            // it walked
  EXPECT_LT((last_cmd - last_true).head<2>().norm(), 0.3);  // 0.13 m: the landings are off the plan
  EXPECT_LT(r.summary.metrics.at("walk_dcm_real_vs_cmd_rmse_m"), 0.2);
}

// The recovery step (stepping:), seed 1 of the shipped step_push_forward: forward, the step is
// taken into its capture region and lands near it, while the same push without it falls; to the
// left, where the capture region from the far foot is empty, the step is declined and the ankles
// stand (a step there fell at 42 N s, docs/walking.md)
TEST(Runner, RecoveryStepIsTakenForwardAndDeclinedWhenNoStepCaptures) {
  const fs::path file = kRepo / "scenarios" / "step_push_forward.yaml";
  const RunResult step = runScenario(loadScenarioFile(file), options());
  EXPECT_EQ(step.summary.metrics.at("fell"), 0.0);
  EXPECT_EQ(step.summary.metrics.at("steps_taken"), 1.0);
  EXPECT_EQ(step.summary.metrics.at("step_in_capture_region"), 1.0);
  EXPECT_LT(step.summary.metrics.at("step_landing_error_m"), 0.08);
  ASSERT_EQ(step.summary.extra["recovery_steps"].size(), 1u);
  EXPECT_EQ(step.summary.extra["recovery_steps"][0]["capture_region_status"], "ok");
  // footsteps.csv's rows: the stance at the decision, the step as last chosen and where it landed
  ASSERT_EQ(step.footsteps.size(), 3u);
  const FootstepRecord& k = step.footsteps[2];
  EXPECT_EQ(k.kind, "recovery");
  EXPECT_EQ(ow::walking::sideName(k.foot),
            step.summary.extra["recovery_steps"][0]["foot"].get<std::string>());
  EXPECT_EQ(k.plan.position.x(), step.summary.extra["recovery_steps"][0]["position"][0]);
  EXPECT_TRUE(k.landed);
  EXPECT_NEAR((k.actual.position - k.plan.position).norm(),
              step.summary.metrics.at("step_landing_error_m"), 1e-12);
  const ScenarioSpec stepping = loadScenarioFile(file);
  const double decided = step.summary.extra["recovery_steps"][0]["decided_s"].get<double>();
  EXPECT_NEAR(k.lift_s, decided + stepping.stepping->weight_shift_time, 1e-9);
  EXPECT_NEAR(k.land_s, k.lift_s + stepping.stepping->swing_time, 1e-9);
  EXPECT_GE(k.landed_s, k.land_s - 0.1);
  const RunResult ankles = runScenario(loadScenarioFile(file, {"stepping=null"}), options());
  EXPECT_EQ(ankles.summary.metrics.at("fell"), 1.0);
  const auto taken = ankles.summary.metrics.find("steps_taken");
  EXPECT_TRUE(taken == ankles.summary.metrics.end() || std::isnan(taken->second));

  const RunResult left =
      runScenario(loadScenarioFile(file, {"pushes[0].impulse_ns=[0,42,0]"}), options());
  EXPECT_EQ(left.summary.metrics.at("fell"), 0.0);
  EXPECT_EQ(left.summary.metrics.at("steps_taken"), 0.0);
  EXPECT_EQ(left.summary.extra["recovery_declined"]["status"], "out_of_reach");
}

// The scenario runner: ScenarioSpec → ow::sim::Harness run → metrics against the ground truth for
// three DCMs from the same sensor stream (the CoMM estimate, the raw kinematic DCM and the low-pass
// baseline of OpenWalker's released CoM module), the LIPM DCM-jump check, expectations, and the
// run's files (timeseries.csv, summary.json) written atomically. docs/scenarios.md defines every
// metric and column.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "ow/scenarios/footstep_log.hpp"
#include "ow/scenarios/metrics.hpp"
#include "ow/scenarios/outputs.hpp"
#include "ow/scenarios/recovery.hpp"
#include "ow/scenarios/scenario_spec.hpp"
#include "ow/sim/harness.hpp"

namespace ow::scenarios {

/// The simulation itself failed (a MuJoCo warning: instability, contact overflow …); a fall is
/// not an error but the metric `fell`.
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// How to run a scenario.
struct RunOptions {
  /// repository root: relative model paths resolve against it (after the scenario's folder)
  std::filesystem::path repo_root;
  /// folder for timeseries.csv and summary.json; empty = write nothing. Created only once the
  /// scenario has been checked against the model, so a malformed scenario leaves no folder.
  std::filesystem::path out_dir;
  /// write timeseries.csv too (summary.json is always written when out_dir is set)
  bool write_timeseries = true;
  /// called now and then with the fraction of simulated time done (0 … 1); may be empty
  std::function<void(double)> progress;
  /// called once before the first tick with the simulated model, its initial state (qpos at
  /// t = 0) and the MJCF text it was compiled from (ow::sim::World::modelText), e.g. to record a
  /// trajectory for rendering; may be empty
  std::function<void(const mjModel*, const mjData*, const std::string& model_text)> on_start;
  /// called after every tick with its record (the state at r.t) and the simulated model and data:
  /// the derived fields (xpos, xmat, subtree_com …) still describe r.t, qpos and qvel are already
  /// integrated to r.t + dt; may be empty
  std::function<void(const ow::sim::StepRecord&, const mjModel*, const mjData*)> on_step;
  /// called after every tick with its timeseries.csv row (full precision), whether or not a file
  /// is written, e.g. to keep the time series in memory; may be empty
  std::function<void(const TimeseriesRow&)> on_row;
};

/// What one run measured.
struct RunResult {
  /// summary.json's content: scenario, seed, model, metrics, expectations, extra fields
  Summary summary;
  /// the harness's own summary (steps, fall time, CoM drift)
  ow::sim::RunSummary sim;
  /// per push: simulated and analytic LIPM DCM jump (x, y, 0 in W, m)
  Vec3Series simulated_jumps;
  Vec3Series lipm_jumps;
  /// per push: the centroidal (rigid body pivoting on the CoP) DCM jump (x, y, 0 in W, m)
  Vec3Series centroidal_jumps;
  /// true DCM just before the first push (W, m) and the support polygon at that time (W, m)
  Eigen::Vector3d dcm_before_push = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector2d> support_polygon;
  /// total mass of the simulated robot (kg) and ω = 1/b (1/s) of its LIPM
  double mass = 0.0;
  double omega = 0.0;
  /// per sensor fault (spec order): its recovery (metric recovery_time_s = the worst)
  std::vector<RecoveryResult> recoveries;
  /// wall-clock time of the run (s)
  double wall_time_s = 0.0;
  /// footsteps.csv's rows (empty for a run that neither walks nor took a recovery step)
  std::vector<FootstepRecord> footsteps;

  /// true iff every expectation passed
  bool allPassed() const { return ow::scenarios::allPassed(summary.expectations); }
};

/// The harness configuration of `spec`: sensors with their overrides, faults, controller,
/// estimator, pushes, FKM base orientation, the robot-side model (URDF generated from the MJCF,
/// with model_mismatch applied). Throws ScenarioError for a model that is missing or that the
/// scenario does not fit (unknown link in model_mismatch …).
ow::sim::HarnessConfig toHarnessConfig(const ScenarioSpec& spec,
                                       const std::filesystem::path& repo_root);

/// Runs `spec` once: builds the harness (ScenarioError naming the scenario if the model rejects
/// it: unknown body, joint, keyframe), simulates, computes every metric and evaluates the
/// expectations; writes the files when options.out_dir is set. Throws SimulationError on a MuJoCo
/// warning (and leaves no complete file behind). Thread-safe: runs in parallel threads share
/// nothing but a lock around model loading.
RunResult runScenario(const ScenarioSpec& spec, const RunOptions& options);

/// Name, value, unit lines of a run's metrics and its expectations, as `owcomm run` prints them.
std::string formatRunReport(const RunResult& result);

}  // namespace ow::scenarios

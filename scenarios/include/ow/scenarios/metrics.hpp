// Metrics of a run: pure functions over uniformly sampled time series (no MuJoCo). The DCM's
// errors are horizontal: the distance in the world x-y plane between a signal and the true DCM;
// the CoM's are 3-D and vertical. RMS, max and lag use the samples with t >= settle_s only, so
// the estimator's start-up transient is not counted. docs/scenarios.md defines every metric in
// summary.json.
#pragma once

#include <Eigen/Core>

#include <limits>
#include <map>
#include <string>
#include <vector>

#include "ow/scenarios/scenario_spec.hpp"

namespace ow::scenarios {

/// A 3-D signal, one sample per control tick, in the world frame W.
using Vec3Series = std::vector<Eigen::Vector3d>;

/// Metric name → value; booleans as 0/1, "not computed" as NaN.
using MetricValues = std::map<std::string, double>;

/// One entry of the metric catalogue: the summary.json keys an expect: block may name.
struct MetricInfo {
  std::string name;
  /// unit or "bool" / "1" (dimensionless)
  std::string unit;
  bool is_bool = false;
  /// one sentence for docs and reports
  std::string description;
};

/// Every metric summary.json carries (null when a run did not compute it), in output order.
const std::vector<MetricInfo>& metricCatalog();

/// RMS over samples with t >= settle_s of the horizontal distance ‖(signal − truth)_xy‖ (m);
/// NaN if no sample qualifies; throws std::invalid_argument if the sizes differ.
double horizontalErrorRms(const std::vector<double>& t, const Vec3Series& signal,
                          const Vec3Series& truth, double settle_s);

/// Maximum over samples with t >= settle_s of ‖(signal − truth)_xy‖ (m); NaN if none qualifies.
double horizontalErrorMax(const std::vector<double>& t, const Vec3Series& signal,
                          const Vec3Series& truth, double settle_s);

/// RMS over samples with t >= settle_s of the 3-D distance ‖signal − truth‖ (the CoM's position
/// in m, its velocity in m/s); NaN if no sample qualifies; throws std::invalid_argument if the
/// sizes differ.
double errorRms(const std::vector<double>& t, const Vec3Series& signal, const Vec3Series& truth,
                double settle_s);

/// RMS over samples with t >= settle_s of the vertical error (signal − truth)_z; NaN if no sample
/// qualifies; throws std::invalid_argument if the sizes differ.
double verticalErrorRms(const std::vector<double>& t, const Vec3Series& signal,
                        const Vec3Series& truth, double settle_s);

/// Result of a lag search.
struct LagResult {
  /// delay of the signal behind the truth (s): signal(t) ≈ truth(t − lag_s); positive = late
  double lag_s = 0.0;
  /// horizontal RMS difference between signal(t) and truth(t − lag) at the best integer shift (m)
  double rms_at_lag_m = 0.0;
  /// the best integer shift (samples) before refinement
  int shift_samples = 0;
};

/// The time shift within ±max_lag_s that minimizes the horizontal RMS difference between
/// signal(t) and truth(t − lag) over a fixed window (t >= settle_s + max_lag_s and
/// t <= t_end − max_lag_s, the same samples for every shift), refined below one sample by a
/// parabola through the mean-square differences at the best shift and its neighbours (skipped at
/// the edge of the range). `t` must be uniformly sampled (throws std::invalid_argument otherwise);
/// NaN lag if the window is empty.
LagResult estimateLag(const std::vector<double>& t, const Vec3Series& signal,
                      const Vec3Series& truth, double settle_s, double max_lag_s = 0.1,
                      bool subsample = true);

/// The lag of estimateLag from the mean-square differences ms[k + max_shift] of the integer
/// shifts k in [−max_shift, max_shift] at sampling step dt (s): the best shift, refined by the
/// parabola unless `subsample` is false or the best shift is at the edge.
LagResult lagFromMeanSquares(const std::vector<double>& ms, int max_shift, double dt,
                             bool subsample);

/// Mean over pushes of ‖Δξ_sim − Δξ_lipm‖_xy / ‖Δξ_lipm‖_xy: the relative error of the analytic
/// LIPM DCM jump (Δξ = J / (m ω) per push) against the simulated true jump (1); pushes whose
/// analytic horizontal jump is below 1e-12 m are skipped; NaN if no push remains; throws
/// std::invalid_argument if the sizes differ.
double lipmDcmJumpErrorRel(const Vec3Series& simulated_jumps, const Vec3Series& lipm_jumps);
/// The same for any reference's jumps (the centroidal one of centroidal.hpp); NaN also when a
/// reference is not finite (a push with no reference never passes silently).
double dcmJumpErrorRel(const Vec3Series& simulated_jumps, const Vec3Series& reference_jumps);

/// Outcome of one expectation.
struct ExpectationResult {
  std::string metric;
  ExpectOp op = ExpectOp::kMax;
  double threshold = 0.0;
  /// the metric's value; NaN if the run did not compute it (then pass is false)
  double value = 0.0;
  bool pass = false;
};

/// Checks each expectation against `values`, in order; a mean bound (kMeanMax, kMeanMin) is
/// compared with the value as given (the mean of one seed is its value).
std::vector<ExpectationResult> evaluateExpectations(const std::vector<Expectation>& expectations,
                                                    const MetricValues& values);

/// The expectations a single run gates: all but the mean bounds over seeds (isMeanOp).
std::vector<Expectation> perRunExpectations(const std::vector<Expectation>& expectations);

/// One expectation over the seeds of a check.
struct SeedGate {
  /// the seed furthest on the failing side (a seed that did not compute the metric first)
  ExpectationResult worst;
  /// mean of the seeds' values (NaN if one did not compute it)
  double mean = std::numeric_limits<double>::quiet_NaN();
  int seeds = 0;
  /// seeds whose own value fails the threshold (for a mean bound: information only)
  int failed_seeds = 0;
  /// the gate holds: every seed (kMax, kMin, kEquals), or the mean (kMeanMax, kMeanMin)
  bool pass = false;
};

/// The gate of one expectation from its results on each seed (the same expectation, evaluated by
/// evaluateExpectations on each seed's metrics); pass is false for no seeds.
SeedGate gateOverSeeds(const std::vector<ExpectationResult>& per_seed);

/// True iff every result passed (true for none).
bool allPassed(const std::vector<ExpectationResult>& results);

}  // namespace ow::scenarios

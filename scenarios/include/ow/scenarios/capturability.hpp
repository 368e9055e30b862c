// Capturability sweep: the largest impulse of one push that the balancer recovers (the robot does
// not fall within the scenario's duration), found by bisection in simulation, per direction, next
// to the analytic LIPM ankle-strategy limit (L10 of docs/lipm.md) for the support polygon and the
// DCM the simulated robot has just before the push.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "ow/scenarios/runner.hpp"
#include "ow/scenarios/scenario_spec.hpp"

namespace ow::scenarios {

/// Bisection result for one direction.
struct CapturabilityResult {
  /// label ("forward", … or "custom") and unit direction of the impulse in W
  std::string label;
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
  /// largest impulse magnitude found recovered, smallest found failed (N·s); failed is NaN when
  /// even max_ns was recovered
  double recovered_ns = 0.0;
  double failed_ns = 0.0;
  /// trials: (impulse magnitude N·s, recovered)
  std::vector<std::pair<double, bool>> trials;
  /// analytic LIPM limits for this push (N·s): finite push of the scenario's duration (L10) and
  /// an instantaneous impulse (T = 0); NaN if the initial DCM is outside the polygon
  double lipm_limit_ns = 0.0;
  double lipm_impulse_limit_ns = 0.0;
  /// the true DCM before the push (W, m), the support polygon (W, m), mass (kg), ω (1/s)
  Eigen::Vector3d dcm0 = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector2d> support_polygon;
  double mass = 0.0;
  double omega = 0.0;
};

/// The bracket of a bisection: `lo` passed, `hi` failed.
struct Bracket {
  double lo = 0.0;
  double hi = 0.0;
};

/// most halvings of a bisection: 2⁻⁵² of the range is its double precision
inline constexpr int kMaxBisectionSteps = 52;

/// Halvings that narrow a bracket of width `range` to at most `resolution`:
/// ⌈log₂(range / resolution)⌉, 0 if it is narrow enough already, at most kMaxBisectionSteps.
int bisectionSteps(double range, double resolution);

/// Bisects [lo, hi], `lo` assumed to pass and `hi` to fail, with `passes(x)` until the bracket is
/// at most `resolution` wide, in at most bisectionSteps(hi - lo, resolution) calls (so any
/// resolution > 0 ends, 1e-300 included); returns the last bracket.
Bracket bisect(double lo, double hi, double resolution, const std::function<bool(double)>& passes);

/// The four horizontal directions forward (+x), backward, left (+y), right, labelled.
std::vector<std::pair<std::string, Eigen::Vector3d>> cardinalDirections();

/// Bisects spec.sweep (or the defaults of SweepSpec when absent) along `direction` (unit, W): the
/// push spec.sweep->push gets impulse J·direction; min_ns is assumed recovered, max_ns is tried
/// first; stops when the bracket is at most resolution_ns wide (bisect()). Runs write no files.
/// Throws ScenarioError if the scenario has no push, SimulationError on a MuJoCo warning.
CapturabilityResult bisectRecoverableImpulse(const ScenarioSpec& spec,
                                             const Eigen::Vector3d& direction,
                                             const std::string& label, const RunOptions& options);

/// The JSON line of a result (one object, no newline): the keys of `head` (a JSON object: the
/// sweep's sweepLineHead()), then the result's.
std::string capturabilityJsonLine(
    const ScenarioSpec& spec, const CapturabilityResult& r,
    const nlohmann::ordered_json& head = nlohmann::ordered_json::object());

/// The table: direction, simulated limit, LIPM limits, ratio, trials.
std::string formatCapturabilityTable(const std::vector<CapturabilityResult>& results);

}  // namespace ow::scenarios

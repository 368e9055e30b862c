#include "ow/scenarios/capturability.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "ow/scenarios/lipm.hpp"
#include "ow/scenarios/outputs.hpp"
#include "ow/scenarios/scenario_loader.hpp"

namespace ow::scenarios {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

nlohmann::ordered_json number(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr);
}

}  // namespace

int bisectionSteps(double range, double resolution) {
  if (!(range > resolution)) return 0;
  // ⌈log₂(range / resolution)⌉ halvings reach the resolution; beyond 52 the bracket would be
  // narrower than the range's double precision (and adjacent doubles have no midpoint)
  const double steps = std::ceil(std::log2(range / resolution));
  return steps < kMaxBisectionSteps ? static_cast<int>(steps) : kMaxBisectionSteps;
}

Bracket bisect(double lo, double hi, double resolution, const std::function<bool(double)>& passes) {
  const int steps = bisectionSteps(hi - lo, resolution);
  for (int i = 0; i < steps; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (!(mid > lo && mid < hi)) break;  // lo and hi are adjacent doubles
    (passes(mid) ? lo : hi) = mid;
  }
  return {lo, hi};
}

std::vector<std::pair<std::string, Eigen::Vector3d>> cardinalDirections() {
  return {{"forward", Eigen::Vector3d::UnitX()},
          {"backward", -Eigen::Vector3d::UnitX()},
          {"left", Eigen::Vector3d::UnitY()},
          {"right", -Eigen::Vector3d::UnitY()}};
}

CapturabilityResult bisectRecoverableImpulse(const ScenarioSpec& spec,
                                             const Eigen::Vector3d& direction,
                                             const std::string& label, const RunOptions& options) {
  const SweepSpec sweep = spec.sweep.value_or(SweepSpec{});
  if (spec.pushes.empty() || static_cast<std::size_t>(sweep.push) >= spec.pushes.size()) {
    throw ScenarioError((spec.source_path.empty() ? spec.name : spec.source_path.string()) +
                        ": sweep.push: expected an index into pushes, got " +
                        std::to_string(sweep.push) + " with " + std::to_string(spec.pushes.size()) +
                        " pushes");
  }
  CapturabilityResult r;
  r.label = label;
  r.direction = direction.normalized();
  RunOptions quiet = options;
  quiet.out_dir.clear();
  quiet.progress = {};

  // one trial: the scenario with the swept push's impulse set, recovered = did not fall
  std::optional<RunResult> first;
  const auto trial = [&](double magnitude) {
    ScenarioSpec s = spec;
    s.sweep.reset();
    s.expect.clear();
    setImpulse(s.pushes[static_cast<std::size_t>(sweep.push)], magnitude * r.direction);
    RunResult run = runScenario(s, quiet);
    const bool recovered = !run.sim.fell;
    r.trials.emplace_back(magnitude, recovered);
    if (!first) first = std::move(run);
    return recovered;
  };

  double lo = sweep.min_ns, hi = sweep.max_ns;
  if (trial(hi)) {
    r.recovered_ns = hi;
    r.failed_ns = kNaN;
  } else {
    const Bracket b = bisect(lo, hi, sweep.resolution_ns, trial);
    r.recovered_ns = b.lo;
    r.failed_ns = b.hi;
  }

  // the analytic limit from the state just before the push (identical in every trial)
  r.dcm0 = first->dcm_before_push;
  r.support_polygon = first->support_polygon;
  r.mass = first->mass;
  r.omega = first->omega;
  r.lipm_limit_ns = r.lipm_impulse_limit_ns = kNaN;
  if (r.support_polygon.size() >= 3) {
    const ow::lipm::ConvexPolygon polygon(r.support_polygon);
    const Eigen::Vector2d d = r.direction.head<2>().normalized();
    const double duration = spec.pushes[static_cast<std::size_t>(sweep.push)].duration;
    if (const auto j =
            ow::lipm::recoverableImpulse(polygon, r.dcm0.head<2>(), d, r.mass, r.omega, duration)) {
      r.lipm_limit_ns = *j;
    }
    if (const auto j =
            ow::lipm::recoverableImpulse(polygon, r.dcm0.head<2>(), d, r.mass, r.omega, 0.0)) {
      r.lipm_impulse_limit_ns = *j;
    }
  }
  return r;
}

std::string capturabilityJsonLine(const ScenarioSpec& spec, const CapturabilityResult& r,
                                  const nlohmann::ordered_json& head) {
  nlohmann::ordered_json trials = nlohmann::ordered_json::array();
  for (const auto& [j, ok] : r.trials) trials.push_back({{"impulse_ns", j}, {"recovered", ok}});
  nlohmann::ordered_json polygon = nlohmann::ordered_json::array();
  for (const Eigen::Vector2d& v : r.support_polygon) polygon.push_back({v.x(), v.y()});
  const nlohmann::ordered_json result = {
      {"scenario", spec.name},
      {"seed", spec.seed},
      {"direction_label", r.label},
      {"direction", {r.direction.x(), r.direction.y(), r.direction.z()}},
      {"max_recovered_impulse_ns", r.recovered_ns},
      {"min_failed_impulse_ns", number(r.failed_ns)},
      {"lipm_limit_ns", number(r.lipm_limit_ns)},
      {"lipm_impulse_limit_ns", number(r.lipm_impulse_limit_ns)},
      {"dcm0_m", {r.dcm0.x(), r.dcm0.y()}},
      {"support_polygon_m", polygon},
      {"mass_kg", r.mass},
      {"omega_per_s", r.omega},
      {"trials", trials},
  };
  nlohmann::ordered_json line = head;
  for (const auto& [key, value] : result.items()) line[key] = value;
  return jsonText(line);
}

std::string formatCapturabilityTable(const std::vector<CapturabilityResult>& results) {
  std::ostringstream out;
  char line[256];
  std::snprintf(line, sizeof(line), "%-10s %12s %12s %12s %12s %8s %7s\n", "direction", "sim (N s)",
                "fails at", "LIPM T (N s)", "LIPM 0 (N s)", "sim/LIPM", "trials");
  out << line;
  for (const CapturabilityResult& r : results) {
    std::snprintf(line, sizeof(line), "%-10s %12.2f %12.2f %12.2f %12.2f %8.2f %7zu\n",
                  r.label.c_str(), r.recovered_ns, r.failed_ns, r.lipm_limit_ns,
                  r.lipm_impulse_limit_ns, r.recovered_ns / r.lipm_limit_ns, r.trials.size());
    out << line;
  }
  return out.str();
}

}  // namespace ow::scenarios

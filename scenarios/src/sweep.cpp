#include "ow/scenarios/sweep.hpp"

#include "ow/scenarios/runner.hpp"
#include "ow/scenarios/scenario_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "ow/scenarios/scenario_loader.hpp"
#include "ow/sim/sensors/rng.hpp"

namespace ow::scenarios {
namespace {

/// "KEY=VALUE" → {KEY, VALUE}; KEY is checked by parseOverride.
std::pair<std::string, std::string> splitAxis(const std::string& text, const std::string& option) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size()) {
    throw ScenarioError("<" + option + " " + text + ">:1:1: expected KEY.PATH=VALUES, got '" +
                        text + "'");
  }
  parseOverride(text);  // the key path must be valid
  return {text.substr(0, eq), text.substr(eq + 1)};
}

bool parseInteger(const std::string& s, long long& out) {
  try {
    std::size_t used = 0;
    out = std::stoll(s, &used);
    return used == s.size();
  } catch (const std::exception&) {
    return false;
  }
}

bool parseDouble(const std::string& s, double& out) {
  try {
    std::size_t used = 0;
    out = std::stod(s, &used);
    return used == s.size() && std::isfinite(out);
  } catch (const std::exception&) {
    return false;
  }
}

std::string formatDouble(double x) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.9g", x);
  return buf;
}

}  // namespace

GridAxis parseGridAxis(const std::string& text) {
  const auto [path, values] = splitAxis(text, "--grid");
  GridAxis axis{path, {}};
  const std::string where = "<--grid " + text + ">:1:" + std::to_string(path.size() + 2) + ": ";
  // integer range A..B
  if (const auto dots = values.find(".."); dots != std::string::npos && values.front() != '[') {
    long long a = 0, b = 0;
    if (!parseInteger(values.substr(0, dots), a) || !parseInteger(values.substr(dots + 2), b) ||
        b < a || b - a > 1000000) {
      throw ScenarioError(where + path + ": expected a range A..B of integers with A <= B, got " +
                          values);
    }
    for (long long i = a; i <= b; ++i) axis.values.push_back(std::to_string(i));
    return axis;
  }
  // a YAML flow sequence; each element re-emitted as flow YAML for its --set override
  YAML::Node node;
  try {
    node = YAML::Load(values);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(where + path + ": expected a YAML sequence [v1, v2, ...], got " + e.msg);
  }
  if (!node.IsSequence() || node.size() == 0) {
    throw ScenarioError(where + path + ": expected a non-empty YAML sequence [v1, v2, ...], got " +
                        values);
  }
  for (const YAML::Node& v : node) {
    YAML::Emitter e;
    e.SetSeqFormat(YAML::Flow);
    e.SetMapFormat(YAML::Flow);
    e << v;
    axis.values.emplace_back(e.c_str());
  }
  return axis;
}

UniformAxis parseUniformAxis(const std::string& text) {
  const auto [path, range] = splitAxis(text, "--uniform");
  const auto colon = range.find(':');
  UniformAxis axis{path, 0.0, 0.0};
  if (colon == std::string::npos || !parseDouble(range.substr(0, colon), axis.low) ||
      !parseDouble(range.substr(colon + 1), axis.high) || axis.high < axis.low) {
    throw ScenarioError("<--uniform " + text + ">:1:" + std::to_string(path.size() + 2) + ": " +
                        path + ": expected LOW:HIGH with LOW <= HIGH, got " + range);
  }
  return axis;
}

std::vector<std::vector<std::string>> sweepPoints(const SweepPlan& plan) {
  // grid: cartesian product, last axis fastest
  std::vector<std::vector<std::string>> grid{{}};
  for (const GridAxis& axis : plan.grid) {
    std::vector<std::vector<std::string>> next;
    for (const auto& point : grid) {
      for (const std::string& v : axis.values) {
        next.push_back(point);
        next.back().push_back(axis.path + "=" + v);
      }
    }
    grid = std::move(next);
  }
  if (plan.uniform.empty()) return grid;
  // Monte Carlo: draw s of every axis from its own stream, the same for every grid point
  std::vector<std::vector<std::string>> points;
  for (const auto& point : grid) {
    for (int s = 0; s < std::max(plan.samples, 1); ++s) {
      ow::sim::Rng rng(ow::sim::streamSeed(plan.seed, "sweep", static_cast<std::uint64_t>(s)));
      points.push_back(point);
      for (const UniformAxis& axis : plan.uniform) {
        const double x = axis.low + (axis.high - axis.low) * rng.uniform();
        points.back().push_back(axis.path + "=" + formatDouble(x));
      }
    }
  }
  return points;
}

Shard parseShard(const std::string& text) {
  const auto slash = text.find('/');
  long long i = -1, n = 0;
  if (slash == std::string::npos || !parseInteger(text.substr(0, slash), i) ||
      !parseInteger(text.substr(slash + 1), n) || n < 1 || i < 0 || i >= n || n > 1000000) {
    throw std::invalid_argument("--shard: expected i/N with 0 <= i < N, got '" + text + "'");
  }
  return Shard{static_cast<int>(i), static_cast<int>(n)};
}

std::string sweepId(const SweepIdentity& identity) {
  nlohmann::ordered_json grid = nlohmann::ordered_json::array();
  for (const GridAxis& a : identity.plan.grid) grid.push_back({a.path, a.values});
  nlohmann::ordered_json uniform = nlohmann::ordered_json::array();
  for (const UniformAxis& a : identity.plan.uniform) uniform.push_back({a.path, a.low, a.high});
  const bool monte_carlo = !identity.plan.uniform.empty();
  // the canonical text: fixed key order, no whitespace; samples and seed only where they count
  const nlohmann::ordered_json canonical = {
      {"schema", "owcomm.sweep/1"},
      {"mode", identity.mode},
      {"scenario_name", identity.scenario_name},
      {"scenario_text", identity.scenario_text},
      {"sets", identity.sets},
      {"grid", grid},
      {"uniform", uniform},
      {"samples", monte_carlo ? std::max(identity.plan.samples, 1) : 0},
      {"sweep_seed", monte_carlo ? identity.plan.seed : 0},
      {"labels", identity.labels},
  };
  const std::string text =
      canonical.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016" PRIx64, ow::sim::fnv1a64(text));
  return hex;
}

nlohmann::ordered_json sweepLineHead(const std::string& sweep_id, std::size_t index,
                                     const Shard& shard, std::size_t n_points) {
  return {{"sweep_id", sweep_id},
          {"index", index},
          {"shard", std::to_string(shard.index) + "/" + std::to_string(shard.count)},
          {"n_points", n_points}};
}

nlohmann::ordered_json flattenMetrics(const nlohmann::ordered_json& line) {
  const auto metrics = line.find("metrics");
  if (!line.is_object() || metrics == line.end() || !metrics->is_object()) return line;
  nlohmann::ordered_json flat = nlohmann::ordered_json::object();
  for (const auto& [key, value] : line.items()) {
    if (key != "metrics") {
      flat[key] = value;
      continue;
    }
    for (const auto& [name, v] : value.items()) {
      if (line.contains(name)) {
        throw std::invalid_argument("--flat: metric '" + name + "' is also a key of the line");
      }
      flat[name] = v;
    }
  }
  return flat;
}

ScenarioSpec loadSweepPoint(const std::filesystem::path& path,
                            const std::vector<std::string>& overrides,
                            const std::vector<std::string>& point,
                            const std::filesystem::path& repo_root) {
  std::vector<std::string> all = overrides;
  all.insert(all.end(), point.begin(), point.end());
  ScenarioSpec spec = loadScenarioFile(path, all);
  toHarnessConfig(spec, repo_root);  // the model must exist and fit
  return spec;
}

void parallelFor(std::size_t n, int jobs, const std::function<void(std::size_t)>& work) {
  if (jobs <= 1 || n <= 1) {
    for (std::size_t i = 0; i < n; ++i) work(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  const auto worker = [&] {
    while (!failed) {
      const std::size_t i = next++;
      if (i >= n) return;
      try {
        work(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> threads;
  const auto count = std::min<std::size_t>(static_cast<std::size_t>(jobs), n);
  for (std::size_t k = 0; k < count; ++k) threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace ow::scenarios

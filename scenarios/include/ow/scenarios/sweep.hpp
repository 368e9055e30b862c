// Sweeps over scenario fields: a grid (every combination of listed values) and/or Monte Carlo
// (uniform draws), each point a list of --set overrides; sharding (`i/N` keeps every N-th point,
// so any batch system can split a sweep across machines) and a small thread pool (`--jobs`).
// Point i's overrides depend only on the plan and i, never on the shard or the thread count.
// Every result line starts with the sweep's id, the point's index, the shard and the point count
// (docs/sweeps.md), so shard files can be merged and checked (sweep_merge.hpp).
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "ow/scenarios/scenario_spec.hpp"

namespace ow::scenarios {

/// One grid axis: a key path and the YAML texts of its values.
struct GridAxis {
  std::string path;
  std::vector<std::string> values;
};

/// One Monte Carlo axis: a key path drawn uniformly in [low, high].
struct UniformAxis {
  std::string path;
  double low = 0.0;
  double high = 0.0;
};

/// A sweep: the grid's cartesian product, times `samples` Monte Carlo draws (if any uniform axis).
struct SweepPlan {
  std::vector<GridAxis> grid;
  std::vector<UniformAxis> uniform;
  /// Monte Carlo draws per grid point (≥ 1 when uniform axes exist)
  int samples = 1;
  /// seed of the draws: draw s of every axis comes from streamSeed(seed, "sweep", s)
  std::uint64_t seed = 1;
};

/// Parses "KEY.PATH=[v1, v2, …]" (a YAML flow sequence; each element may itself be a sequence or
/// map) or "KEY.PATH=A..B" (the integers A to B); throws ScenarioError naming the argument.
GridAxis parseGridAxis(const std::string& text);

/// Parses "KEY.PATH=LOW:HIGH" (numbers, LOW ≤ HIGH); throws ScenarioError naming the argument.
UniformAxis parseUniformAxis(const std::string& text);

/// The --set overrides of every point, in point order: the grid varies its last axis fastest,
/// then the Monte Carlo draw index.
std::vector<std::vector<std::string>> sweepPoints(const SweepPlan& plan);

/// A slice of a sweep: point i belongs to shard `index` of `count` iff i mod count == index.
struct Shard {
  int index = 0;
  int count = 1;
  bool owns(std::size_t point) const noexcept {
    return static_cast<int>(point % static_cast<std::size_t>(count)) == index;
  }
};

/// Parses "i/N" with 0 ≤ i < N; throws std::invalid_argument with a usage message.
Shard parseShard(const std::string& text);

/// What makes two runs of `owcomm sweep` shards of one sweep: the same scenario (its name and
/// file text), the same --set overrides and the same points; never the shard or the thread count.
struct SweepIdentity {
  /// "grid" (grid / Monte Carlo points) or "capturability" (one bisection per direction)
  std::string mode;
  /// the scenario's name and the text of its file
  std::string scenario_name;
  std::string scenario_text;
  /// the --set overrides applied to every point, in command-line order
  std::vector<std::string> sets;
  /// the points: grid axes, uniform axes, samples and sweep seed ("grid" mode)
  SweepPlan plan;
  /// the points' labels ("capturability" mode: the directions)
  std::vector<std::string> labels;
};

/// The sweep id: 16 lowercase hex digits, the 64-bit FNV-1a hash (ow::sim::fnv1a64, the hash of
/// the seed streams) of the identity written as one canonical JSON text. Deterministic across
/// machines and builds; not a cryptographic hash.
std::string sweepId(const SweepIdentity& identity);

/// The keys every sweep line starts with: sweep_id, index (the point's index in the whole
/// sweep), shard ("i/N"), n_points (points in the whole sweep).
nlohmann::ordered_json sweepLineHead(const std::string& sweep_id, std::size_t index,
                                     const Shard& shard, std::size_t n_points);

/// `line` with its "metrics" object replaced, at its place, by the metrics themselves
/// ("metrics": {"fell": false} → "fell": false); a line without a metrics object unchanged.
/// Throws std::invalid_argument naming the key if a metric's name is a key of the line already.
nlohmann::ordered_json flattenMetrics(const nlohmann::ordered_json& line);

/// The scenario of one sweep point: the file at `path` with `overrides`, then the point's own
/// overrides, validated and checked against its model (toHarnessConfig) before anything runs;
/// throws ScenarioError naming what does not fit. `owcomm sweep` and the Python sweep load every
/// point through it.
ScenarioSpec loadSweepPoint(const std::filesystem::path& path,
                            const std::vector<std::string>& overrides,
                            const std::vector<std::string>& point,
                            const std::filesystem::path& repo_root);

/// Calls `work(i)` for every i in [0, n) on `jobs` threads (≥ 1; 1 = this thread, in order). If
/// a call throws, no new call starts and the first exception is rethrown once all threads stopped.
void parallelFor(std::size_t n, int jobs, const std::function<void(std::size_t)>& work);

}  // namespace ow::scenarios

// The scenario loader's YAML layer (private to scenarios/src): where a node came from (the file or
// one --set argument), typed reads that throw ScenarioError with "SOURCE:LINE:COLUMN: KEY.PATH:
// expected WHAT, got WHAT", and the walk over a map's keys (unknown keys, duplicates, "did you
// mean"). What the keys are is schema_table.hpp's business.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace ow::scenarios {

/// A key path that an override wrote (the value itself, or a map it had to create on the way).
struct OverrideRecord {
  std::string path;      ///< normalized key path, e.g. "pushes[0].impulse_ns"
  std::string source;    ///< "<--set ARG>"
  int key_column = 1;    ///< 1-based column in ARG of the path's last segment
  int value_column = 1;  ///< 1-based column in ARG where the value text starts
};

/// Formats errors with the right source, line and column.
class Context {
 public:
  explicit Context(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }

  /// Records that `record.path` (and everything under it) now comes from an override.
  void addOverride(const OverrideRecord& record);

  /// "SOURCE:LINE:COLUMN" of `node` at `path`; `at_key` when pointing at the key, not the value.
  std::string where(const YAML::Node& node, const std::string& path, bool at_key) const;

  [[noreturn]] void fail(const YAML::Node& node, const std::string& path,
                         const std::string& expected, const std::string& got,
                         bool at_key = false) const;

  [[noreturn]] void failMessage(const YAML::Node& node, const std::string& path,
                                const std::string& message) const;

  static std::string displayPath(const std::string& path) {
    return path.empty() ? "(document)" : path;
  }

 private:
  std::string file_;
  std::vector<OverrideRecord> records_;
};

/// What was found, for "got WHAT": "nothing (null)", "a map", "a sequence of 2 items", the scalar.
std::string describe(const YAML::Node& node);
/// %.6g, the spelling of every number in errors and in the docs' tables.
std::string formatNumber(double v);
/// Levenshtein distance, for "did you mean".
std::size_t editDistance(const std::string& a, const std::string& b);
/// The YAML document of `text`; a syntax error is a ScenarioError at "SOURCE:LINE:COLUMN".
YAML::Node parseYaml(const std::string& text, const std::string& source);
/// "a, b, c"
std::string joinKeys(const std::vector<std::string>& keys);
/// "path.key" ("key" at the top level) and "path[i]"
std::string child(const std::string& path, const std::string& key);
std::string item(const std::string& path, std::size_t i);

/// A numeric range with its own description, e.g. "(0, 600]".
struct Range {
  double lo = -INFINITY;
  double hi = INFINITY;
  bool lo_open = false;
  bool hi_open = false;

  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Range openClosed(double lo, double hi) { return {lo, hi, true, false}; }
  static Range open(double lo, double hi) { return {lo, hi, true, true}; }
  static Range atLeast(double lo) { return {lo, INFINITY, false, true}; }
  static Range positive() { return {0.0, INFINITY, true, true}; }
  static Range any() { return {-INFINITY, INFINITY, true, true}; }

  bool contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  /// What an error expects: "a number in (0, 600]", "a number >= 0", "a finite number".
  std::string describe() const;
  /// The docs' spelling: "(0, 600]", "≥ 0", "> 0", "any".
  std::string interval() const;
};

/// Typed reads of YAML nodes; every failure is a ScenarioError at the node.
class Reader {
 public:
  using Visitor =
      std::function<void(const std::string& key, const YAML::Node& value, const std::string& path)>;

  explicit Reader(const Context& ctx) : ctx_(ctx) {}

  const Context& ctx() const { return ctx_; }

  /// Calls f(key, value, path) for every entry of the map `node` in document order; unknown keys
  /// (when `known` is not empty), duplicates and non-scalar keys are errors.
  void forEach(const YAML::Node& node, const std::string& path,
               const std::vector<std::string>& known, const Visitor& f);

  double number(const YAML::Node& node, const std::string& path, const Range& range);
  long long integer(const YAML::Node& node, const std::string& path, long long lo, long long hi);
  std::uint64_t seed(const YAML::Node& node, const std::string& path);
  bool boolean(const YAML::Node& node, const std::string& path);
  /// A non-empty string.
  std::string text(const YAML::Node& node, const std::string& path);
  /// One of `choices`; returns its index.
  int choice(const YAML::Node& node, const std::string& path,
             const std::vector<std::string>& choices);
  Eigen::Vector3d vector3(const YAML::Node& node, const std::string& path, const Range& range);

  /// The node last read at `path` (the root when none), for cross-field errors.
  YAML::Node nodeAt(const std::string& path) const;
  void setRoot(const YAML::Node& root) { root_ = root; }
  /// true if a key was read at `path`
  bool has(const std::string& path) const { return nodes_.count(path) != 0; }
  /// The key node last read at `path` (the root when none), for errors about the key itself.
  YAML::Node keyAt(const std::string& path) const;

 private:
  std::string expectedKeys(const std::string& path, const std::vector<std::string>& known,
                           const std::string& name) const;

  const Context& ctx_;
  std::map<std::string, YAML::Node> nodes_;
  std::map<std::string, YAML::Node> keys_;
  YAML::Node root_;
};

}  // namespace ow::scenarios

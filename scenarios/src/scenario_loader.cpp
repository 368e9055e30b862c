#include "ow/scenarios/scenario_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <numbers>
#include <set>
#include <sstream>

#include "ow/scenarios/metrics.hpp"

namespace ow::scenarios {
namespace {

// ---------------------------------------------------------------------------------------------
// where a node came from: the file, or one --set argument

/// A key path that an override wrote (the value itself, or a map it had to create on the way).
struct OverrideRecord {
  std::string path;      ///< normalized key path, e.g. "pushes[0].impulse_ns"
  std::string source;    ///< "<--set ARG>"
  int key_column = 1;    ///< 1-based column in ARG of the path's last segment
  int value_column = 1;  ///< 1-based column in ARG where the value text starts
};

bool isUnder(const std::string& path, const std::string& prefix) {
  if (path.size() < prefix.size() || path.compare(0, prefix.size(), prefix) != 0) return false;
  if (path.size() == prefix.size()) return true;
  return path[prefix.size()] == '.' || path[prefix.size()] == '[';
}

/// Formats errors with the right source, line and column.
class Context {
 public:
  Context(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }

  /// Records that `record.path` (and everything under it) now comes from an override.
  void addOverride(const OverrideRecord& record) {
    // a later override of a whole subtree supersedes earlier records inside it
    std::erase_if(records_, [&](const OverrideRecord& r) { return isUnder(r.path, record.path); });
    records_.push_back(record);
  }

  /// "SOURCE:LINE:COLUMN" of `node` at `path`; `at_key` when pointing at the key, not the value.
  std::string where(const YAML::Node& node, const std::string& path, bool at_key) const {
    const OverrideRecord* best = nullptr;
    for (const OverrideRecord& r : records_) {
      if (isUnder(path, r.path) && (best == nullptr || r.path.size() >= best->path.size())) {
        best = &r;
      }
    }
    const YAML::Mark mark = node.IsDefined() ? node.Mark() : YAML::Mark::null_mark();
    if (best != nullptr) {
      if ((at_key && path == best->path) || mark.is_null()) {
        return best->source + ":1:" + std::to_string(best->key_column);
      }
      return best->source + ":" + std::to_string(mark.line + 1) + ":" +
             std::to_string(mark.column + best->value_column);
    }
    if (mark.is_null()) return file_;
    return file_ + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
  }

  [[noreturn]] void fail(const YAML::Node& node, const std::string& path,
                         const std::string& expected, const std::string& got,
                         bool at_key = false) const {
    throw ScenarioError(where(node, path, at_key) + ": " + displayPath(path) + ": expected " +
                        expected + ", got " + got);
  }

  [[noreturn]] void failMessage(const YAML::Node& node, const std::string& path,
                                const std::string& message) const {
    throw ScenarioError(where(node, path, false) + ": " + displayPath(path) + ": " + message);
  }

  static std::string displayPath(const std::string& path) {
    return path.empty() ? "(document)" : path;
  }

 private:
  std::string file_;
  std::vector<OverrideRecord> records_;
};

// ---------------------------------------------------------------------------------------------
// describing what was found

bool isQuoted(const YAML::Node& node) {
  return node.IsScalar() && node.Tag() == "!";
}

std::string describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing (null)";
  if (node.IsSequence()) {
    return "a sequence of " + std::to_string(node.size()) + (node.size() == 1 ? " item" : " items");
  }
  if (node.IsMap()) return "a map";
  std::string text = node.Scalar();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  if (text.empty()) return "an empty string";
  return isQuoted(node) ? "\"" + text + "\" (a quoted string)" : text;
}

std::string formatNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

/// Levenshtein distance, for "did you mean".
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string joinKeys(const std::vector<std::string>& keys) {
  std::string out;
  for (const std::string& k : keys) out += (out.empty() ? "" : ", ") + k;
  return out;
}

// ---------------------------------------------------------------------------------------------
// a numeric range with its own description, e.g. "(0, 600]"

struct Range {
  double lo = -INFINITY;
  double hi = INFINITY;
  bool lo_open = false;
  bool hi_open = false;

  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Range openClosed(double lo, double hi) { return {lo, hi, true, false}; }
  static Range atLeast(double lo) { return {lo, INFINITY, false, true}; }
  static Range positive() { return {0.0, INFINITY, true, true}; }
  static Range any() { return {-INFINITY, INFINITY, true, true}; }

  bool contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  std::string describe() const {
    if (std::isinf(lo) && std::isinf(hi)) return "a finite number";
    if (std::isinf(hi))
      return std::string("a number ") + (lo_open ? "> " : ">= ") + formatNumber(lo);
    return std::string("a number in ") + (lo_open ? "(" : "[") + formatNumber(lo) + ", " +
           formatNumber(hi) + (hi_open ? ")" : "]");
  }
};

// ---------------------------------------------------------------------------------------------
// the reader: one function per YAML type, one per section

using Node = YAML::Node;

std::string child(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}
std::string item(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

class Reader {
 public:
  explicit Reader(const Context& ctx) : ctx_(ctx) {}

  const Context& ctx() const { return ctx_; }

  /// Calls f(key, value, path) for every entry of the map `node` in document order; unknown keys
  /// (when `known` is not empty), duplicates and non-scalar keys are errors.
  void forEach(const Node& node, const std::string& path, const std::vector<std::string>& known,
               const std::function<void(const std::string&, const Node&, const std::string&)>& f) {
    if (node.IsNull()) return;  // "key:" with nothing = empty map = all defaults
    if (!node.IsMap()) ctx_.fail(node, path, "a map", describe(node));
    std::set<std::string> seen;
    for (auto it = node.begin(); it != node.end(); ++it) {
      const Node key = it->first;
      if (!key.IsScalar()) ctx_.fail(key, path, "a plain key", describe(key));
      const std::string name = key.Scalar();
      const std::string sub = child(path, name);
      if (!seen.insert(name).second) {
        ctx_.fail(key, sub, "each key once", "a duplicate of '" + name + "'", true);
      }
      if (!known.empty() && std::find(known.begin(), known.end(), name) == known.end()) {
        ctx_.fail(key, sub, expectedKeys(path, known, name), "unknown key '" + name + "'", true);
      }
      nodes_[sub] = it->second;
      keys_[sub] = key;
      f(name, it->second, sub);
    }
  }

  double number(const Node& node, const std::string& path, const Range& range) {
    const std::string expected = range.describe();
    if (!node.IsScalar() || isQuoted(node)) ctx_.fail(node, path, expected, describe(node));
    const std::string& s = node.Scalar();
    double v = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) {
      ctx_.fail(node, path, expected, describe(node));
    }
    if (!range.contains(v)) ctx_.fail(node, path, expected, describe(node));
    return v;
  }

  long long integer(const Node& node, const std::string& path, long long lo, long long hi) {
    const std::string expected =
        "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    if (!node.IsScalar() || isQuoted(node)) ctx_.fail(node, path, expected, describe(node));
    const std::string& s = node.Scalar();
    long long v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || v < lo || v > hi) {
      ctx_.fail(node, path, expected, describe(node));
    }
    return v;
  }

  std::uint64_t seed(const Node& node, const std::string& path) {
    const std::string expected = "an integer in [0, 18446744073709551615]";
    if (!node.IsScalar() || isQuoted(node)) ctx_.fail(node, path, expected, describe(node));
    const std::string& s = node.Scalar();
    std::uint64_t v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size()) {
      ctx_.fail(node, path, expected, describe(node));
    }
    return v;
  }

  bool boolean(const Node& node, const std::string& path) {
    if (node.IsScalar() && !isQuoted(node)) {
      const std::string& s = node.Scalar();
      if (s == "true" || s == "True" || s == "TRUE") return true;
      if (s == "false" || s == "False" || s == "FALSE") return false;
    }
    ctx_.fail(node, path, "true or false", describe(node));
  }

  std::string text(const Node& node, const std::string& path) {
    if (!node.IsScalar() || node.Scalar().empty()) {
      ctx_.fail(node, path, "a non-empty string", describe(node));
    }
    return node.Scalar();
  }

  /// One of `choices`; returns its index.
  int choice(const Node& node, const std::string& path, const std::vector<std::string>& choices) {
    const std::string expected = "one of " + joinKeys(choices);
    if (!node.IsScalar()) ctx_.fail(node, path, expected, describe(node));
    const auto it = std::find(choices.begin(), choices.end(), node.Scalar());
    if (it == choices.end()) ctx_.fail(node, path, expected, describe(node));
    return static_cast<int>(it - choices.begin());
  }

  Eigen::Vector3d vector3(const Node& node, const std::string& path, const Range& range) {
    const std::string expected = "a sequence of 3 numbers [x, y, z]";
    if (!node.IsSequence() || node.size() != 3) ctx_.fail(node, path, expected, describe(node));
    Eigen::Vector3d v;
    for (std::size_t i = 0; i < 3; ++i)
      v[static_cast<int>(i)] = number(node[i], item(path, i), range);
    return v;
  }

  /// The node last read at `path` (the root when none), for cross-field errors.
  Node nodeAt(const std::string& path) const {
    const auto it = nodes_.find(path);
    return it == nodes_.end() ? root_ : it->second;
  }
  void setRoot(const Node& root) { root_ = root; }
  bool has(const std::string& path) const { return nodes_.count(path) != 0; }
  /// The key node last read at `path` (the root when none), for errors about the key itself.
  Node keyAt(const std::string& path) const {
    const auto it = keys_.find(path);
    return it == keys_.end() ? root_ : it->second;
  }

 private:
  std::string expectedKeys(const std::string& path, const std::vector<std::string>& known,
                           const std::string& name) const {
    if (known.size() <= 10) return "one of " + joinKeys(known);
    std::string best;
    std::size_t best_d = 4;  // suggest only close spellings (≤ 3 edits)
    for (const std::string& k : known) {
      const std::size_t d = editDistance(k, name);
      if (d < best_d) best = k, best_d = d;
    }
    std::string s = "a key of " + Context::displayPath(path) + " (docs/scenarios.md)";
    if (!best.empty()) s += ", did you mean '" + best + "'?";
    return s;
  }

  const Context& ctx_;
  std::map<std::string, Node> nodes_;
  std::map<std::string, Node> keys_;
  Node root_;
};

// ---------------------------------------------------------------------------------------------
// sections

void readGains(Reader& r, const Node& node, const std::string& path, JointGains& g) {
  r.forEach(node, path, {"kp", "kd"},
            [&](const std::string& k, const Node& v, const std::string& p) {
              if (k == "kp") g.kp = r.number(v, p, Range::closed(0.0, 1e5));
              if (k == "kd") g.kd = r.number(v, p, Range::closed(0.0, 1e4));
            });
}

void readController(Reader& r, const Node& node, const std::string& path, ControllerSpec& c) {
  r.forEach(node, path,
            {"dcm_source", "dcm_gain", "hip_gain", "cop_margin", "velocity_cutoff_hz", "legs",
             "ankles", "arms"},
            [&](const std::string& k, const Node& v, const std::string& p) {
              if (k == "dcm_source") {
                c.dcm_source = static_cast<DcmSource>(r.choice(v, p, {"true", "estimated", "raw"}));
              } else if (k == "dcm_gain") {
                c.dcm_gain = r.number(v, p, Range::closed(0.0, 100.0));
              } else if (k == "hip_gain") {
                c.hip_gain = r.number(v, p, Range::closed(0.0, 10.0));
              } else if (k == "cop_margin") {
                c.cop_margin = r.number(v, p, Range::closed(0.0, 0.05));
              } else if (k == "velocity_cutoff_hz") {
                c.velocity_cutoff_hz = r.number(v, p, Range::openClosed(0.0, 1e4));
              } else if (k == "legs") {
                readGains(r, v, p, c.legs);
              } else if (k == "ankles") {
                readGains(r, v, p, c.ankles);
              } else {
                readGains(r, v, p, c.arms);
              }
            });
}

void readInitial(Reader& r, const Node& node, const std::string& path, InitialPosture& init) {
  r.forEach(node, path, {"keyframe", "joints"},
            [&](const std::string& k, const Node& v, const std::string& p) {
              if (k == "keyframe") {
                init.keyframe = r.text(v, p);
              } else {
                r.forEach(v, p, {}, [&](const std::string& j, const Node& a, const std::string& q) {
                  init.joints[j] = r.number(
                      a, q, Range::closed(-2.0 * std::numbers::pi, 2.0 * std::numbers::pi));
                });
              }
            });
}

PushSpec readPush(Reader& r, const Node& node, const std::string& path) {
  PushSpec push;
  bool has_start = false;
  std::optional<Eigen::Vector3d> force, impulse;
  std::string second_path;  // the later of force_n / impulse_ns, where a conflict is reported
  r.forEach(node, path, {"body", "point", "start_s", "duration_s", "force_n", "impulse_ns"},
            [&](const std::string& k, const Node& v, const std::string& p) {
              if (k == "body") {
                push.body = r.text(v, p);
              } else if (k == "point") {
                push.point = r.vector3(v, p, Range::closed(-2.0, 2.0));
              } else if (k == "start_s") {
                push.start_s = r.number(v, p, Range::atLeast(0.0));
                has_start = true;
              } else if (k == "duration_s") {
                push.duration_s = r.number(v, p, Range::openClosed(0.0, 10.0));
              } else if (k == "force_n") {
                force = r.vector3(v, p, Range::closed(-1e5, 1e5));
                if (impulse) second_path = p;
              } else {
                impulse = r.vector3(v, p, Range::closed(-1e4, 1e4));
                if (force) second_path = p;
              }
            });
  if (!node.IsMap()) r.ctx().fail(node, path, "a map {body, point, start_s, ...}", describe(node));
  if (force && impulse) {
    r.ctx().fail(r.keyAt(second_path), second_path, "exactly one of force_n and impulse_ns", "both",
                 true);
  }
  if (!force && !impulse) {
    r.ctx().fail(node, path, "one of force_n [fx, fy, fz] or impulse_ns [Jx, Jy, Jz]",
                 "a push with neither");
  }
  if (!has_start) r.ctx().fail(node, path, "a start_s key", "a push without it");
  if (force) push.force_n = *force;
  if (impulse) push.setImpulse(*impulse);
  return push;
}

void readImu(Reader& r, const Node& node, const std::string& path, ImuSpec& imu) {
  r.forEach(node, path,
            {"preset", "accel_noise_density", "accel_bias_random_walk", "gyro_noise_density",
             "gyro_bias_random_walk", "accel_constant_bias", "gyro_constant_bias", "rate_hz",
             "latency_steps"},
            [&](const std::string& k, const Node& v, const std::string& p) {
              if (k == "preset") {
                const std::vector<std::string> presets{"bmi088", "mpu6050", "ideal"};
                imu.preset = presets[static_cast<std::size_t>(r.choice(v, p, presets))];
              } else if (k == "accel_noise_density") {
                imu.accel_noise_density = r.number(v, p, Range::closed(0.0, 1.0));
              } else if (k == "accel_bias_random_walk") {
                imu.accel_bias_random_walk = r.number(v, p, Range::closed(0.0, 1.0));
              } else if (k == "gyro_noise_density") {
                imu.gyro_noise_density = r.number(v, p, Range::closed(0.0, 1.0));
              } else if (k == "gyro_bias_random_walk") {
                imu.gyro_bias_random_walk = r.number(v, p, Range::closed(0.0, 1.0));
              } else if (k == "accel_constant_bias") {
                imu.accel_constant_bias = r.vector3(v, p, Range::closed(-10.0, 10.0));
              } else if (k == "gyro_constant_bias") {
                imu.gyro_constant_bias = r.vector3(v, p, Range::closed(-1.0, 1.0));
              } else if (k == "rate_hz") {
                imu.rate_hz = r.number(v, p, Range::openClosed(0.0, 1e4));
              } else {
                imu.latency_steps = static_cast<int>(r.integer(v, p, 0, 1000));
              }
            });
}

void readEncoders(Reader& r, const Node& node, const std::string& path, EncoderSpec& enc) {
  r.forEach(
      node, path,
      {"preset", "bits", "noise_rad", "velocity_filter_cutoff_hz", "rate_hz", "latency_steps"},
      [&](const std::string& k, const Node& v, const std::string& p) {
        if (k == "preset") {
          const std::vector<std::string> presets{"icub_aea_12bit", "absolute_19bit", "ideal"};
          enc.preset = presets[static_cast<std::size_t>(r.choice(v, p, presets))];
        } else if (k == "bits") {
          enc.bits = static_cast<int>(r.integer(v, p, 0, 32));
        } else if (k == "noise_rad") {
          enc.noise_rad = r.number(v, p, Range::closed(0.0, 0.1));
        } else if (k == "velocity_filter_cutoff_hz") {
          enc.velocity_filter_cutoff_hz = r.number(v, p, Range::closed(0.0, 1e4));
        } else if (k == "rate_hz") {
          enc.rate_hz = r.number(v, p, Range::openClosed(0.0, 1e4));
        } else {
          enc.latency_steps = static_cast<int>(r.integer(v, p, 0, 1000));
        }
      });
}

FaultSpec readFault(Reader& r, const Node& node, const std::string& path) {
  FaultSpec f;
  bool has_type = false, has_start = false, has_duration = false, has_joint = false;
  r.forEach(node, path, {"type", "start_s", "duration_s", "magnitude", "axis", "joint"},
            [&](const std::string& k, const Node& v, const std::string& p) {
              if (k == "type") {
                f.type = static_cast<FaultType>(
                    r.choice(v, p, {"imu_dropout", "gyro_bias_step", "encoder_glitch"}));
                has_type = true;
              } else if (k == "start_s") {
                f.start_s = r.number(v, p, Range::atLeast(0.0));
                has_start = true;
              } else if (k == "duration_s") {
                f.duration_s = r.number(v, p, Range::openClosed(0.0, 600.0));
                has_duration = true;
              } else if (k == "magnitude") {
                f.magnitude = r.number(v, p, Range::closed(-10.0, 10.0));
              } else if (k == "axis") {
                f.axis = r.choice(v, p, {"x", "y", "z"});
              } else {
                f.joint = r.text(v, p);
                has_joint = true;
              }
            });
  if (!node.IsMap()) r.ctx().fail(node, path, "a map {type, start_s, ...}", describe(node));
  if (!has_type) r.ctx().fail(node, path, "a type key", "a fault without it");
  if (!has_start) r.ctx().fail(node, path, "a start_s key", "a fault without it");
  if (f.type == FaultType::kGyroBiasStep && !has_duration) f.duration_s = INFINITY;
  if (f.type == FaultType::kEncoderGlitch && !has_joint) {
    r.ctx().fail(node, path, "a joint key (encoder_glitch)", "a fault without it");
  }
  if (f.type != FaultType::kEncoderGlitch && has_joint) {
    const std::string p = child(path, "joint");
    r.ctx().fail(r.keyAt(p), p, "no joint (only encoder_glitch has one)", "a joint", true);
  }
  return f;
}

void readSensors(Reader& r, const Node& node, const std::string& path, SensorsSpec& s) {
  r.forEach(node, path, {"imu", "encoders", "ft", "faults"},
            [&](const std::string& k, const Node& v, const std::string& p) {
              if (k == "imu") {
                readImu(r, v, p, s.imu);
              } else if (k == "encoders") {
                readEncoders(r, v, p, s.encoders);
              } else if (k == "ft") {
                r.forEach(
                    v, p, {"preset"}, [&](const std::string&, const Node& w, const std::string& q) {
                      const std::vector<std::string> presets{"ati_axia80_m20", "ideal"};
                      s.ft.preset = presets[static_cast<std::size_t>(r.choice(w, q, presets))];
                    });
              } else {
                if (v.IsNull()) return;
                if (!v.IsSequence()) r.ctx().fail(v, p, "a sequence of faults", describe(v));
                for (std::size_t i = 0; i < v.size(); ++i) {
                  s.faults.push_back(readFault(r, v[i], item(p, i)));
                }
              }
            });
}

void readEstimator(Reader& r, const Node& node, const std::string& path, EstimatorSpec& e) {
  ComEstimatorConfig& c = e.config;
  // every double member of ComEstimatorConfig that a scenario may tune, with its range
  const std::vector<std::pair<std::string, std::pair<double*, Range>>> numbers{
      {"max_period", {&c.max_period, Range::openClosed(0.0, 10.0)}},
      {"reset_timeout", {&c.reset_timeout, Range::openClosed(0.0, 100.0)}},
      {"accel_noise_density", {&c.accel_noise_density, Range::openClosed(0.0, 10.0)}},
      {"accel_bias_random_walk", {&c.accel_bias_random_walk, Range::closed(0.0, 10.0)}},
      {"gyro_noise_density", {&c.gyro_noise_density, Range::openClosed(0.0, 10.0)}},
      {"gyro_bias_random_walk", {&c.gyro_bias_random_walk, Range::closed(0.0, 10.0)}},
      {"unmodeled_accel_density", {&c.unmodeled_accel_density, Range::closed(0.0, 100.0)}},
      {"initial_accel_bias_stddev", {&c.initial_accel_bias_stddev, Range::openClosed(0.0, 10.0)}},
      {"initial_gyro_bias_stddev", {&c.initial_gyro_bias_stddev, Range::openClosed(0.0, 10.0)}},
      {"kinematic_position_stddev", {&c.kinematic_position_stddev, Range::openClosed(0.0, 1.0)}},
      {"kinematic_velocity_stddev", {&c.kinematic_velocity_stddev, Range::openClosed(0.0, 10.0)}},
      {"kinematic_orientation_stddev",
       {&c.kinematic_orientation_stddev, Range::openClosed(0.0, 3.2)}},
      {"imu_orientation_stddev", {&c.imu_orientation_stddev, Range::openClosed(0.0, 3.2)}},
      {"angular_accel_cutoff_hz", {&c.angular_accel_cutoff_hz, Range::openClosed(0.0, 1e4)}},
      {"relative_motion_cutoff_hz", {&c.relative_motion_cutoff_hz, Range::closed(0.0, 1e4)}},
      {"accel_input_cutoff_hz", {&c.accel_input_cutoff_hz, Range::closed(0.0, 1e4)}},
      {"kinematics_only_accel_density",
       {&c.kinematics_only_accel_density, Range::openClosed(0.0, 1e3)}},
      {"nominal_com_height", {&c.nominal_com_height, Range::openClosed(0.0, 10.0)}},
      {"support_height", {&c.support_height, Range::closed(-100.0, 100.0)}},
      {"gravity", {&c.gravity, Range::openClosed(0.0, 100.0)}},
      {"gate_probability", {&c.gate_probability, Range{0.0, 1.0, true, true}}},
      {"gate_downweight_factor", {&c.gate_downweight_factor, Range::closed(1.0, 1e12)}},
      {"quaternion_norm_tolerance", {&c.quaternion_norm_tolerance, Range{0.0, 1.0, true, true}}},
      {"rotation_orthonormality_tolerance",
       {&c.rotation_orthonormality_tolerance, Range::openClosed(0.0, 1.0)}},
  };
  std::vector<std::string> known;
  for (const auto& [name, target] : numbers) known.push_back(name);
  for (const char* k : {"M_q_I", "M_p_I", "lever_arm_terms", "use_imu", "dcm_height_mode",
                        "max_consecutive_rejections", "commanded_uses_imu"}) {
    known.emplace_back(k);
  }
  r.forEach(node, path, known, [&](const std::string& k, const Node& v, const std::string& p) {
    for (const auto& [name, target] : numbers) {
      if (k == name) {
        *target.first = r.number(v, p, target.second);
        return;
      }
    }
    if (k == "M_q_I") {
      const std::string expected = "a unit quaternion [w, x, y, z]";
      if (!v.IsSequence() || v.size() != 4) r.ctx().fail(v, p, expected, describe(v));
      double q[4];
      for (std::size_t i = 0; i < 4; ++i) q[i] = r.number(v[i], item(p, i), Range::closed(-1, 1));
      const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
      // 1e-6: what ComEstimatorConfig::validate() accepts
      if (std::abs(norm - 1.0) > 1e-6) {
        r.ctx().fail(v, p, expected, "norm " + formatNumber(norm));
      }
      c.M_q_I = Quaternion(q[0], q[1], q[2], q[3]);
    } else if (k == "M_p_I") {
      c.M_p_I = r.vector3(v, p, Range::closed(-10.0, 10.0));
    } else if (k == "lever_arm_terms") {
      c.lever_arm_terms = r.boolean(v, p);
    } else if (k == "use_imu") {
      c.use_imu = r.boolean(v, p);
    } else if (k == "dcm_height_mode") {
      c.dcm_height_mode =
          static_cast<DcmHeightMode>(r.choice(v, p, {"nominal", "filtered_height"}));
    } else if (k == "max_consecutive_rejections") {
      c.max_consecutive_rejections = static_cast<int>(r.integer(v, p, 1, 1000000));
    } else {
      e.commanded_uses_imu = r.boolean(v, p);
    }
  });
}

void readMismatch(Reader& r, const Node& node, const std::string& path, ModelMismatchSpec& m,
                  bool& has_seed) {
  r.forEach(node, path, {"link_mass_scale", "mass_noise_rel", "seed"},
            [&](const std::string& k, const Node& v, const std::string& p) {
              if (k == "link_mass_scale") {
                r.forEach(v, p, {},
                          [&](const std::string& link, const Node& f, const std::string& q) {
                            m.link_mass_scale[link] = r.number(f, q, Range::openClosed(0.0, 10.0));
                          });
              } else if (k == "mass_noise_rel") {
                m.mass_noise_rel = r.number(v, p, Range::closed(0.0, 0.5));
              } else {
                m.seed = r.seed(v, p);
                has_seed = true;
              }
            });
}

void readExpect(Reader& r, const Node& node, const std::string& path,
                std::vector<Expectation>& out) {
  std::vector<std::string> names;
  for (const MetricInfo& m : metricCatalog()) names.push_back(m.name);
  r.forEach(node, path, names, [&](const std::string& k, const Node& v, const std::string& p) {
    const MetricInfo& info = *std::find_if(metricCatalog().begin(), metricCatalog().end(),
                                           [&](const MetricInfo& m) { return m.name == k; });
    if (info.is_bool) {
      out.push_back({k, ExpectOp::kEquals, r.boolean(v, p) ? 1.0 : 0.0});
      return;
    }
    if (!v.IsMap() || v.size() == 0) {
      r.ctx().fail(v, p, "a map {max: X} and/or {min: X}", describe(v));
    }
    r.forEach(
        v, p, {"max", "min"}, [&](const std::string& op, const Node& t, const std::string& q) {
          out.push_back(
              {k, op == "max" ? ExpectOp::kMax : ExpectOp::kMin, r.number(t, q, Range::any())});
        });
  });
}

SweepSpec readSweep(Reader& r, const Node& node, const std::string& path) {
  SweepSpec s;
  r.forEach(node, path, {"push", "direction", "min_ns", "max_ns", "resolution_ns"},
            [&](const std::string& k, const Node& v, const std::string& p) {
              if (k == "push") {
                s.push = static_cast<int>(r.integer(v, p, 0, 1000));
              } else if (k == "direction") {
                s.direction = r.vector3(v, p, Range::closed(-1e3, 1e3));
                if (s.direction.norm() < 1e-9) {
                  r.ctx().fail(v, p, "a non-zero direction", "[0, 0, 0]");
                }
                s.direction.normalize();
              } else if (k == "min_ns") {
                s.min_ns = r.number(v, p, Range::closed(0.0, 1e4));
              } else if (k == "max_ns") {
                s.max_ns = r.number(v, p, Range::openClosed(0.0, 1e4));
              } else {
                s.resolution_ns = r.number(v, p, Range::openClosed(0.0, 1e4));
              }
            });
  return s;
}

void readFkm(Reader& r, const Node& node, const std::string& path, FkmSpec& f) {
  r.forEach(node, path,
            {"base_orientation", "kinematic_orientation_stddev", "cop_edge_margin",
             "sole_compliance_roll", "sole_compliance_pitch", "sole_time_constant_s"},
            [&](const std::string& key, const Node& v, const std::string& p) {
              if (key == "base_orientation") {
                f.base_orientation =
                    static_cast<BaseOrientation>(r.choice(v, p, {"stance_foot", "imu", "fused"}));
              } else if (key == "kinematic_orientation_stddev") {
                f.kinematic_orientation_stddev = r.number(v, p, Range::openClosed(0.0, 1.0));
              } else if (key == "cop_edge_margin") {
                f.cop_edge_margin = r.number(v, p, Range::closed(0.0, 0.1));
              } else if (key == "sole_compliance_roll") {
                f.sole_compliance.x() = r.number(v, p, Range::closed(0.0, 0.1));
              } else if (key == "sole_compliance_pitch") {
                f.sole_compliance.y() = r.number(v, p, Range::closed(0.0, 0.1));
              } else {
                f.sole_time_constant_s = r.number(v, p, Range::closed(0.0, 10.0));
              }
            });
}

// ---------------------------------------------------------------------------------------------
// the whole document

ScenarioSpec readScenario(Reader& r, const Node& root, const std::string& default_name) {
  ScenarioSpec s;
  s.name = default_name;
  r.setRoot(root);
  if (!root.IsNull() && !root.IsMap()) {
    r.ctx().fail(root, "", "a map of scenario keys", describe(root));
  }
  bool has_control_period = false, has_mismatch_seed = false;
  r.forEach(root, "", {"name",          "description", "model",
                       "duration_s",    "timestep_s",  "control_period_s",
                       "settle_s",      "max_lag_s",   "initial",
                       "controller",    "pushes",      "sensors",
                       "estimator",     "fkm",         "model_mismatch",
                       "lpf_cutoff_hz", "lpf_order",   "seed",
                       "expect",        "sweep"},
            [&](const std::string& k, const Node& v, const std::string& p) {
              if (k == "name") {
                s.name = r.text(v, p);
              } else if (k == "description") {
                if (!v.IsScalar()) r.ctx().fail(v, p, "a string", describe(v));
                s.description = v.Scalar();
              } else if (k == "model") {
                s.model = r.text(v, p);
                s.model_location = r.ctx().where(v, p, false);
              } else if (k == "duration_s") {
                s.duration_s = r.number(v, p, Range::openClosed(0.0, 600.0));
              } else if (k == "timestep_s") {
                s.timestep_s = r.number(v, p, Range::closed(1e-4, 0.01));
              } else if (k == "control_period_s") {
                s.control_period_s = r.number(v, p, Range::closed(1e-4, 0.1));
                has_control_period = true;
              } else if (k == "settle_s") {
                s.settle_s = r.number(v, p, Range::atLeast(0.0));
              } else if (k == "max_lag_s") {
                s.max_lag_s = r.number(v, p, Range::openClosed(0.0, 1.0));
              } else if (k == "initial") {
                readInitial(r, v, p, s.initial);
              } else if (k == "controller") {
                readController(r, v, p, s.controller);
              } else if (k == "pushes") {
                if (v.IsNull()) return;
                if (!v.IsSequence()) r.ctx().fail(v, p, "a sequence of pushes", describe(v));
                for (std::size_t i = 0; i < v.size(); ++i)
                  s.pushes.push_back(readPush(r, v[i], item(p, i)));
              } else if (k == "sensors") {
                readSensors(r, v, p, s.sensors);
              } else if (k == "estimator") {
                readEstimator(r, v, p, s.estimator);
              } else if (k == "fkm") {
                readFkm(r, v, p, s.fkm);
              } else if (k == "model_mismatch") {
                readMismatch(r, v, p, s.model_mismatch, has_mismatch_seed);
              } else if (k == "lpf_cutoff_hz") {
                s.lpf_cutoff_hz = r.number(v, p, Range::positive());
              } else if (k == "lpf_order") {
                s.lpf_order = static_cast<int>(r.integer(v, p, 2, 2));
              } else if (k == "seed") {
                s.seed = r.seed(v, p);
              } else if (k == "expect") {
                readExpect(r, v, p, s.expect);
              } else {
                s.sweep = readSweep(r, v, p);
              }
            });
  if (s.model_location.empty()) s.model_location = r.ctx().file();
  if (!has_control_period) s.control_period_s = s.timestep_s;
  if (!has_mismatch_seed) s.model_mismatch.seed = s.seed;

  // cross-field checks, reported at the later-read key
  const auto failAt = [&](const std::string& p, const std::string& expected,
                          const std::string& got) { r.ctx().fail(r.nodeAt(p), p, expected, got); };
  // the harness steps control at the physics rate; 1e-12 s absorbs decimal rounding only
  if (std::abs(s.control_period_s - s.timestep_s) > 1e-12) {
    failAt("control_period_s",
           "timestep_s = " + formatNumber(s.timestep_s) +
               " (the harness runs the controller at the physics rate)",
           formatNumber(s.control_period_s));
  }
  if (s.settle_s >= s.duration_s) {
    failAt("settle_s", "a time before duration_s = " + formatNumber(s.duration_s),
           formatNumber(s.settle_s));
  }
  const double control_nyquist = 0.5 / s.control_period_s;
  if (s.lpf_cutoff_hz >= control_nyquist) {
    failAt("lpf_cutoff_hz",
           "a cut-off below the control Nyquist frequency " + formatNumber(control_nyquist) + " Hz",
           formatNumber(s.lpf_cutoff_hz));
  }
  const double physics_rate = 1.0 / s.timestep_s;
  for (const auto& [p, rate] :
       {std::pair{std::string("sensors.imu.rate_hz"), s.sensors.imu.rate_hz},
        std::pair{std::string("sensors.encoders.rate_hz"), s.sensors.encoders.rate_hz}}) {
    // 1e-9 relative: 1/0.001 is not exactly 1000 in binary
    if (rate && *rate > physics_rate * (1.0 + 1e-9)) {
      failAt(p, "a rate at most the physics rate " + formatNumber(physics_rate) + " Hz",
             formatNumber(*rate));
    }
  }
  for (std::size_t i = 0; i < s.pushes.size(); ++i) {
    const PushSpec& push = s.pushes[i];
    if (push.start_s >= s.duration_s) {
      failAt(child(item("pushes", i), "start_s"),
             "a time before duration_s = " + formatNumber(s.duration_s),
             formatNumber(push.start_s));
    }
    if (push.duration_s < s.timestep_s * (1.0 - 1e-9)) {
      failAt(child(item("pushes", i), "duration_s"),
             "at least one timestep_s = " + formatNumber(s.timestep_s),
             formatNumber(push.duration_s));
    }
  }
  for (std::size_t i = 0; i < s.sensors.faults.size(); ++i) {
    const double t = s.sensors.faults[i].start_s;
    if (t >= s.duration_s) {
      failAt(child(item("sensors.faults", i), "start_s"),
             "a time before duration_s = " + formatNumber(s.duration_s), formatNumber(t));
    }
  }
  if (s.sweep) {
    if (static_cast<std::size_t>(s.sweep->push) >= s.pushes.size()) {
      failAt("sweep.push", "an index into pushes (" + std::to_string(s.pushes.size()) + " pushes)",
             std::to_string(s.sweep->push));
    }
    if (s.sweep->min_ns >= s.sweep->max_ns) {
      failAt(r.has("sweep.max_ns") ? "sweep.max_ns" : "sweep.min_ns", "min_ns < max_ns",
             formatNumber(s.sweep->min_ns) + " and " + formatNumber(s.sweep->max_ns));
    }
  }
  // the estimator's own validation, with nominal_period from the control period
  ComEstimatorConfig c = s.estimator.config;
  c.nominal_period = s.control_period_s;
  const std::string error = c.validate();
  if (!error.empty()) r.ctx().failMessage(r.nodeAt("estimator"), "estimator", error);
  return s;
}

// ---------------------------------------------------------------------------------------------
// --set overrides

/// Key path segments: {key or empty, index or -1}, with the column where each starts.
struct Segment {
  std::string key;
  long index = -1;
  int column = 1;  ///< 1-based, in the --set argument
};

std::vector<Segment> splitPath(const std::string& path, const std::string& source) {
  std::vector<Segment> out;
  const auto bad = [&](std::size_t at, const std::string& what) {
    throw ScenarioError(source + ":1:" + std::to_string(at + 1) + ": " + path +
                        ": expected a key path like pushes[0].impulse_ns, got " + what);
  };
  if (path.empty()) bad(0, "an empty key path");
  std::size_t i = 0;
  while (i <= path.size()) {
    // one map key (may be empty only right after an index, e.g. a[0][1])
    const std::size_t start = i;
    while (i < path.size() && path[i] != '.' && path[i] != '[') {
      if (path[i] == ']' || std::isspace(static_cast<unsigned char>(path[i]))) {
        bad(i, "'" + std::string(1, path[i]) + "'");
      }
      ++i;
    }
    if (i > start) {
      out.push_back({path.substr(start, i - start), -1, static_cast<int>(start) + 1});
    } else if (out.empty() || path[start] != '[') {
      bad(start, "an empty segment");
    }
    // indices
    while (i < path.size() && path[i] == '[') {
      const std::size_t open = i;
      const std::size_t close = path.find(']', open);
      if (close == std::string::npos) bad(open, "an unclosed '['");
      const std::string digits = path.substr(open + 1, close - open - 1);
      long index = -1;
      const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
      if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size() ||
          index < 0) {
        bad(open, "index '" + digits + "'");
      }
      out.push_back({"", index, static_cast<int>(open) + 1});
      i = close + 1;
    }
    if (i == path.size()) break;
    if (path[i] != '.') bad(i, "'" + std::string(1, path[i]) + "'");
    ++i;
    if (i == path.size()) bad(i - 1, "a trailing '.'");
  }
  return out;
}

/// Writes the override into `root`, creating maps on the way, and records its provenance.
void applyOverride(Node& root, const Override& o, Context& ctx) {
  const std::string source = "<--set " + o.text + ">";
  const int value_column = static_cast<int>(o.path.size()) + 2;  // after "PATH="
  const std::vector<Segment> segments = splitPath(o.path, source);

  // the value, parsed as YAML
  Node value;
  try {
    value = YAML::Load(o.value);
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(source + ":" + std::to_string(e.mark.line + 1) + ":" +
                        std::to_string(e.mark.column + value_column) + ": " + o.path +
                        ": expected a YAML value, got a syntax error: " + e.msg);
  }

  // walk down, creating what is missing
  Node cur;
  cur.reset(root);
  std::string path;
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const Segment& seg = segments[s];
    const bool last = s + 1 == segments.size();
    const std::string here = seg.index < 0 ? child(path, seg.key) : item(path, seg.index);
    const auto fail = [&](const std::string& expected, const std::string& got) {
      throw ScenarioError(source + ":1:" + std::to_string(seg.column) + ": " + here +
                          ": expected " + expected + ", got " + got);
    };
    Node next;
    if (seg.index < 0) {
      if (!cur.IsMap() && !cur.IsNull()) {
        fail("'" + Context::displayPath(path) + "' to be a map", describe(cur));
      }
      if (last) {
        cur[seg.key] = value;
      } else if (!cur[seg.key].IsDefined() || cur[seg.key].IsNull()) {
        cur[seg.key] = Node(YAML::NodeType::Map);
        ctx.addOverride({here, source, seg.column, value_column});
      }
      next.reset(cur[seg.key]);
    } else {
      if (!cur.IsSequence()) {
        fail("'" + Context::displayPath(path) + "' to be a sequence", describe(cur));
      }
      const auto size = static_cast<long>(cur.size());
      if (seg.index > size) {
        fail("an index in [0, " + std::to_string(size) + "] (" + std::to_string(size) + " appends)",
             std::to_string(seg.index));
      }
      if (seg.index == size) {
        cur.push_back(last ? value : Node(YAML::NodeType::Map));
        if (!last) ctx.addOverride({here, source, seg.column, value_column});
      } else if (last) {
        cur[static_cast<std::size_t>(seg.index)] = value;
      }
      next.reset(cur[static_cast<std::size_t>(seg.index)]);
    }
    if (last) ctx.addOverride({here, source, seg.column, value_column});
    cur.reset(next);
    path = here;
  }
}

Node parseYaml(const std::string& text, const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(source + ":" + std::to_string(e.mark.line + 1) + ":" +
                        std::to_string(e.mark.column + 1) +
                        ": (document): expected valid YAML, got a syntax error: " + e.msg);
  }
}

ScenarioSpec load(const std::string& text, const std::string& source,
                  const std::string& default_name, const std::vector<std::string>& overrides) {
  Context ctx(source);
  Node root = parseYaml(text, source);
  if (root.IsNull()) root = Node(YAML::NodeType::Map);
  for (const std::string& arg : overrides) applyOverride(root, parseOverride(arg), ctx);
  Reader reader(ctx);
  ScenarioSpec spec = readScenario(reader, root, default_name);
  spec.overrides = overrides;
  return spec;
}

}  // namespace

Override parseOverride(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos) {
    throw ScenarioError("<--set " + text + ">:1:1: " + text +
                        ": expected KEY.PATH=VALUE, got no '='");
  }
  Override o{text, text.substr(0, eq), text.substr(eq + 1)};
  splitPath(o.path, "<--set " + text + ">");  // validates the syntax
  return o;
}

ScenarioSpec loadScenarioFile(const std::filesystem::path& path,
                              const std::vector<std::string>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw ScenarioError(
        path.string() + ": expected a readable scenario file, got " +
        (std::filesystem::exists(path) ? "a file that cannot be opened" : "no such file"));
  }
  std::ostringstream text;
  text << in.rdbuf();
  ScenarioSpec spec = load(text.str(), path.string(), path.stem().string(), overrides);
  spec.source_path = path;
  return spec;
}

ScenarioSpec loadScenarioString(const std::string& text, const std::string& source_name,
                                const std::vector<std::string>& overrides) {
  return load(text, source_name, std::filesystem::path(source_name).stem().string(), overrides);
}

}  // namespace ow::scenarios

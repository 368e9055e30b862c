#include "yaml_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <set>

#include "ow/scenarios/scenario_loader.hpp"

namespace ow::scenarios {
namespace {

bool isUnder(const std::string& path, const std::string& prefix) {
  if (path.size() < prefix.size() || path.compare(0, prefix.size(), prefix) != 0) return false;
  if (path.size() == prefix.size()) return true;
  return path[prefix.size()] == '.' || path[prefix.size()] == '[';
}

bool isQuoted(const YAML::Node& node) {
  return node.IsScalar() && node.Tag() == "!";
}

}  // namespace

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

YAML::Node parseYaml(const std::string& text, const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(source + ":" + std::to_string(e.mark.line + 1) + ":" +
                        std::to_string(e.mark.column + 1) +
                        ": (document): expected valid YAML, got a syntax error: " + e.msg);
  }
}

// ---------------------------------------------------------------------------------------------
// where a node came from: the file, or one --set argument

void Context::addOverride(const OverrideRecord& record) {
  // a later override of a whole subtree supersedes earlier records inside it
  std::erase_if(records_, [&](const OverrideRecord& r) { return isUnder(r.path, record.path); });
  records_.push_back(record);
}

std::string Context::where(const YAML::Node& node, const std::string& path, bool at_key) const {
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

void Context::fail(const YAML::Node& node, const std::string& path, const std::string& expected,
                   const std::string& got, bool at_key) const {
  throw ScenarioError(where(node, path, at_key) + ": " + displayPath(path) + ": expected " +
                      expected + ", got " + got);
}

void Context::failMessage(const YAML::Node& node, const std::string& path,
                          const std::string& message) const {
  throw ScenarioError(where(node, path, false) + ": " + displayPath(path) + ": " + message);
}

// ---------------------------------------------------------------------------------------------
// describing what was found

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

std::string joinKeys(const std::vector<std::string>& keys) {
  std::string out;
  for (const std::string& k : keys) out += (out.empty() ? "" : ", ") + k;
  return out;
}

std::string child(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string item(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

std::string Range::describe() const {
  if (std::isinf(lo) && std::isinf(hi)) return "a finite number";
  if (std::isinf(hi)) return std::string("a number ") + (lo_open ? "> " : ">= ") + formatNumber(lo);
  return std::string("a number in ") + (lo_open ? "(" : "[") + formatNumber(lo) + ", " +
         formatNumber(hi) + (hi_open ? ")" : "]");
}

std::string Range::interval() const {
  if (std::isinf(lo) && std::isinf(hi)) return "any";
  std::string out = std::isinf(hi) ? (lo_open ? "> " : "≥ ") : (lo_open ? "(" : "[");
  out += formatNumber(lo);
  if (std::isinf(hi)) return out;
  out += ", ";
  out += formatNumber(hi);
  out += hi_open ? ")" : "]";
  return out;
}

// ---------------------------------------------------------------------------------------------
// the reader: one function per YAML type

void Reader::forEach(const YAML::Node& node, const std::string& path,
                     const std::vector<std::string>& known, const Visitor& f) {
  if (node.IsNull()) return;  // "key:" with nothing = empty map = all defaults
  if (!node.IsMap()) ctx_.fail(node, path, "a map", describe(node));
  std::set<std::string> seen;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const YAML::Node key = it->first;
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

double Reader::number(const YAML::Node& node, const std::string& path, const Range& range) {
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

long long Reader::integer(const YAML::Node& node, const std::string& path, long long lo,
                          long long hi) {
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

std::uint64_t Reader::seed(const YAML::Node& node, const std::string& path) {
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

bool Reader::boolean(const YAML::Node& node, const std::string& path) {
  if (node.IsScalar() && !isQuoted(node)) {
    const std::string& s = node.Scalar();
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
  }
  ctx_.fail(node, path, "true or false", describe(node));
}

std::string Reader::text(const YAML::Node& node, const std::string& path) {
  if (!node.IsScalar() || node.Scalar().empty()) {
    ctx_.fail(node, path, "a non-empty string", describe(node));
  }
  return node.Scalar();
}

int Reader::choice(const YAML::Node& node, const std::string& path,
                   const std::vector<std::string>& choices) {
  const std::string expected = "one of " + joinKeys(choices);
  if (!node.IsScalar()) ctx_.fail(node, path, expected, describe(node));
  const auto it = std::find(choices.begin(), choices.end(), node.Scalar());
  if (it == choices.end()) ctx_.fail(node, path, expected, describe(node));
  return static_cast<int>(it - choices.begin());
}

Eigen::Vector3d Reader::vector3(const YAML::Node& node, const std::string& path,
                                const Range& range) {
  const std::string expected = "a sequence of 3 numbers [x, y, z]";
  if (!node.IsSequence() || node.size() != 3) ctx_.fail(node, path, expected, describe(node));
  Eigen::Vector3d v;
  for (std::size_t i = 0; i < 3; ++i)
    v[static_cast<int>(i)] = number(node[i], item(path, i), range);
  return v;
}

YAML::Node Reader::nodeAt(const std::string& path) const {
  const auto it = nodes_.find(path);
  return it == nodes_.end() ? root_ : it->second;
}

YAML::Node Reader::keyAt(const std::string& path) const {
  const auto it = keys_.find(path);
  return it == keys_.end() ? root_ : it->second;
}

std::string Reader::expectedKeys(const std::string& path, const std::vector<std::string>& known,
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

}  // namespace ow::scenarios

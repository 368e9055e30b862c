// One table per scenario section (private to scenarios/src): each row is a key with how it is read
// (type, range), the field it sets (a pointer to member, a chain of them, or an accessor lambda),
// and what the docs say about it (unit, one-line description; the default is the field's value in
// a default scenario). The loader reads a section with readSection(); its unknown-key check and
// the key list of its errors are the table's keys, in table order; scenarioSchema() renders the
// same rows for docs/scenarios.md.
#pragma once

#include <functional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "ow/scenarios/scenario_schema.hpp"
#include "ow/scenarios/scenario_spec.hpp"
#include "yaml_reader.hpp"

namespace ow::scenarios {

template <class T>
class Table;

template <class T>
void readSection(Reader& r, const YAML::Node& node, const std::string& path, const Table<T>& table,
                 T& target);

/// An accessor through a chain of members: member(&A::b, &B::c)(a) is a.b.c (const or not).
template <class... Members>
auto member(Members... members) {
  return [=](auto& target) -> auto& {
    return (target.*....*members);
  };
}

/// One key of a section whose target is a T.
template <class T>
struct Key {
  std::string name;
  /// the docs' columns
  std::string type;
  std::string unit;
  std::string range;
  std::string description;
  /// the docs' default from the section's defaults
  std::function<std::string(const T&)> default_of;
  /// reads the value `node` at `path` into `target`; throws ScenarioError
  std::function<void(Reader&, const YAML::Node&, const std::string&, T&)> read;
};

/// The keys of one section, in the order errors list them ("expected one of a, b, c").
template <class T>
class Table {
 public:
  using Read = std::function<void(Reader&, const YAML::Node&, const std::string&, T&)>;

  /// A number in `range`.
  template <class At>
  Table& number(std::string name, At at, Range range, std::string unit, std::string description) {
    return add({std::move(name), "number", std::move(unit), range.interval(),
                std::move(description),
                [at](const T& d) { return formatNumber(std::invoke(at, d)); },
                [at, range](Reader& r, const YAML::Node& v, const std::string& p, T& t) {
                  std::invoke(at, t) = r.number(v, p, range);
                }});
  }

  /// An integer in [lo, hi], stored in the field's own integer type.
  template <class At>
  Table& integer(std::string name, At at, long long lo, long long hi, std::string unit,
                 std::string description) {
    return add({std::move(name), "integer", std::move(unit),
                "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]", std::move(description),
                [at](const T& d) { return std::to_string(std::invoke(at, d)); },
                [at, lo, hi](Reader& r, const YAML::Node& v, const std::string& p, T& t) {
                  auto& field = std::invoke(at, t);
                  field = static_cast<std::remove_reference_t<decltype(field)>>(
                      r.integer(v, p, lo, hi));
                }});
  }

  /// A 64-bit seed.
  template <class At>
  Table& seed(std::string name, At at, std::string description) {
    return add({std::move(name), "integer", "", "[0, 2⁶⁴ − 1]", std::move(description),
                [at](const T& d) { return std::to_string(std::invoke(at, d)); },
                [at](Reader& r, const YAML::Node& v, const std::string& p, T& t) {
                  std::invoke(at, t) = r.seed(v, p);
                }});
  }

  /// true or false.
  template <class At>
  Table& boolean(std::string name, At at, std::string description) {
    return add({std::move(name), "bool", "", "", std::move(description),
                [at](const T& d) { return std::string(std::invoke(at, d) ? "true" : "false"); },
                [at](Reader& r, const YAML::Node& v, const std::string& p, T& t) {
                  std::invoke(at, t) = r.boolean(v, p);
                }});
  }

  /// A non-empty string.
  template <class At>
  Table& text(std::string name, At at, std::string description) {
    return add({std::move(name), "string", "", "non-empty", std::move(description),
                [at](const T& d) {
                  // appended, not `"`" + s + "`"`: GCC 12 warns -Wrestrict there (bug 105329)
                  std::string out = "`";
                  return out.append(std::invoke(at, d)).append("`");
                },
                [at](Reader& r, const YAML::Node& v, const std::string& p, T& t) {
                  std::invoke(at, t) = r.text(v, p);
                }});
  }

  /// One of `options` (YAML spelling, value), in the order errors list them.
  template <class At, class V>
  Table& choice(std::string name, At at, std::vector<std::pair<std::string, V>> options,
                std::string description) {
    std::vector<std::string> names;
    for (const auto& o : options) names.push_back(o.first);
    return add({std::move(name), choiceType(names), "", "", std::move(description),
                [at, options](const T& d) {
                  for (const auto& o : options) {
                    if (o.second == std::invoke(at, d)) return "`" + o.first + "`";
                  }
                  return std::string("?");
                },
                [at, options, names](Reader& r, const YAML::Node& v, const std::string& p, T& t) {
                  std::invoke(at, t) =
                      options[static_cast<std::size_t>(r.choice(v, p, names))].second;
                }});
  }

  /// A sensor preset of a T with members `preset` (its YAML name) and `config` (what the harness
  /// gets): `options` are (name, the preset's config); readPresetSection() reads it first.
  template <class Config>
  Table& preset(std::vector<std::pair<std::string, std::function<Config()>>> options,
                std::string description) {
    std::vector<std::string> names;
    for (const auto& o : options) names.push_back(o.first);
    return add({"preset", choiceType(names), "", "", std::move(description),
                [](const T& d) { return "`" + d.preset + "`"; },
                [options, names](Reader& r, const YAML::Node& v, const std::string& p, T& t) {
                  const auto& o = options[static_cast<std::size_t>(r.choice(v, p, names))];
                  t.preset = o.first;
                  t.config = o.second();
                }});
  }

  /// [x, y, z], each in `range`.
  template <class At>
  Table& vector3(std::string name, At at, Range range, std::string unit, std::string description) {
    return add({std::move(name), "[x, y, z]", std::move(unit), "each " + range.interval(),
                std::move(description),
                [at](const T& d) {
                  const auto& v = std::invoke(at, d);
                  return "[" + formatNumber(v.x()) + ", " + formatNumber(v.y()) + ", " +
                         formatNumber(v.z()) + "]";
                },
                [at, range](Reader& r, const YAML::Node& v, const std::string& p, T& t) {
                  std::invoke(at, t) = r.vector3(v, p, range);
                }});
  }

  /// A map read with `sub` into the field `at`; the docs spell its keys in this row when
  /// `inline_docs` (e.g. `{kp, kd}`), else in the sub-table's own section.
  template <class U, class At>
  Table& section(std::string name, At at, const Table<U>& sub, std::string description,
                 bool inline_docs = false) {
    Key<T> key{std::move(name),
               "map",
               "",
               "",
               std::move(description),
               [](const T&) { return std::string(); },
               [at, sub](Reader& r, const YAML::Node& v, const std::string& p, T& t) {
                 readSection(r, v, p, sub, std::invoke(at, t));
               }};
    if (inline_docs) {
      key.type = "`{" + joinKeys(sub.names()) + "}`";
      key.range = sub.inlineRanges();
      key.default_of = [at, sub](const T& d) { return sub.inlineDefaults(std::invoke(at, d)); };
    }
    return add(std::move(key));
  }

  /// Any other key: the docs' type, unit, default and range as given, the reader as given.
  Table& custom(std::string name, std::string type, std::string unit, std::string default_text,
                std::string range, std::string description, Read read) {
    return add({std::move(name), std::move(type), std::move(unit), std::move(range),
                std::move(description), [default_text](const T&) { return default_text; },
                std::move(read)});
  }

  /// Replaces the docs' default of the last key (e.g. "**required**").
  Table& defaultText(std::string text) {
    keys_.back().default_of = [text](const T&) { return text; };
    return *this;
  }

  /// The docs' default of the last key of a sensor table: "preset (`bmi088`: VALUE)".
  Table& presetDefault() {
    keys_.back().default_of = [f = keys_.back().default_of](const T& d) {
      return "preset (`" + d.preset + "`: " + f(d) + ")";
    };
    return *this;
  }

  /// Runs `check` on the target after the last key was read (e.g. normalize a direction).
  Table& then(Read check) {
    keys_.back().read = [read = keys_.back().read, check](Reader& r, const YAML::Node& v,
                                                          const std::string& p, T& t) {
      read(r, v, p, t);
      check(r, v, p, t);
    };
    return *this;
  }

  const std::vector<Key<T>>& keys() const { return keys_; }

  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const Key<T>& k : keys_) out.push_back(k.name);
    return out;
  }

  const Key<T>* find(const std::string& name) const {
    for (const Key<T>& k : keys_) {
      if (k.name == name) return &k;
    }
    return nullptr;
  }

  /// The section's rows for the docs, defaults taken from `defaults`.
  SectionDoc doc(std::string path, const T& defaults) const {
    SectionDoc out{std::move(path), {}};
    for (const Key<T>& k : keys_) {
      out.keys.push_back({k.name, k.type, k.unit, k.default_of(defaults), k.range, k.description});
    }
    return out;
  }

  /// "kp [0, 100000] N·m/rad, kd [0, 10000] N·m·s/rad": the keys' ranges in one cell.
  std::string inlineRanges() const {
    std::string out;
    for (const Key<T>& k : keys_) {
      out +=
          (out.empty() ? "" : ", ") + k.name + " " + k.range + (k.unit.empty() ? "" : " ") + k.unit;
    }
    return out;
  }

  /// "`{kp: 3000, kd: 50}`": the keys' defaults in one cell.
  std::string inlineDefaults(const T& defaults) const {
    std::string out;
    for (const Key<T>& k : keys_) {
      out += (out.empty() ? "" : ", ") + k.name + ": " + k.default_of(defaults);
    }
    return "`{" + out + "}`";
  }

 private:
  static std::string choiceType(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "`" : " | `") + n + "`";
    return out;
  }

  Table& add(Key<T> key) {
    keys_.push_back(std::move(key));
    return *this;
  }

  std::vector<Key<T>> keys_;
};

/// Reads the map `node` at `path` into `target` with `table`, in document order: a key not in the
/// table, a duplicate or a bad value is a ScenarioError.
template <class T>
void readSection(Reader& r, const YAML::Node& node, const std::string& path, const Table<T>& table,
                 T& target) {
  r.forEach(node, path, table.names(),
            [&](const std::string& k, const YAML::Node& v, const std::string& p) {
              table.find(k)->read(r, v, p, target);
            });
}

/// Reads a sensor section (a table with a preset key): every key is checked in document order,
/// then the preset is applied first and the other keys on top of it, whatever their order.
template <class T>
void readPresetSection(Reader& r, const YAML::Node& node, const std::string& path,
                       const Table<T>& table, T& target) {
  T checked = target;
  readSection(r, node, path, table, checked);  // every error, in document order
  if (!node.IsMap()) return;                   // null: all defaults
  const Key<T>& preset = *table.find("preset");
  const YAML::Node& map = node;
  if (const YAML::Node p = map["preset"]; p.IsDefined()) {
    preset.read(r, p, child(path, "preset"), target);
  }
  r.forEach(node, path, table.names(),
            [&](const std::string& k, const YAML::Node& v, const std::string& p) {
              if (k != "preset") table.find(k)->read(r, v, p, target);
            });
}

/// The scenario in `root` (a map or null), defaults filled in: every section by its table (in
/// document order), then the defaults that are other keys' values, then the checks across keys.
/// Throws ScenarioError at the first problem.
ScenarioSpec readScenario(Reader& r, const YAML::Node& root, const std::string& default_name);

}  // namespace ow::scenarios

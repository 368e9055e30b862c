// Loading: the YAML text parsed, the --set overrides written into its tree (with their
// provenance, for errors), then readScenario() (scenario_schema.cpp) reads the sections by their
// tables.
#include "ow/scenarios/scenario_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <charconv>

#include "ow/estimator/input_limits.hpp"

#include "schema_table.hpp"
#include "yaml_reader.hpp"

namespace ow::scenarios {
namespace {

using Node = YAML::Node;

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


/// The spec of the parsed document `root` (null: all defaults) with the overrides applied.
ScenarioSpec load(Node root, const std::string& source, const std::string& default_name,
                  const std::vector<std::string>& overrides) {
  Context ctx(source);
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
  // a regular file within the size limit, checked before it is read (yaml-cpp's tree of a list
  // takes some 240 times the text: a 50 MB one took 12.2 GB)
  std::string text;
  try {
    text = ow::readInputFile(path, "a scenario YAML file", kMaxScenarioFileBytes);
  } catch (const ow::InputFileError& e) {
    throw ScenarioError(e.what());
  }
  // a file of comments only is as empty as one of no bytes: not a scenario of defaults
  Node root = parseYaml(text, path.string());
  if (root.IsNull()) {
    throw ScenarioError(path.string() +
                        ":1:1: (document): expected a map of scenario keys, got an empty "
                        "document");
  }
  ScenarioSpec spec = load(root, path.string(), path.stem().string(), overrides);
  spec.source_path = path;
  return spec;
}

ScenarioSpec loadScenarioString(const std::string& text, const std::string& source_name,
                                const std::vector<std::string>& overrides) {
  return load(parseYaml(text, source_name), source_name,
              std::filesystem::path(source_name).stem().string(), overrides);
}

}  // namespace ow::scenarios

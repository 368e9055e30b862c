// The scenario schema as data: every section's keys with type, unit, default, range and a one-line
// description, rendered from the very tables the loader reads YAML with (scenario_loader.hpp), so
// the key list of an "unknown key" error and the docs cannot disagree. docs/scenarios.md's key
// tables are markdownTable() of these sections, each after a `<!-- schema: PATH -->` line; the
// test ScenarioSchema.DocsTablesAreTheLoaderTables keeps them equal.
#pragma once

#include <string>
#include <vector>

namespace ow::scenarios {

/// One key of a section as the docs show it.
struct KeyDoc {
  std::string key;
  /// "number", "integer", "bool", "string", "[x, y, z]", "map", "`a` | `b` | `c`" (a choice) …
  std::string type;
  /// SI unit, empty when none
  std::string unit;
  /// the value in a default scenario ("preset" for a sensor override, "**required**" …)
  std::string default_value;
  /// "(0, 600]", "≥ 0", "each [−2, 2]", "non-empty" …; empty when the type says it all
  std::string range;
  std::string description;
};

/// One section: its key path ("(document)" for the top level, "pushes[i]", "sensors.imu" …) and
/// keys, in
/// the order the loader's errors list them.
struct SectionDoc {
  std::string path;
  std::vector<KeyDoc> keys;
};

/// Every section with its own table, top level first, in the docs' order.
const std::vector<SectionDoc>& scenarioSchema();

/// The Markdown table of `section`: a header line, the separator, one line per key, each ending
/// in '\n'; '|' inside a cell is written "\|".
std::string markdownTable(const SectionDoc& section);

}  // namespace ow::scenarios

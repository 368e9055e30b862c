// docs/scenarios.md against the loader's tables (scenario_schema.hpp): every `<!-- schema: PATH
// -->` line is followed by the Markdown table of that section, key by key and cell by cell, and
// every section of the schema has exactly one such table. So a key cannot be documented and unknown
// to the loader, or known and undocumented, and its type, unit, default and range are the ones the
// loader applies. On a mismatch the test names each difference and writes the docs with every
// table regenerated next to the test binary (scenarios.md.generated: diff it, copy it over).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "ow/scenarios/robot_description.hpp"
#include "ow/scenarios/scenario_loader.hpp"
#include "ow/scenarios/scenario_schema.hpp"

namespace {

using ow::scenarios::KeyDoc;
using ow::scenarios::scenarioSchema;
using ow::scenarios::SectionDoc;

const std::string kMarker = "<!-- schema: ";

std::vector<std::string> readLines(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(' ');
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(' ') - b + 1);
}

/// The cells of a Markdown table line "| a | b \| c |" → {"a", "b | c"}.
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  for (std::size_t i = 1; i < line.size(); ++i) {  // after the leading '|'
    if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '|') {
      cell += '|';
      ++i;
    } else if (line[i] == '|') {
      out.push_back(trim(cell));
      cell.clear();
    } else {
      cell += line[i];
    }
  }
  return out;
}

/// One documented table: the marker's line (1-based) and the table's lines after it.
struct DocTable {
  int line = 0;
  std::vector<std::string> rows;
};

/// PATH → its table, for every marker of the docs; a repeated marker is reported in `errors`.
std::map<std::string, DocTable> docTables(const std::vector<std::string>& lines,
                                          std::vector<std::string>& errors) {
  std::map<std::string, DocTable> out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].rfind(kMarker, 0) != 0) continue;
    const std::string path =
        lines[i].substr(kMarker.size(), lines[i].find(" -->") - kMarker.size());
    DocTable t{static_cast<int>(i) + 1, {}};
    for (std::size_t j = i + 1; j < lines.size() && lines[j].rfind('|', 0) == 0; ++j) {
      t.rows.push_back(lines[j]);
    }
    if (!out.emplace(path, t).second) {
      errors.push_back("line " + std::to_string(t.line) + ": a second table of '" + path + "'");
    }
  }
  return out;
}

/// The differences between the documented table `doc` and the loader's `section`.
void compare(const std::string& name, const SectionDoc& section, const DocTable& doc,
             std::vector<std::string>& errors) {
  const std::string where =
      "docs/" + name + ":" + std::to_string(doc.line) + ": schema '" + section.path + "': ";
  const std::vector<std::string> expected = [&] {
    std::vector<std::string> lines;
    std::istringstream in(ow::scenarios::markdownTable(section));
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    return lines;
  }();
  if (doc.rows.size() < 2 || doc.rows[0] != expected[0] || doc.rows[1] != expected[1]) {
    errors.push_back(where + "the header must be\n" + expected[0] + "\n" + expected[1]);
    return;
  }
  std::map<std::string, std::vector<std::string>> documented;
  std::vector<std::string> doc_order;
  for (std::size_t i = 2; i < doc.rows.size(); ++i) {
    std::vector<std::string> c = cells(doc.rows[i]);
    const std::string key = c.empty() ? "" : c[0];
    documented[key] = c;
    doc_order.push_back(key);
  }
  std::vector<std::string> known_order;
  for (std::size_t i = 0; i < section.keys.size(); ++i) {
    const KeyDoc& k = section.keys[i];
    const std::string key = "`" + k.key + "`";
    known_order.push_back(key);
    const auto it = documented.find(key);
    if (it == documented.end()) {
      errors.push_back(where + "key " + key + " is known to the loader but not documented");
      continue;
    }
    const std::vector<std::string> want = cells(expected[i + 2]);
    const char* const columns[] = {"key", "type", "unit", "default", "range", "description"};
    for (std::size_t c = 1; c < want.size(); ++c) {
      const std::string got = c < it->second.size() ? it->second[c] : "(missing)";
      if (got != want[c]) {
        errors.push_back(where + key + ": " + columns[c] + " is '" + want[c] +
                         "' in the loader, '" + got + "' in the docs");
      }
    }
  }
  const std::set<std::string> known(known_order.begin(), known_order.end());
  for (const std::string& key : doc_order) {
    if (known.count(key) == 0) {
      errors.push_back(where + "key " + key + " is documented but unknown to the loader");
    }
  }
  if (errors.empty() && doc_order != known_order) {
    errors.push_back(where + "the keys must be in the loader's order (the order errors list)");
  }
}

/// `lines` with every marked table replaced by the loader's.
std::string regenerated(const std::vector<std::string>& lines,
                        const std::vector<SectionDoc>& schema) {
  std::map<std::string, const SectionDoc*> by_path;
  for (const SectionDoc& s : schema) by_path[s.path] = &s;
  std::string out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    out += lines[i] + "\n";
    if (lines[i].rfind(kMarker, 0) != 0) continue;
    const std::string path =
        lines[i].substr(kMarker.size(), lines[i].find(" -->") - kMarker.size());
    if (by_path.count(path) == 0) continue;
    out += ow::scenarios::markdownTable(*by_path[path]);
    while (i + 1 < lines.size() && lines[i + 1].rfind('|', 0) == 0) ++i;
  }
  return out;
}

/// Every marked table of docs/NAME equals its section of `schema`, and every section has one;
/// else a failure listing the differences, with the docs regenerated into NAME.generated.
void expectDocsTables(const std::string& name, const std::vector<SectionDoc>& schema) {
  const std::filesystem::path docs = std::filesystem::path(OWCOMM_SOURCE_DIR) / "docs" / name;
  const std::vector<std::string> lines = readLines(docs);
  ASSERT_FALSE(lines.empty()) << docs;
  std::vector<std::string> errors;
  const std::map<std::string, DocTable> tables = docTables(lines, errors);
  std::set<std::string> sections;
  for (const SectionDoc& s : schema) {
    sections.insert(s.path);
    const auto it = tables.find(s.path);
    if (it == tables.end()) {
      errors.push_back("docs/" + name + ": no table of section '" + s.path + "' (a line " +
                       kMarker + s.path + " --> followed by it)");
    } else {
      compare(name, s, it->second, errors);
    }
  }
  for (const auto& [path, t] : tables) {
    if (sections.count(path) == 0) {
      errors.push_back("docs/" + name + ":" + std::to_string(t.line) + ": section '" + path +
                       "' is documented but the loader has no such table");
    }
  }
  if (!errors.empty()) {
    const std::string out = name + ".generated";
    std::ofstream(out) << regenerated(lines, schema);
    std::string all;
    for (const std::string& e : errors) all += "\n  " + e;
    ADD_FAILURE() << errors.size() << " difference(s) between docs/" << name
                  << " and the loader:" << all << "\nthe docs with the loader's tables: "
                  << std::filesystem::absolute(out).string();
  }
}

TEST(ScenarioSchema, DocsTablesAreTheLoaderTables) {
  expectDocsTables("scenarios.md", scenarioSchema());
}

TEST(ScenarioSchema, RobotDocsTablesAreTheRobotLoaderTables) {
  expectDocsTables("robots.md", ow::scenarios::robotSchema());
}

TEST(ScenarioSchema, EveryKeyListOfAnErrorIsATable) {
  // the loader's "expected one of ..." is the section's table, in table order
  for (const SectionDoc& s : scenarioSchema()) {
    if (s.keys.size() > 10 || s.path.find("[i]") != std::string::npos) continue;
    std::string list;
    for (const KeyDoc& k : s.keys) list += (list.empty() ? "" : ", ") + k.key;
    std::string yaml = s.path.empty() ? "" : s.path;
    // a placeholder segment (expect.<metric>) stands for any of its keys: take a real one
    if (const auto at = yaml.find("<metric>"); at != std::string::npos) {
      yaml.replace(at, std::string("<metric>").size(), "dcm_est_rmse_m");
    }
    std::string text, indent;
    for (std::size_t b = 0, e; b < yaml.size(); b = e + 1) {
      e = yaml.find('.', b);
      if (e == std::string::npos) e = yaml.size();
      text += indent + yaml.substr(b, e - b) + ":\n";
      indent += "  ";
    }
    text += indent + "not_a_key: 1\n";
    try {
      ow::scenarios::loadScenarioString(text, "s.yaml");
      ADD_FAILURE() << "section '" << s.path << "' accepted an unknown key";
    } catch (const ow::scenarios::ScenarioError& e) {
      EXPECT_NE(std::string(e.what()).find("expected one of " + list + ", got unknown key"),
                std::string::npos)
          << e.what();
    }
  }
}

}  // namespace

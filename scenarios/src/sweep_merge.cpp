#include "ow/scenarios/sweep_merge.hpp"

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "ow/estimator/input_limits.hpp"
#include "ow/scenarios/scenario_loader.hpp"
#include "ow/scenarios/sweep.hpp"

namespace ow::scenarios {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

constexpr const char* kKind = "a sweep's JSON-lines file";
/// duplicates named one by one in a refusal; the rest are counted
constexpr std::size_t kMaxNamedDuplicates = 10;

/// Where a line came from: "FILE:LINE".
struct Location {
  const fs::path* file = nullptr;
  std::size_t line = 0;
  std::string text() const { return file->string() + ":" + std::to_string(line); }
};

/// One checked line: its head and its text.
struct Line {
  std::string sweep_id;
  std::size_t index = 0;
  std::size_t n_points = 0;
  Location at;
  std::string text;
};

[[noreturn]] void malformed(const Location& at, const std::string& what) {
  throw ScenarioError(at.text() + ": " + what);
}

/// The value of key `key` of `j` as a non-negative integer (at least `min`).
std::size_t countOf(const Json& j, const char* key, std::size_t min, const Location& at) {
  const auto it = j.find(key);
  if (it == j.end()) malformed(at, std::string(key) + ": expected an integer, got no such key");
  if (!it->is_number_unsigned() || it->get<std::uint64_t>() < min) {
    malformed(at, std::string(key) + ": expected an integer >= " + std::to_string(min) + ", got " +
                      it->dump());
  }
  return static_cast<std::size_t>(it->get<std::uint64_t>());
}

/// Checks one line of a sweep file (docs/sweeps.md, "Line format") and returns its head.
Line parseLine(const std::string& text, const Location& at) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::parse_error& e) {
    malformed(at,
              "expected one JSON object per line, got a syntax error: " + std::string(e.what()));
  }
  if (!j.is_object()) malformed(at, "expected a JSON object, got " + std::string(j.type_name()));
  Line line{{}, 0, 0, at, text};
  const auto id = j.find("sweep_id");
  if (id == j.end() || !id->is_string() || id->get<std::string>().empty()) {
    malformed(at, "sweep_id: expected a non-empty string (a line of owcomm sweep), got " +
                      (id == j.end() ? std::string("no such key") : id->dump()));
  }
  line.sweep_id = id->get<std::string>();
  line.index = countOf(j, "index", 0, at);
  line.n_points = countOf(j, "n_points", 1, at);
  if (line.index >= line.n_points) {
    malformed(at, "index: expected less than n_points (" + std::to_string(line.n_points) +
                      "), got " + std::to_string(line.index));
  }
  const auto shard_text = j.find("shard");
  if (shard_text == j.end() || !shard_text->is_string()) {
    malformed(at, "shard: expected a string \"i/N\", got " +
                      (shard_text == j.end() ? std::string("no such key") : shard_text->dump()));
  }
  Shard shard;
  try {
    shard = parseShard(shard_text->get<std::string>());
  } catch (const std::invalid_argument& e) {
    malformed(at, std::string("shard: ") + e.what());
  }
  if (!shard.owns(line.index)) {
    malformed(at, "shard: expected the shard of point " + std::to_string(line.index) + ", got " +
                      shard_text->get<std::string>() + " (index mod N != i)");
  }
  return line;
}

/// Sizes of the files, checked before any is read: each a regular file within
/// kMaxSweepFileBytes (0 bytes allowed), all together within kMaxMergeBytes.
std::vector<std::uintmax_t> checkSizes(const std::vector<fs::path>& files) {
  std::vector<std::uintmax_t> sizes;
  std::uintmax_t total = 0;
  for (const fs::path& f : files) {
    std::error_code ec;
    const bool empty_file = fs::is_regular_file(f, ec) && fs::file_size(f, ec) == 0 && !ec;
    try {
      sizes.push_back(empty_file ? 0 : ow::checkInputFile(f, kKind, kMaxSweepFileBytes));
    } catch (const ow::InputFileError& e) {
      throw ScenarioError(e.what());
    }
    total += sizes.back();
  }
  if (total > kMaxMergeBytes) {
    throw ScenarioError("expected shard files of at most " + std::to_string(kMaxMergeBytes) +
                        " bytes together (the limit, docs/scenarios.md \"Input limits\"), got " +
                        std::to_string(total) + " bytes in " + std::to_string(files.size()) +
                        " files");
  }
  return sizes;
}

/// Every line of `file` (its size checked already; an empty file has none).
void readLines(const fs::path& file, std::uintmax_t size, std::vector<Line>& lines) {
  if (size == 0) return;
  std::string text;
  try {
    text = ow::readInputFile(file, kKind, kMaxSweepFileBytes);
  } catch (const ow::InputFileError& e) {
    throw ScenarioError(e.what());
  }
  std::size_t start = 0, number = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    ++number;
    std::string line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const Location at{&file, number};
    if (line.empty()) malformed(at, "expected a JSON object, got an empty line");
    lines.push_back(parseLine(line, at));
    start = end + 1;
  }
}

/// Refuses lines of two sweeps: the first line whose sweep_id or n_points differs from line 1's.
void checkOneSweep(const std::vector<Line>& lines) {
  const Line& first = lines.front();
  for (const Line& l : lines) {
    if (l.sweep_id != first.sweep_id) {
      throw MergeRefused("lines of different sweeps: " + l.at.text() + " has sweep_id " +
                         l.sweep_id + ", " + first.at.text() + " has " + first.sweep_id);
    }
    if (l.n_points != first.n_points) {
      throw MergeRefused("one sweep with two sizes: " + l.at.text() + " has n_points " +
                         std::to_string(l.n_points) + ", " + first.at.text() + " has " +
                         std::to_string(first.n_points));
    }
  }
}

/// The lines by index; refuses a point that appears twice, naming each (up to
/// kMaxNamedDuplicates) with both places.
std::vector<const Line*> byIndex(const std::vector<Line>& lines, std::size_t n_points) {
  std::vector<const Line*> slot(n_points, nullptr);
  std::vector<std::string> named;
  std::size_t duplicates = 0;
  for (const Line& l : lines) {
    const Line*& s = slot[l.index];
    if (s == nullptr) {
      s = &l;
      continue;
    }
    if (++duplicates <= kMaxNamedDuplicates) {
      named.push_back("point " + std::to_string(l.index) + " at " + s->at.text() + " and " +
                      l.at.text());
    }
  }
  if (duplicates == 0) return slot;
  std::string what = std::to_string(duplicates) + " duplicated point" +
                     (duplicates == 1 ? "" : "s") + " (a shard given twice?): ";
  for (std::size_t i = 0; i < named.size(); ++i) what += (i == 0 ? "" : "; ") + named[i];
  if (duplicates > named.size()) {
    what += "; and " + std::to_string(duplicates - named.size()) + " more";
  }
  throw MergeRefused(what);
}

}  // namespace

MergeResult mergeSweepFiles(const std::vector<fs::path>& files, const MergeOptions& options) {
  // sizes first, then every line checked
  const std::vector<std::uintmax_t> sizes = checkSizes(files);
  std::vector<Line> lines;
  for (std::size_t i = 0; i < files.size(); ++i) readLines(files[i], sizes[i], lines);
  if (lines.empty()) throw MergeRefused("nothing to merge: the files hold no line");

  // one sweep, each point once
  checkOneSweep(lines);
  MergeResult result;
  result.sweep_id = lines.front().sweep_id;
  result.n_points = lines.front().n_points;
  const std::vector<const Line*> slot = byIndex(lines, result.n_points);

  // the points missing: refused unless allowed
  for (std::size_t i = 0; i < slot.size(); ++i) {
    if (slot[i] == nullptr) result.missing.push_back(i);
  }
  if (!result.missing.empty() && !options.allow_missing) {
    throw MergeRefused(std::to_string(result.missing.size()) + " of " +
                       std::to_string(result.n_points) + " points missing: " +
                       formatIndexRanges(result.missing) + " (--allow-missing merges the rest)");
  }

  // the lines in index order, as they were
  for (const Line* l : slot) {
    if (l != nullptr) result.lines.push_back(l->text);
  }
  return result;
}

std::string formatIndexRanges(const std::vector<std::size_t>& indices) {
  std::string text;
  for (std::size_t i = 0; i < indices.size();) {
    std::size_t j = i;
    while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1) ++j;
    // appended piece by piece: GCC 12 warns (-Wrestrict) on "-" + std::string here
    if (!text.empty()) text += ", ";
    text += std::to_string(indices[i]);
    if (j > i) {
      text += '-';
      text += std::to_string(indices[j]);
    }
    i = j + 1;
  }
  return text;
}

}  // namespace ow::scenarios

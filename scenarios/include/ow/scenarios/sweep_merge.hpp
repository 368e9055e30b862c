// Merging the shard files of one sweep (`owcomm merge`): every line of every file is checked
// (one JSON object with sweep_id, index, shard, n_points: sweepLineHead()), the lines must all
// come from one sweep, no point may appear twice and, unless allowed, none may be missing; the
// result is the lines sorted by point index. docs/sweeps.md describes the format and the checks.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace ow::scenarios {

/// largest shard file `owcomm merge` reads (bytes): a grid point's line takes about 1.2 KB, a
/// capturability direction's 2 KB, so some 50 000 points per file
inline constexpr std::uintmax_t kMaxSweepFileBytes = std::uintmax_t{64} << 20;
/// largest sum of the shard files of one merge (bytes): the merged lines are held in memory
inline constexpr std::uintmax_t kMaxMergeBytes = std::uintmax_t{256} << 20;

/// A merge refused although every line is well formed: lines of different sweeps, a point twice,
/// points missing (without allow_missing), no line at all. what() names the points and file:line.
class MergeRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct MergeOptions {
  /// write the points present when some are missing (they are still reported)
  bool allow_missing = false;
};

struct MergeResult {
  /// the lines, sorted by index, each without its newline: the input's text
  std::vector<std::string> lines;
  std::string sweep_id;
  std::size_t n_points = 0;
  /// indices in [0, n_points) no file has, ascending
  std::vector<std::size_t> missing;
};

/// Reads and checks the shard files (each a regular file of at most kMaxSweepFileBytes, empty
/// allowed: a shard without points; all together at most kMaxMergeBytes; sizes checked before
/// anything is read) and merges their lines. Throws ScenarioError "FILE:LINE: KEY: expected …,
/// got …" for a file refused by its kind or size or a malformed line (the first), MergeRefused
/// for a refused merge.
MergeResult mergeSweepFiles(const std::vector<std::filesystem::path>& files,
                            const MergeOptions& options = {});

/// Ascending indices as ranges: {0, 1, 2, 5, 7, 8} → "0-2, 5, 7-8".
std::string formatIndexRanges(const std::vector<std::size_t>& indices);

}  // namespace ow::scenarios

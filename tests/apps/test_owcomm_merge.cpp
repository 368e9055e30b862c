// `owcomm sweep` lines and `owcomm merge`, end to end through the binary on a small grid of
// short runs (each point 0.3 s of simulation): the lines carry one sweep id across shards and a
// different one for another sweep; the shards merged equal the unsharded sweep; a shard given
// twice, an incomplete set, two sweeps mixed and malformed lines are refused with exit 1 / 3
// naming the points and file:line; --flat writes the metrics at the top level.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include "captured_command.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

using ow::test::readTextFile;

/// One scratch folder for the whole suite (the sweeps are made once), removed at its end.
const fs::path& scratch() {
  static const fs::path path = [] {
    const fs::path p = fs::temp_directory_path() / ("owcomm-merge-" + std::to_string(getpid()));
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
  }();
  return path;
}

using Result = ow::test::CommandResult;

/// `owcomm ARGS`, at most 120 s.
Result owcomm(const std::string& args) {
  return ow::test::runCaptured(
      "exec timeout 120 '" + ow::test::owcommUnderTest(OWCOMM_BINARY) + "' " + args, scratch());
}

/// `p` in single quotes for the shell (appended piece by piece: GCC 12 warns, -Wrestrict, on
/// "'" + std::string here).
std::string q(const fs::path& p) {
  std::string quoted = "'";
  quoted += p.string();
  quoted += '\'';
  return quoted;
}

std::vector<Json> parseLines(const std::string& text) {
  std::vector<Json> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(Json::parse(l));
  return lines;
}

/// A line without what differs between runs of one point (the shard, the wall time).
Json comparable(Json line) {
  line.erase("shard");
  line.erase("wall_time_s");
  return line;
}

constexpr const char* kGrid = "--grid seed=1..5 --set duration_s=0.3 --set settle_s=0.1";
/// another sweep: the same grid on runs 50 ms shorter
constexpr const char* kOtherGrid = "--grid seed=1..5 --set duration_s=0.25 --set settle_s=0.1";

class OwcommMerge : public ::testing::Test {
 protected:
  /// the sweep unsharded, and as shards 0/2, 1/2 (made once for the suite)
  static void SetUpTestSuite() {
    const std::string sweep = "sweep " + q(scenario()) + " " + kGrid + " --jobs 2";
    ASSERT_EQ(owcomm(sweep + " --out " + q(scratch() / "all.jsonl")).code, 0);
    for (int i = 0; i < 2; ++i) {
      const Result r =
          owcomm(sweep + " --shard " + std::to_string(i) + "/2 --out " + q(OwcommMerge::shard(i)));
      ASSERT_EQ(r.code, 0) << r.err;
    }
  }
  static void TearDownTestSuite() { fs::remove_all(scratch()); }
  static fs::path scenario() { return fs::path(OWCOMM_SOURCE_DIR) / "scenarios/standing.yaml"; }
  static fs::path shard(int i) {
    fs::path name = scratch() / "s";
    name += std::to_string(i);  // not "s" + std::to_string(i): GCC 12's -Wrestrict false positive
    name += ".jsonl";
    return name;
  }
};

TEST_F(OwcommMerge, LinesCarryTheSweepIdPointShardAndSize) {
  const std::vector<Json> all = parseLines(readTextFile(scratch() / "all.jsonl"));
  const std::vector<Json> s1 = parseLines(readTextFile(shard(1)));
  ASSERT_EQ(all.size(), 5u);
  ASSERT_EQ(s1.size(), 2u);
  for (std::size_t i = 0; i < all.size(); ++i) {
    EXPECT_EQ(all[i]["index"], i);
    EXPECT_EQ(all[i]["shard"], "0/1");
    EXPECT_EQ(all[i]["n_points"], 5);
    EXPECT_EQ(all[i]["sweep_id"].get<std::string>().size(), 16u);
    EXPECT_EQ(all[i]["sweep_id"], all[0]["sweep_id"]);
    EXPECT_TRUE(all[i]["metrics"]["dcm_est_rmse_m"].is_number());
  }
  // the shard's lines: the same sweep, its own points
  EXPECT_EQ(s1[0]["sweep_id"], all[0]["sweep_id"]);
  EXPECT_EQ(s1[0]["index"], 1);
  EXPECT_EQ(s1[1]["index"], 3);
  EXPECT_EQ(s1[1]["shard"], "1/2");
  // another sweep (other grid, other overrides) has another id
  const Result other = owcomm("sweep " + q(scenario()) +
                              " --grid seed=1..1 --set duration_s=0.3 --set settle_s=0.1");
  ASSERT_EQ(other.code, 0) << other.err;
  EXPECT_NE(parseLines(other.out).at(0)["sweep_id"], all[0]["sweep_id"]);
  const Result another = owcomm("sweep " + q(scenario()) + " " + kOtherGrid + " --shard 4/5");
  ASSERT_EQ(another.code, 0) << another.err;
  EXPECT_NE(parseLines(another.out).at(0)["sweep_id"], all[0]["sweep_id"]);
}

TEST_F(OwcommMerge, ShardsMergedEqualTheUnshardedSweep) {
  const fs::path merged = scratch() / "merged.jsonl";
  const Result r = owcomm("merge " + q(shard(1)) + " " + q(shard(0)) + " --out " + q(merged));
  ASSERT_EQ(r.code, 0) << r.err;
  const std::vector<Json> a = parseLines(readTextFile(merged));
  const std::vector<Json> b = parseLines(readTextFile(scratch() / "all.jsonl"));
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(comparable(a[i]), comparable(b[i])) << "point " << i;  // metrics bit for bit
  }
  // stdout gets the same lines
  EXPECT_EQ(owcomm("merge " + q(shard(0)) + " " + q(shard(1))).out, readTextFile(merged));
}

TEST_F(OwcommMerge, AShardGivenTwiceIsRefusedNamingThePointsAndBothPlaces) {
  const Result r = owcomm("merge " + q(shard(0)) + " " + q(shard(1)) + " " + q(shard(0)));
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("3 duplicated points"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("point 0 at " + shard(0).string() + ":1 and " + shard(0).string() + ":1"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("point 4 at " + shard(0).string() + ":3"), std::string::npos) << r.err;
  // `cat s0 s0`: one file holding a shard twice
  const fs::path twice = scratch() / "twice.jsonl";
  std::ofstream(twice) << readTextFile(shard(0)) << readTextFile(shard(0));
  const Result c = owcomm("merge " + q(twice) + " " + q(shard(1)));
  EXPECT_EQ(c.code, 1);
  EXPECT_NE(c.err.find("point 2 at " + twice.string() + ":2 and " + twice.string() + ":5"),
            std::string::npos)
      << c.err;
}

TEST_F(OwcommMerge, AnIncompleteSetIsRefusedNamingTheMissingPoints) {
  const Result r = owcomm("merge " + q(shard(0)));
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("2 of 5 points missing: 1, 3"), std::string::npos) << r.err;
  // --allow-missing writes the others, still naming the missing ones
  const Result allowed = owcomm("merge --allow-missing " + q(shard(0)));
  EXPECT_EQ(allowed.code, 0);
  EXPECT_EQ(parseLines(allowed.out).size(), 3u);
  EXPECT_NE(allowed.err.find("2 of 5 points missing: 1, 3"), std::string::npos) << allowed.err;
}

TEST_F(OwcommMerge, LinesOfTwoSweepsAreRefused) {
  const fs::path other = scratch() / "other.jsonl";
  ASSERT_EQ(
      owcomm("sweep " + q(scenario()) + " " + kOtherGrid + " --shard 1/2 --out " + q(other)).code,
      0);
  const Result r = owcomm("merge " + q(shard(0)) + " " + q(other));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("lines of different sweeps: " + other.string() + ":1 has sweep_id "),
            std::string::npos)
      << r.err;
}

TEST_F(OwcommMerge, MalformedLinesAndFilesAreInputErrorsNamingFileAndLine) {
  const fs::path bad = scratch() / "bad.jsonl";
  const std::string first = readTextFile(shard(1)).substr(0, readTextFile(shard(1)).find('\n') + 1);
  std::ofstream(bad) << first << "{\"index\": 3}\n";
  Result r = owcomm("merge " + q(bad));
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find(bad.string() + ":2: sweep_id: expected a non-empty string"),
            std::string::npos)
      << r.err;
  std::ofstream(bad) << first << "not json\n";
  r = owcomm("merge " + q(bad));
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find(bad.string() + ":2: expected one JSON object per line"), std::string::npos)
      << r.err;
  // a point in the wrong shard's file (an edited line)
  std::string moved = first;
  moved.replace(moved.find("\"shard\":\"1/2\""), 13, "\"shard\":\"0/2\"");
  std::ofstream(bad) << moved;
  r = owcomm("merge " + q(bad));
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find(bad.string() + ":1: shard: expected the shard of point 1, got 0/2"),
            std::string::npos)
      << r.err;
  // the size limit, checked before reading (a sparse file: nothing is written)
  const fs::path huge = scratch() / "huge.jsonl";
  std::ofstream(huge).close();
  fs::resize_file(huge, (std::uintmax_t{64} << 20) + 1);
  r = owcomm("merge " + q(huge));
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("at most 67108864 bytes"), std::string::npos) << r.err;
  fs::remove(huge);
  r = owcomm("merge /dev/zero");
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("character device"), std::string::npos) << r.err;
  // an empty shard file has no points: the others merge
  const fs::path empty = scratch() / "empty.jsonl";
  std::ofstream(empty).close();
  EXPECT_EQ(owcomm("merge " + q(empty) + " " + q(shard(0)) + " " + q(shard(1))).code, 0);
  EXPECT_EQ(owcomm("merge").code, 2);  // no file: usage
}

TEST_F(OwcommMerge, FlatPutsTheMetricsAtTheTopLevel) {
  const Result r = owcomm("merge --flat " + q(shard(0)) + " " + q(shard(1)));
  ASSERT_EQ(r.code, 0) << r.err;
  const std::vector<Json> flat = parseLines(r.out);
  const std::vector<Json> nested = parseLines(readTextFile(scratch() / "all.jsonl"));
  ASSERT_EQ(flat.size(), nested.size());
  for (std::size_t i = 0; i < flat.size(); ++i) {
    EXPECT_FALSE(flat[i].contains("metrics"));
    for (const auto& [k, v] : nested[i]["metrics"].items()) EXPECT_EQ(flat[i][k], v) << k;
    EXPECT_EQ(flat[i]["index"], i);
  }
  // sweep --flat writes the same keys
  const Result s = owcomm("sweep " + q(scenario()) + " " + kGrid + " --shard 0/5 --flat");
  ASSERT_EQ(s.code, 0) << s.err;
  const Json line = parseLines(s.out).at(0);
  EXPECT_EQ(comparable(line), comparable(flat[0]));
}

}  // namespace

// The sweep's line head and identity: sweepId() is a function of what makes the sweep (scenario
// text and name, overrides, points) and of nothing else; flattenMetrics() keeps the line's order
// and refuses a clash; formatIndexRanges() writes the missing points of a merge as ranges.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "ow/scenarios/sweep.hpp"
#include "ow/scenarios/sweep_merge.hpp"

namespace {

using namespace ow::scenarios;
using Json = nlohmann::ordered_json;

SweepIdentity gridIdentity() {
  SweepIdentity id;
  id.mode = "grid";
  id.scenario_name = "standing";
  id.scenario_text = "name: standing\nduration_s: 4\n";
  id.sets = {"duration_s=0.3"};
  id.plan.grid = {parseGridAxis("seed=1..4")};
  return id;
}

TEST(Sweep, IdIsStableAndChangesWithEveryPartOfTheSweep) {
  const std::string id = sweepId(gridIdentity());
  EXPECT_EQ(id.size(), 16u);
  EXPECT_EQ(id.find_first_not_of("0123456789abcdef"), std::string::npos) << id;
  EXPECT_EQ(sweepId(gridIdentity()), id);
  // pinned: shards run by owcomm builds on different machines must agree, so a change of the
  // canonical text or of the hash (which changes every sweep id) has to be deliberate
  EXPECT_EQ(id, "6e265cab55d411da");
  const auto differs = [&](auto edit) {
    SweepIdentity other = gridIdentity();
    edit(other);
    return sweepId(other) != id;
  };
  EXPECT_TRUE(differs([](SweepIdentity& s) { s.mode = "capturability"; }));
  EXPECT_TRUE(differs([](SweepIdentity& s) { s.scenario_name = "standing2"; }));
  EXPECT_TRUE(differs([](SweepIdentity& s) { s.scenario_text += "# edited\n"; }));
  EXPECT_TRUE(differs([](SweepIdentity& s) { s.sets.push_back("settle_s=0.1"); }));
  EXPECT_TRUE(differs([](SweepIdentity& s) { s.plan.grid = {parseGridAxis("seed=1..5")}; }));
  EXPECT_TRUE(differs([](SweepIdentity& s) { s.plan.uniform = {parseUniformAxis("seed=1:2")}; }));
  // samples and the sweep seed only count with uniform axes (without, the points are the same)
  EXPECT_FALSE(differs([](SweepIdentity& s) { s.plan.seed = 7; }));
  SweepIdentity mc = gridIdentity();
  mc.plan.uniform = {parseUniformAxis("pushes[0].start_s=1:2")};
  const std::string mc_id = sweepId(mc);
  mc.plan.seed = 7;
  EXPECT_NE(sweepId(mc), mc_id);
}

TEST(Sweep, LineHeadNamesSweepPointShardAndSize) {
  const Json head = sweepLineHead("00ff", 6, Shard{2, 4}, 9);
  EXPECT_EQ(head.dump(), R"({"sweep_id":"00ff","index":6,"shard":"2/4","n_points":9})");
}

TEST(Sweep, FlattenMetricsPutsThemInPlaceAndRefusesAClash) {
  const Json line =
      Json::parse(R"({"index":1,"metrics":{"a_m":0.5,"fell":false},"all_passed":true})");
  EXPECT_EQ(flattenMetrics(line).dump(), R"({"index":1,"a_m":0.5,"fell":false,"all_passed":true})");
  const Json no_metrics = Json::parse(R"({"index":1,"error":"x"})");
  EXPECT_EQ(flattenMetrics(no_metrics), no_metrics);
  EXPECT_THROW(flattenMetrics(Json::parse(R"({"index":1,"metrics":{"index":2}})")),
               std::invalid_argument);
}

TEST(Sweep, IndexRangesAreCompact) {
  EXPECT_EQ(formatIndexRanges({}), "");
  EXPECT_EQ(formatIndexRanges({4}), "4");
  EXPECT_EQ(formatIndexRanges({0, 1, 2, 5, 7, 8}), "0-2, 5, 7-8");
}

}  // namespace

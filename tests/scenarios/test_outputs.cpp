// Outputs: AtomicFile leaves nothing on an exception and exactly the final file on commit; the
// CSV header is the documented column list and rows round-trip; summary.json carries every
// catalogue metric (null when absent), the expectations and all_passed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "ow/estimator/status.hpp"
#include "ow/scenarios/atomic_file.hpp"
#include "ow/scenarios/footstep_log.hpp"
#include "ow/scenarios/outputs.hpp"

namespace {

namespace fs = std::filesystem;
using ow::scenarios::AtomicFile;
using ow::scenarios::Source;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class OutputsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("owcomm_test_outputs_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // names of the files in the folder
  std::vector<std::string> listing() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }
  fs::path dir_;
};

TEST_F(OutputsTest, AtomicFileLeavesNothingOnException) {
  try {
    AtomicFile f(dir_ / "summary.json");
    f.write("{\"half\": ");
    EXPECT_EQ(listing(), std::vector<std::string>{"summary.json.partial"});  // never the final name
    throw std::runtime_error("simulated failure mid-run");
  } catch (const std::runtime_error&) {
  }
  EXPECT_TRUE(listing().empty());
}

TEST_F(OutputsTest, AtomicFileCommitLeavesTheFinalFileOnly) {
  {
    AtomicFile f(dir_ / "out.txt");
    f.write("hello\n");
    f.commit();
    EXPECT_TRUE(f.committed());
  }
  EXPECT_EQ(listing(), std::vector<std::string>{"out.txt"});
  EXPECT_EQ(slurp(dir_ / "out.txt"), "hello\n");
  // a new run of the same file removes the stale complete one at once
  {
    AtomicFile g(dir_ / "out.txt");
    EXPECT_EQ(listing(), std::vector<std::string>{"out.txt.partial"});
  }
  EXPECT_TRUE(listing().empty());
  EXPECT_THROW(AtomicFile(dir_ / "no_such_dir" / "x.txt"), std::runtime_error);
}

TEST_F(OutputsTest, AtomicFileMoveKeepsOneOwner) {
  AtomicFile a(dir_ / "m.txt");
  AtomicFile b(std::move(a));
  b.write("x");
  b.commit();
  EXPECT_EQ(slurp(dir_ / "m.txt"), "x");
}

TEST(Outputs, ColumnsAreTheDocumentedNames) {
  const std::vector<std::string>& c = ow::scenarios::timeseriesColumns();
  // 1 time + 5 sources × (com, comvel) × 3 + 7 DCM sources × 3 + 2 CoP + 3 push + 3 variance
  // + 3 × 2 CoM offset + 2 status
  ASSERT_EQ(c.size(), 1u + 30u + 21u + 2u + 3u + 3u + 6u + 2u);
  std::string header;
  for (const std::string& s : c) header += (header.empty() ? "" : ",") + s;
  EXPECT_EQ(header,
            "t,"
            "com_true_x,com_true_y,com_true_z,comvel_true_x,comvel_true_y,comvel_true_z,"
            "com_est_x,com_est_y,com_est_z,comvel_est_x,comvel_est_y,comvel_est_z,"
            "com_raw_x,com_raw_y,com_raw_z,comvel_raw_x,comvel_raw_y,comvel_raw_z,"
            "com_lpf_x,com_lpf_y,com_lpf_z,comvel_lpf_x,comvel_lpf_y,comvel_lpf_z,"
            "com_cmd_x,com_cmd_y,com_cmd_z,comvel_cmd_x,comvel_cmd_y,comvel_cmd_z,"
            "dcm_true_x,dcm_true_y,dcm_true_z,dcm_est_x,dcm_est_y,dcm_est_z,"
            "dcm_raw_x,dcm_raw_y,dcm_raw_z,dcm_lpf_x,dcm_lpf_y,dcm_lpf_z,"
            "dcm_cmd_x,dcm_cmd_y,dcm_cmd_z,dcm_lipm_x,dcm_lipm_y,dcm_lipm_z,"
            "dcm_plan_x,dcm_plan_y,dcm_plan_z,"
            "cop_true_x,cop_true_y,push_fx,push_fy,push_fz,"
            "dcm_est_var_x,dcm_est_var_y,dcm_est_var_z,"
            "com_offset_est_x,com_offset_est_y,com_offset_est_var_x,com_offset_est_var_y,"
            "com_offset_true_x,com_offset_true_y,"
            "status_est,status_cmd");
}

TEST_F(OutputsTest, TimeseriesWritesHeaderAndRowsInColumnOrder) {
  const fs::path path = dir_ / "timeseries.csv";
  {
    ow::scenarios::TimeseriesWriter w(path);
    ow::scenarios::TimeseriesRow row;
    row.t = 0.001;
    row.comOf(Source::kTrue) = {0.016, 0.0, 0.87};
    row.comvelOf(Source::kCmd) = {1.0, 2.0, 3.0};
    row.dcmOf(Source::kLipm) = {0.1234567891234, -0.5, 0.87};
    row.cop_true = {0.02, -0.01};
    row.push_force = {400.0, 0.0, 0.0};
    row.dcm_est_var = {1e-8, 2e-8, 3e-8};
    // bits 31 and 0: as a double in %.9g it would print 2.14748365e+09
    row.status_est = (1u << 31) | 1u;
    row.status_cmd = static_cast<std::uint32_t>(ow::UpdateFlag::kPositionGated);
    w.write(row);
    EXPECT_EQ(w.rows(), 1u);
    EXPECT_FALSE(fs::exists(path));  // only the partial exists until commit
    w.commit();
  }
  std::ifstream in(path);
  std::string header, line;
  std::getline(in, header);
  std::getline(in, line);
  EXPECT_EQ(header.substr(0, 24), "t,com_true_x,com_true_y,");
  // split the row and look values up by column name
  std::vector<std::string> cells;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
  const auto& cols = ow::scenarios::timeseriesColumns();
  ASSERT_EQ(cells.size(), cols.size());
  const auto at = [&](const std::string& name) {
    return cells[static_cast<std::size_t>(std::find(cols.begin(), cols.end(), name) -
                                          cols.begin())];
  };
  EXPECT_EQ(at("t"), "0.001");
  EXPECT_EQ(at("com_true_x"), "0.016");
  EXPECT_EQ(at("comvel_cmd_y"), "2");
  EXPECT_EQ(at("dcm_lipm_x"), "0.123456789");  // %.9g
  EXPECT_EQ(at("cop_true_y"), "-0.01");
  EXPECT_EQ(at("push_fx"), "400");
  EXPECT_EQ(at("dcm_est_var_z"), "3e-08");
  EXPECT_EQ(at("dcm_est_x"), "nan");  // not set = not available
  EXPECT_EQ(at("status_est"), "2147483649");
  EXPECT_EQ(at("status_cmd"), "4096");
}

TEST_F(OutputsTest, FootstepsCsvHasAHeaderAndALinePerRecord) {
  ow::scenarios::FootstepRecord planned;
  planned.kind = "walk";
  planned.index = 3;
  planned.foot = ow::walking::Side::kRight;
  planned.lift_s = 1.3;
  planned.land_s = 1.9;
  planned.plan = {{0.18, -0.1}, 0.25};
  planned.sole_half_length = 0.11;
  planned.sole_half_width = 0.06;
  ow::scenarios::FootstepRecord landed = planned;
  landed.landed = true;
  landed.landed_s = 1.901;
  landed.actual = {{0.21, -0.06}, 0.3};
  ow::scenarios::writeFootstepsCsv(dir_ / "footsteps.csv", {planned, landed});
  std::ifstream in(dir_ / "footsteps.csv");
  std::string header, a, b, end;
  std::getline(in, header);
  std::getline(in, a);
  std::getline(in, b);
  EXPECT_FALSE(std::getline(in, end));
  EXPECT_EQ(header,
            "kind,index,foot,lift_s,land_s,plan_x_m,plan_y_m,plan_yaw_rad,landed,landed_s,"
            "landed_x_m,landed_y_m,landed_yaw_rad,error_m,sole_half_length_m,sole_half_width_m");
  EXPECT_EQ(a, "walk,3,right,1.3,1.9,0.18,-0.1,0.25,0,nan,nan,nan,nan,nan,0.11,0.06");
  // the error is |(0.03, 0.04)| = 0.05
  EXPECT_EQ(b, "walk,3,right,1.3,1.9,0.18,-0.1,0.25,1,1.901,0.21,-0.06,0.3,0.05,0.11,0.06");
}

TEST_F(OutputsTest, InterruptedTimeseriesLeavesOnlyAPartialThenNothing) {
  {
    ow::scenarios::TimeseriesWriter w(dir_ / "timeseries.csv", {"t", "x"});
    const double row[2] = {0.0, 1.0};
    w.writeRow(row);
    EXPECT_THROW(w.writeRow(std::vector<double>{1.0}), std::invalid_argument);
    EXPECT_THROW(w.write(ow::scenarios::TimeseriesRow{}), std::logic_error);
  }  // no commit: as if the run had thrown
  EXPECT_TRUE(listing().empty());
}

TEST_F(OutputsTest, SummaryJsonHasEveryKey) {
  ow::scenarios::Summary s;
  s.scenario = "push_forward_40ns";
  s.seed = 7;
  s.model = "models/owcomm_humanoid.xml";
  s.metrics = {
      {"dcm_est_rmse_m", 0.0021}, {"fell", 0.0}, {"dcm_lpf_lag_s", NAN}, {"custom_metric", 3.0}};
  s.expectations =
      ow::scenarios::evaluateExpectations({{"dcm_est_rmse_m", ow::scenarios::ExpectOp::kMax, 0.003},
                                           {"fell", ow::scenarios::ExpectOp::kEquals, 0.0}},
                                          s.metrics);
  s.extra["pushes"] = {{{"start_s", 1.0}, {"impulse_ns", {40, 0, 0}}}};
  const fs::path path = dir_ / "summary.json";
  ow::scenarios::writeSummaryJson(path, s);
  EXPECT_EQ(listing(), std::vector<std::string>{"summary.json"});

  const nlohmann::json j = nlohmann::json::parse(slurp(path));
  EXPECT_EQ(j["schema"], "owcomm.summary/1");
  EXPECT_EQ(j["scenario"], "push_forward_40ns");
  EXPECT_EQ(j["seed"], 7);
  EXPECT_EQ(j["model"], "models/owcomm_humanoid.xml");
  EXPECT_DOUBLE_EQ(j["metrics"]["dcm_est_rmse_m"].get<double>(), 0.0021);
  EXPECT_EQ(j["metrics"]["fell"], false);                 // booleans stay booleans
  EXPECT_TRUE(j["metrics"]["dcm_lpf_lag_s"].is_null());   // NaN → null
  EXPECT_TRUE(j["metrics"]["dcm_raw_rmse_m"].is_null());  // absent catalogue metric → null
  EXPECT_EQ(j["metrics"]["custom_metric"], 3.0);
  for (const ow::scenarios::MetricInfo& m : ow::scenarios::metricCatalog()) {
    EXPECT_TRUE(j["metrics"].contains(m.name)) << m.name;
  }
  ASSERT_EQ(j["expectations"].size(), 2u);
  EXPECT_EQ(j["expectations"][0]["metric"], "dcm_est_rmse_m");
  EXPECT_EQ(j["expectations"][0]["op"], "max");
  EXPECT_EQ(j["expectations"][0]["threshold"], 0.003);
  EXPECT_EQ(j["expectations"][0]["pass"], true);
  EXPECT_EQ(j["expectations"][1]["op"], "eq");
  EXPECT_EQ(j["expectations"][1]["threshold"], false);
  EXPECT_EQ(j["all_passed"], true);
  EXPECT_EQ(j["pushes"][0]["start_s"], 1.0);

  s.extra["metrics"] = 1;  // reserved
  EXPECT_THROW(ow::scenarios::writeSummaryJson(dir_ / "bad.json", s), std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir_ / "bad.json"));
}

/// The rows "| BIT | VALUE | `NAME` | meaning |" of docs/scenarios.md's "Status flags" table.
std::vector<std::tuple<int, std::uint64_t, std::string>> documentedStatusFlags() {
  std::ifstream in(fs::path(OWCOMM_SOURCE_DIR) / "docs" / "scenarios.md");
  const std::regex row(R"(^\| (\d+) \| (\d+) \| `([a-z_]+)` \| .+ \|$)");
  std::vector<std::tuple<int, std::uint64_t, std::string>> flags;
  bool in_section = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("#", 0) == 0) in_section = line == "#### Status flags";
    std::smatch m;
    if (in_section && std::regex_match(line, m, row)) {
      flags.emplace_back(std::stoi(m[1]), std::stoull(m[2]), m[3]);
    }
  }
  return flags;
}

// the table of timeseries.csv's status bits is the library's: every flag it names, in bit order,
// with its value and name, and nothing else (a flag added to status.hpp fails here until the
// docs say what it is)
TEST(Outputs, StatusFlagTableIsTheLibrarys) {
  std::vector<std::tuple<int, std::uint64_t, std::string>> library;
  for (int bit = 0; bit < 32; ++bit) {
    const auto flag = static_cast<ow::UpdateFlag>(std::uint32_t{1} << bit);
    const std::string name = ow::toString(flag);
    if (name != "unknown") library.emplace_back(bit, std::uint64_t{1} << bit, name);
  }
  ASSERT_GE(library.size(), 30u);
  EXPECT_EQ(documentedStatusFlags(), library);
}

}  // namespace

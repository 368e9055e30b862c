// `owcomm check` end to end through the binary: the worst-seed bounds (max, min) and the mean
// bounds over seeds (mean_max, mean_min) are separate gates, each failure line says which one
// failed, and a single `owcomm run` leaves the mean bounds out (docs/scenarios.md, `expect`).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "captured_command.hpp"
#include "scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;

/// A fresh folder under the temp folder, removed at the end of the test.
struct Scratch : ow::test::ScratchDir {
  Scratch() : ScratchDir("owcomm-check") {}
  /// A 0.6 s standing scenario on 3 seeds with `expect` as its expect: block.
  fs::path scenario(const std::string& expect) const {
    const fs::path p = path() / "tiny.yaml";
    std::ofstream(p) << "name: tiny\nduration_s: 0.6\nsettle_s: 0.5\ncheck_seeds: 3\nexpect:\n"
                     << expect;
    return p;
  }
};

ow::test::CommandResult owcomm(const Scratch& s, const std::string& args) {
  return ow::test::runCaptured(
      "exec timeout 120 '" + ow::test::owcommUnderTest(OWCOMM_BINARY) + "' " + args, s.path());
}

TEST(OwcommCheck, AMeanGateFailsOnItsOwnAndSaysSo) {
  const Scratch s;
  // every seed is far below max 1 m; no mean of an RMS is below 1e-9 m
  const fs::path file = s.scenario("  dcm_est_rmse_m: {max: 1.0, mean_max: 1.0e-9}\n");
  const auto r = owcomm(s, "check '" + file.string() + "'");
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("REGRESSION tiny: dcm_est_rmse_m mean = "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(" over 3 seeds (mean_max 1e-09)"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("worst ="), std::string::npos) << r.err;  // the max bound held
  EXPECT_NE(r.out.find("2 gated expectations, 1 failed"), std::string::npos) << r.out;
  // a single run leaves the mean bound out: it passes, and its summary does not list it
  const auto run = owcomm(s, "run '" + file.string() + "' --json");
  EXPECT_EQ(run.code, 0) << run.out << run.err;
  EXPECT_EQ(run.out.find("mean_max"), std::string::npos) << run.out;
}

TEST(OwcommCheck, AWorstSeedGateFailsWhileTheMeanHolds) {
  const Scratch s;
  const fs::path file = s.scenario("  dcm_est_rmse_m: {max: 1.0e-9, mean_max: 1.0}\n");
  const auto r = owcomm(s, "check '" + file.string() + "'");
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("REGRESSION tiny: dcm_est_rmse_m worst = "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(max 1e-09) on 3/3 seeds"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(" mean = "), std::string::npos) << r.err;
  // both bounds met: the check passes
  const fs::path ok = s.scenario("  dcm_est_rmse_m: {max: 1.0, mean_max: 1.0}\n");
  EXPECT_EQ(owcomm(s, "check '" + ok.string() + "'").code, 0);
}

}  // namespace

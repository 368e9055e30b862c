// `owcomm lipm capture-region` end to end through the binary: the JSON holds the hand-computed
// region of tests/scenarios/test_capture_region.cpp, an empty region says why, and bad input
// is a usage error (exit 2) with one line naming the option.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "captured_command.hpp"
#include "scratch_dir.hpp"

namespace {

using nlohmann::json;

ow::test::CommandResult owcomm(const ow::test::ScratchDir& s, const std::string& args) {
  return ow::test::runCaptured("exec timeout 60 '" + ow::test::owcommUnderTest(OWCOMM_BINARY) +
                                   "' lipm capture-region " + args,
                               s.path());
}

// the hand case: unit square, ξ = (0.6, 0.5), ω = 3, t = 0.2, so k = e^{0.6} − 1 =
// 0.8221188003905089 and the corners project to ξ + k (ξ − c) (the arithmetic is written out in
// test_capture_region.cpp); reach 1.5 as a square (the diamond |x| + |y| ≤ 1.5), left swing,
// w = 0 (y ≥ 0): the diamond cuts the projected square's top-right corner at
// x = 1.5 − 0.9110594001952544 and y = 1.5 − 1.0932712802343052
const std::string kHandCase =
    "--support '0,0 1,0 1,1 0,1' --icp 0.6,0.5 --omega 3 --swing-time 0.2 --reach 1.5 "
    "--reach-sides 4 --stance 0,0,0 --swing-side left --min-width 0";
constexpr double kXLo = 0.2711524798437964, kXHi = 1.0932712802343052;
constexpr double kYLo = 0.0889405998047456, kYHi = 0.9110594001952544;
// nlohmann prints doubles to round trip, so only the computation's rounding remains: projected
// corners are a few operations on numbers of order 1 (2e-16 each), so 1e-12 m; clipped vertices
// sit on Boost 1.74's overlay grid, 1e-7 of the inputs' extent (3 m here: 3e-7 m, measured
// 2e-7), so 1e-6 m, and 1e-6 m² for the area (perimeter × that)
constexpr double kTol = 1e-12;
constexpr double kClipTol = 1e-6;

// true if `got` (an array of [x, y]) holds `expected`, in CCW order from any start
::testing::AssertionResult sameRing(const json& got,
                                    const std::vector<std::vector<double>>& expected) {
  const std::size_t n = expected.size();
  if (!got.is_array() || got.size() != n) {
    return ::testing::AssertionFailure() << "expected " << n << " points, got " << got.dump();
  }
  for (std::size_t start = 0; start < n; ++start) {
    bool all = true;
    for (std::size_t i = 0; i < n && all; ++i) {
      const json& p = got[(start + i) % n];
      all = std::abs(p[0].get<double>() - expected[i][0]) <= kClipTol &&
            std::abs(p[1].get<double>() - expected[i][1]) <= kClipTol;
    }
    if (all) return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "points differ: " << got.dump();
}

TEST(OwcommLipm, CaptureRegionPrintsTheHandComputedRegion) {
  const ow::test::ScratchDir s("owcomm-lipm");
  const auto r = owcomm(s, kHandCase);
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["omega"].get<double>(), 3.0);
  // corners in the support's order (0,0), (1,0), (1,1), (0,1)
  const json& p = j["projected_corners"];
  ASSERT_EQ(p.size(), 4u) << r.out;
  const std::vector<std::vector<double>> corners = {
      {kXHi, kYHi}, {kXLo, kYHi}, {kXLo, kYLo}, {kXHi, kYLo}};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(p[i][0].get<double>(), corners[i][0], kTol) << i;
    EXPECT_NEAR(p[i][1].get<double>(), corners[i][1], kTol) << i;
  }
  EXPECT_TRUE(sameRing(j["capture_region"], {{kXLo, kYLo},
                                             {kXHi, kYLo},
                                             {kXHi, 0.4067287197656948},
                                             {0.5889405998047456, kYHi},
                                             {kXLo, kYHi}}));
  // k² − ½ (1.0932712802343052 − 0.5889405998047456)²
  EXPECT_NEAR(j["area"].get<double>(), 0.548704604344258, kClipTol);
  EXPECT_TRUE(sameRing(j["reachable"], {{1.5, 0.0}, {0.0, 1.5}, {-1.5, 0.0}}));
  EXPECT_FALSE(j["empty"].get<bool>());
  EXPECT_EQ(j["status"], "ok");
  EXPECT_TRUE(j["reason"].is_null());
  // the inputs are echoed
  EXPECT_EQ(j["inputs"]["icp"], json({0.6, 0.5}));
  EXPECT_EQ(j["inputs"]["swing_side"], "left");
  EXPECT_EQ(j["inputs"]["reach_sides"], 4);
  EXPECT_EQ(j["inputs"]["support"].size(), 4u);
}

// --com-height gives ω = √(9.81/z), and the rectangle shortcut the same polygon
TEST(OwcommLipm, CaptureRegionTakesACoMHeightAndARectangle) {
  const ow::test::ScratchDir s("owcomm-lipm-height");
  const auto r = owcomm(s,
                        "--support-rect 0,1,0,1 --icp 0.6,0.5 --com-height 1.09 --swing-time 0.2 "
                        "--reach 1.5 --reach-sides 4 --swing-side left");
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const json j = json::parse(r.out);
  EXPECT_NEAR(j["omega"].get<double>(), 3.0, 1e-15);  // √(9.81/1.09) = √9 = 3 to rounding
  EXPECT_EQ(j["inputs"]["com_height"].get<double>(), 1.09);
  EXPECT_NEAR(j["area"].get<double>(), 0.548704604344258, kClipTol);
}

TEST(OwcommLipm, AnEmptyRegionIsNotAnErrorAndSaysWhy) {
  const ow::test::ScratchDir s("owcomm-lipm-empty");
  const auto far = owcomm(s,
                          "--support-rect 0,1,0,1 --icp 3,0.5 --omega 3 --swing-time 0.2 "
                          "--reach 1.5 --swing-side left");
  ASSERT_EQ(far.code, 0) << far.out << far.err;
  const json j = json::parse(far.out);
  EXPECT_TRUE(j["empty"].get<bool>());
  EXPECT_EQ(j["status"], "out_of_reach");
  EXPECT_TRUE(j["capture_region"].empty());
  EXPECT_EQ(j["area"].get<double>(), 0.0);
  EXPECT_NE(j["reason"].get<std::string>().find("beyond the reach"), std::string::npos);
  // the right foot cannot step left of the stance foot
  const auto wrong = owcomm(s,
                            "--support-rect -0.1,0.12,-0.05,0.05 --icp 0,0.08 --omega 3.3 "
                            "--swing-time 0.3 --reach 0.5 --swing-side right --min-width 0.1");
  ASSERT_EQ(wrong.code, 0) << wrong.out << wrong.err;
  EXPECT_EQ(json::parse(wrong.out)["status"], "wrong_side");
}

TEST(OwcommLipm, BadInputIsAUsageErrorNamingTheOption) {
  const ow::test::ScratchDir s("owcomm-lipm-bad");
  const std::string rest = " --omega 3 --swing-time 0.2 --reach 1.5 --swing-side left";
  for (const auto& [args, says] : std::vector<std::pair<std::string, std::string>>{
           {"--support-rect 0,1,0,1 --icp 0.6,abc" + rest, "--icp: 'abc' is not a number"},
           {"--support-rect 0,1,0,1 --icp nan,0.5" + rest, "--icp: 'nan' is not finite"},
           {"--support-rect 0,1,0,1 --icp 0.6" + rest, "--icp: expected x,y"},
           {"--support-rect 0,1,0,1 --icp 0.6,0.5 --omega 3 --swing-time -0.1 --reach 1.5 "
            "--swing-side left",
            "--swing-time: expected a number >= 0"},
           {"--support-rect 0,1,0,1 --icp 0.6,0.5 --omega 0 --swing-time 0.2 --reach 1.5 "
            "--swing-side left",
            "--omega: expected a number > 0"},
           {"--support-rect 0,1,0,1 --icp 0.6,0.5 --omega 3 --swing-time 0.2 --reach inf "
            "--swing-side left",
            "--reach: 'inf' is not finite"},
           {"--support-rect 0,1,0,1 --icp 0.6,0.5 --omega 3 --swing-time 1000 --reach 1.5 "
            "--swing-side left",
            "omega * swing_time small enough"},  // e^{3000} overflows: the library's check
           {"--support '0,0 0,1 1,1 1,0' --icp 0.6,0.5" + rest, "--support: "},  // clockwise
           {"--icp 0.6,0.5" + rest, "give --support or --support-rect"},
           {"--support-rect 0,1,0,1 --icp 0.6,0.5 --swing-time 0.2 --reach 1.5 --swing-side left",
            "give --omega or --com-height"},
           {"--support-rect 0,1,0,1 --icp 0.6,0.5 --omega 3 --swing-time 0.2 --reach 1.5 "
            "--swing-side up",
            "--swing-side"},
       }) {
    const auto r = owcomm(s, args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.out << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << args << "\n" << r.out;
  }
}

}  // namespace

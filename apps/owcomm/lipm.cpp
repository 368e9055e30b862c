// `owcomm lipm capture-region`: the one-step capture region (docs/lipm.md, L13, L14) of an ICP
// over a support polygon, for a swing foot's reach and side, as one JSON object on stdout.
#include <charconv>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "inspect.hpp"
#include "lipm_cli.hpp"
#include "ow/scenarios/capture_region.hpp"
#include "ow/scenarios/lipm.hpp"
#include "scenario_cli.hpp"

namespace ow::cli {
namespace {

namespace lipm = ow::lipm;
// keys in the order they are written: inputs first, the region last
using json = nlohmann::ordered_json;

// gravitational acceleration for --com-height (m/s², DESIGN.md)
constexpr double kGravity = 9.81;

struct CaptureRegionArgs {
  std::string support, support_rect, icp, omega, com_height, swing_time, reach;
  std::string stance = "0,0,0", swing_side, min_width = "0";
  int reach_sides = 32;
};

/// one finite number, all of `text`, or a UsageError naming `option`
double parseNumber(const std::string& text, const std::string& option) {
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec == std::errc::result_out_of_range) {
    throw UsageError(option + ": '" + text + "' is out of range");
  }
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) {
    throw UsageError(option + ": '" + text + "' is not a number");
  }
  if (!std::isfinite(value)) throw UsageError(option + ": '" + text + "' is not finite");
  return value;
}

/// "a,b,…" → between `least` and `most` finite numbers
std::vector<double> parseList(const std::string& text, const std::string& option, std::size_t least,
                              std::size_t most, const char* form) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) values.push_back(parseNumber(item, option));
  if (values.size() < least || values.size() > most || (!text.empty() && text.back() == ',')) {
    throw UsageError(option + ": expected " + form + ", got '" + text + "'");
  }
  return values;
}

/// a finite number > 0 (`strict`) or >= 0, or a UsageError naming `option`
double parseSigned(const std::string& text, const std::string& option, bool strict,
                   const char* unit) {
  const double value = parseNumber(text, option);
  if (value < 0.0 || (strict && value == 0.0)) {
    throw UsageError(option + ": expected a number " + (strict ? "> 0" : ">= 0") + " (" + unit +
                     "), got '" + text + "'");
  }
  return value;
}

/// --support "x,y x,y …" or --support-rect x_min,x_max,y_min,y_max
lipm::ConvexPolygon parseSupport(const CaptureRegionArgs& a) {
  try {
    if (!a.support_rect.empty()) {
      const std::vector<double> r =
          parseList(a.support_rect, "--support-rect", 4, 4, "x_min,x_max,y_min,y_max");
      return lipm::ConvexPolygon::rectangle(r[0], r[1], r[2], r[3]);
    }
    std::vector<Eigen::Vector2d> vertices;
    std::stringstream in(a.support);
    std::string pair;
    while (in >> pair) {
      const std::vector<double> v = parseList(pair, "--support", 2, 2, "x,y pairs");
      vertices.emplace_back(v[0], v[1]);
    }
    return lipm::ConvexPolygon(std::move(vertices));
  } catch (const std::invalid_argument& e) {
    // the polygon's own check: too few, repeated, clockwise or not convex
    throw UsageError(std::string(a.support_rect.empty() ? "--support: " : "--support-rect: ") +
                     e.what());
  }
}

/// ω from --omega or --com-height (ω = √(g/z), L1)
double parseOmega(const CaptureRegionArgs& a) {
  if (!a.omega.empty()) return parseSigned(a.omega, "--omega", true, "1/s");
  return std::sqrt(kGravity / parseSigned(a.com_height, "--com-height", true, "m"));
}

lipm::StepReach parseReach(const CaptureRegionArgs& a) {
  lipm::StepReach reach;
  const std::vector<double> stance = parseList(a.stance, "--stance", 2, 3, "x,y or x,y,yaw");
  reach.stance_centre = {stance[0], stance[1]};
  reach.stance_yaw = stance.size() == 3 ? stance[2] : 0.0;
  reach.max_distance = parseSigned(a.reach, "--reach", true, "m");
  reach.min_width = parseSigned(a.min_width, "--min-width", false, "m");
  reach.swing_side = a.swing_side == "left" ? lipm::SwingSide::kLeft : lipm::SwingSide::kRight;
  reach.polygon_sides = a.reach_sides;
  return reach;
}

json points(const std::vector<Eigen::Vector2d>& vertices) {
  json out = json::array();
  for (const Eigen::Vector2d& v : vertices) out.push_back({v.x(), v.y()});
  return out;
}

/// one sentence for each empty region
const char* reasonText(lipm::CaptureRegionStatus status) {
  switch (status) {
    case lipm::CaptureRegionStatus::kNonEmpty:
      return nullptr;
    case lipm::CaptureRegionStatus::kNoReachableStep:
      return "--min-width leaves no point of the reach polygon on the swing side";
    case lipm::CaptureRegionStatus::kOutOfReach:
      return "the touchdown ICP is beyond the reach for every CoP in the support polygon";
    case lipm::CaptureRegionStatus::kWrongSide:
      return "the touchdown ICP is within reach only on the stance side of the line through "
             "the stance foot (or within --min-width of it): the legs would cross";
  }
  return nullptr;
}

json inputsJson(const CaptureRegionArgs& a, const lipm::ConvexPolygon& support,
                const Eigen::Vector2d& icp, double swing_time, const lipm::StepReach& reach) {
  json in = {{"support", points(support.vertices())},
             {"icp", {icp.x(), icp.y()}},
             {"swing_time", swing_time},
             {"reach", reach.max_distance},
             {"reach_sides", reach.polygon_sides},
             {"reach_polygon", "inscribed"},
             {"stance", {reach.stance_centre.x(), reach.stance_centre.y(), reach.stance_yaw}},
             {"swing_side", a.swing_side},
             {"min_width", reach.min_width}};
  if (a.omega.empty()) {
    in["com_height"] = parseNumber(a.com_height, "--com-height");
    in["gravity"] = kGravity;
  }
  return in;
}

int captureRegionMain(const CaptureRegionArgs& a) {
  // inputs, each checked with its option's name
  const lipm::ConvexPolygon support = parseSupport(a);
  const std::vector<double> icp_xy = parseList(a.icp, "--icp", 2, 2, "x,y");
  const Eigen::Vector2d icp(icp_xy[0], icp_xy[1]);
  const double omega = parseOmega(a);
  const double swing_time = parseSigned(a.swing_time, "--swing-time", false, "s");
  const lipm::StepReach reach = parseReach(a);
  // the region (L13, L14); what the options let through but ω·t overflowing is still refused
  lipm::CaptureRegion region;
  try {
    region = lipm::oneStepCaptureRegion(support, icp, omega, swing_time, reach);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  // one JSON object
  const char* reason = reasonText(region.status);
  const json out = {{"inputs", inputsJson(a, support, icp, swing_time, reach)},
                    {"omega", omega},
                    {"projected_corners", points(region.projected)},
                    {"reachable", points(region.reachable)},
                    {"capture_region", points(region.region)},
                    {"area", region.area},
                    {"empty", region.empty()},
                    {"status", lipm::statusName(region.status)},
                    {"reason", reason == nullptr ? json(nullptr) : json(reason)}};
  std::cout << out.dump(2) << "\n";
  return kScenarioOk;
}

void addCaptureRegionOptions(CLI::App* cmd, CaptureRegionArgs& a) {
  auto* support = cmd->add_option("--support", a.support,
                                  "support polygon (W, m) the CoP can be anywhere in: vertices "
                                  "\"x,y x,y x,y …\", counter-clockwise, convex");
  auto* rect = cmd->add_option("--support-rect", a.support_rect,
                               "or a rectangle x_min,x_max,y_min,y_max (W, m)");
  support->excludes(rect);
  cmd->add_option("--icp", a.icp, "instantaneous capture point x,y (W, m)")->required();
  auto* omega = cmd->add_option("--omega", a.omega, "LIPM ω (1/s), > 0");
  auto* height =
      cmd->add_option("--com-height", a.com_height, "or the CoM height z (m) > 0: ω = √(9.81/z)");
  omega->excludes(height);
  cmd->add_option("--swing-time", a.swing_time, "remaining swing time t (s), >= 0")->required();
  cmd->add_option("--reach", a.reach,
                  "leg reach r (m) > 0: largest step from the stance-foot centre")
      ->required();
  cmd->add_option("--reach-sides", a.reach_sides,
                  "sides of the regular polygon inscribed in the reach circle (every point of it "
                  "reachable)")
      ->check(CLI::Range(3, 1024))
      ->capture_default_str();
  cmd->add_option("--stance", a.stance,
                  "stance-foot centre and yaw x,y[,yaw] (W, m, rad; heading (cos yaw, sin yaw))")
      ->capture_default_str();
  cmd->add_option("--swing-side", a.swing_side,
                  "the swinging foot: the step lands on this side of the line through the "
                  "stance foot along its heading")
      ->required()
      ->check(CLI::IsMember({"left", "right"}));
  cmd->add_option("--min-width", a.min_width,
                  "least lateral distance (m) >= 0 of the step from that line (no crossed legs)")
      ->capture_default_str();
}

}  // namespace

void addLipmCommand(CLI::App& app) {
  CLI::App* lipm_cmd =
      app.add_subcommand("lipm", "Analytic LIPM references (docs/lipm.md) on the command line.");
  lipm_cmd->require_subcommand(1);
  auto args = std::make_shared<CaptureRegionArgs>();
  CLI::App* cmd = lipm_cmd->add_subcommand(
      "capture-region",
      "One-step capture region (docs/lipm.md, L13, L14): the support polygon's corners projected\n"
      "by the remaining swing time (where the ICP is at touchdown with the CoP held there),\n"
      "intersected with the reach polygon and the swing side. Prints one JSON object: the\n"
      "inputs, ω, projected_corners, reachable, capture_region (CCW), area (m²), empty, status\n"
      "(ok, out_of_reach, wrong_side, no_reachable_step) and reason. Give --support or\n"
      "--support-rect, and --omega or --com-height.");
  addCaptureRegionOptions(cmd, *args);
  cmd->footer(
      "Exit codes: 0 ok (an empty region included), 2 usage error (a bad or non-finite\n"
      "number, a missing option, a clockwise or non-convex support polygon).");
  cmd->callback([args]() {
    runCommand("lipm capture-region", [&] {
      if (args->support.empty() == args->support_rect.empty()) {
        throw UsageError("give --support or --support-rect");
      }
      if (args->omega.empty() == args->com_height.empty()) {
        throw UsageError("give --omega or --com-height");
      }
      return captureRegionMain(*args);
    });
  });
}

}  // namespace ow::cli

// One-step capture region; equation numbers (L13, L14) refer to docs/lipm.md. Every polygon
// intersection is Boost.Geometry's (convex inputs, CCW, closed rings).

// Boost 1.74's overlay decides turns and places clipped vertices on a grid of 1e-7 of the
// inputs' extent ("rescaling", its default then): vertices are good to ~1e-7 of the scene
// (0.2 µm in the tests' 1.5 m scenes). Switched off (BOOST_GEOMETRY_NO_ROBUSTNESS, later Boost's
// default) they matched hand arithmetic to 1e-16, but on scenes with round coordinates one
// intersection in 20 000 kept a 7 mm corner outside the reach polygon: rescaling stays.
// Boost 1.74's own math headers include one of its deprecated headers (a #pragma message per build)
#define BOOST_ALLOW_DEPRECATED_HEADERS
#include "ow/scenarios/capture_region.hpp"

#include <algorithm>
// Boost 1.74's get_rescale_policy leaves its factor unset for an empty geometry, which GCC 12
// flags once inlined here (our inputs never are empty)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#pragma GCC diagnostic pop
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>

namespace ow::lipm {

namespace {

namespace bg = boost::geometry;
using BgPoint = bg::model::d2::point_xy<double>;
// counter-clockwise, closed (the first point repeated at the end)
using BgPolygon = bg::model::polygon<BgPoint, false, true>;
using BgMultiPolygon = bg::model::multi_polygon<BgPolygon>;

// a projection smaller than this (m) across counts as a point (t = 0 gives exactly one): no foot
// is placed to a micrometre, and below it the overlay's grid (above) would shape the region
constexpr double kPointProjectionSize = 1e-6;
// grid steps within which the overlay's vertices are merged or straightened
constexpr double kGridSteps = 10.0;
// the most sides a reach polygon may have (a finer one buys nothing but time)
constexpr int kMaxReachSides = 1024;

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.17g", value);
  return text;
}

void requireFinite(const Eigen::Vector2d& value, const char* what) {
  if (!value.allFinite()) {
    throw std::invalid_argument(std::string("ow::lipm: expected ") + what + " finite, got (" +
                                number(value.x()) + ", " + number(value.y()) + ")");
  }
}

void requireAtLeast(double value, double least, bool strict, const char* what) {
  if (!std::isfinite(value) || value < least || (strict && value == least)) {
    throw std::invalid_argument(std::string("ow::lipm: expected ") + what +
                                (strict ? " > " : " >= ") + number(least) + " and finite, got " +
                                number(value));
  }
}

BgPolygon toBoost(const std::vector<Eigen::Vector2d>& ccw) {
  BgPolygon polygon;
  for (const Eigen::Vector2d& v : ccw) bg::append(polygon.outer(), BgPoint(v.x(), v.y()));
  bg::append(polygon.outer(), BgPoint(ccw.front().x(), ccw.front().y()));
  return polygon;
}

std::vector<Eigen::Vector2d> fromBoost(const BgPolygon& polygon) {
  std::vector<Eigen::Vector2d> out;
  for (const BgPoint& p : polygon.outer()) {
    const Eigen::Vector2d v(p.x(), p.y());
    if (out.empty() || v != out.back()) out.push_back(v);
  }
  // the closing point repeats the first
  if (out.size() > 1 && out.back() == out.front()) out.pop_back();
  return out;
}

// one step of Boost's overlay grid (m): 1e-7 of the extent of a and b together
double gridStep(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  Eigen::Vector2d lo = a.front(), hi = a.front();
  for (const auto* polygon : {&a, &b}) {
    for (const Eigen::Vector2d& p : *polygon) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  return 1e-7 * (hi - lo).maxCoeff();
}

// a ∩ b of two convex CCW polygons: convex, so one piece with area or none (touching edges and
// corners give none)
std::vector<Eigen::Vector2d> intersectConvex(const std::vector<Eigen::Vector2d>& a,
                                             const std::vector<Eigen::Vector2d>& b) {
  if (a.size() < 3 || b.size() < 3) return {};
  BgMultiPolygon pieces;
  bg::intersection(toBoost(a), toBoost(b), pieces);
  const BgPolygon* largest = nullptr;
  double largest_area = 0.0;
  for (const BgPolygon& piece : pieces) {
    const double area = bg::area(piece);
    if (area > largest_area) {
      largest = &piece;
      largest_area = area;
    }
  }
  if (largest == nullptr) return {};
  // the overlay's grid can leave a vertex a few grid steps off another or off an edge: simplify
  // within 10 steps (1e-6 of the extent)
  BgPolygon simplified;
  bg::simplify(*largest, simplified, kGridSteps * gridStep(a, b));
  std::vector<Eigen::Vector2d> out = fromBoost(simplified);
  // thinner than that: nothing
  if (out.size() < 3) return {};
  return out;
}

// the regular n-gon inscribed in the reach circle, a vertex along the stance heading (L14)
std::vector<Eigen::Vector2d> reachPolygon(const StepReach& reach) {
  std::vector<Eigen::Vector2d> vertices;
  vertices.reserve(static_cast<std::size_t>(reach.polygon_sides));
  for (int k = 0; k < reach.polygon_sides; ++k) {
    const double angle = reach.stance_yaw + 2.0 * std::numbers::pi * k / reach.polygon_sides;
    vertices.push_back(reach.stance_centre +
                       reach.max_distance * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
  }
  return vertices;
}

// the swing-side half plane n·(x − s) ≥ w as a CCW rectangle covering the reach circle's part
// of it (w < r): from w to 2r along n, ±2r along the heading (L14)
std::vector<Eigen::Vector2d> swingSideStrip(const StepReach& reach) {
  const double sign = reach.swing_side == SwingSide::kLeft ? 1.0 : -1.0;
  // d runs along the heading for a left swing, against it for a right one; n is left of d
  const Eigen::Vector2d d =
      sign * Eigen::Vector2d(std::cos(reach.stance_yaw), std::sin(reach.stance_yaw));
  const Eigen::Vector2d n(-d.y(), d.x());
  const double far = 2.0 * reach.max_distance;
  const Eigen::Vector2d near_edge = reach.stance_centre + reach.min_width * n;
  const Eigen::Vector2d far_edge = reach.stance_centre + far * n;
  return {near_edge - far * d, near_edge + far * d, far_edge + far * d, far_edge - far * d};
}

double extent(const std::vector<Eigen::Vector2d>& points) {
  Eigen::Vector2d lo = points.front(), hi = points.front();
  for (const Eigen::Vector2d& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).maxCoeff();
}

bool coveredBy(const Eigen::Vector2d& point, const std::vector<Eigen::Vector2d>& polygon) {
  return polygon.size() >= 3 && bg::covered_by(BgPoint(point.x(), point.y()), toBoost(polygon));
}

// the region when the projection is a point q: q itself if it is reachable
void pointRegion(const std::vector<Eigen::Vector2d>& reach_polygon, CaptureRegion& out) {
  Eigen::Vector2d q = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : out.projected) q += p;
  q /= static_cast<double>(out.projected.size());
  if (coveredBy(q, out.reachable)) {
    out.region = {q};
  } else {
    out.status = coveredBy(q, reach_polygon) ? CaptureRegionStatus::kWrongSide
                                             : CaptureRegionStatus::kOutOfReach;
  }
}

}  // namespace

const char* statusName(CaptureRegionStatus status) noexcept {
  switch (status) {
    case CaptureRegionStatus::kNonEmpty:
      return "ok";
    case CaptureRegionStatus::kNoReachableStep:
      return "no_reachable_step";
    case CaptureRegionStatus::kOutOfReach:
      return "out_of_reach";
    case CaptureRegionStatus::kWrongSide:
      return "wrong_side";
  }
  return "unknown";
}

void StepReach::validate() const {
  requireFinite(stance_centre, "StepReach::stance_centre");
  if (!std::isfinite(stance_yaw)) {
    throw std::invalid_argument("ow::lipm: expected StepReach::stance_yaw finite, got " +
                                number(stance_yaw));
  }
  requireAtLeast(max_distance, 0.0, true, "StepReach::max_distance");
  // the swing-side strip reaches 2r
  if (!std::isfinite(2.0 * max_distance)) {
    throw std::invalid_argument("ow::lipm: StepReach::max_distance too large: " +
                                number(max_distance));
  }
  requireAtLeast(min_width, 0.0, false, "StepReach::min_width");
  if (polygon_sides < 3 || polygon_sides > kMaxReachSides) {
    throw std::invalid_argument("ow::lipm: expected StepReach::polygon_sides in [3, " +
                                std::to_string(kMaxReachSides) + "], got " +
                                std::to_string(polygon_sides));
  }
}

std::vector<Eigen::Vector2d> projectSupportPolygon(const ConvexPolygon& support,
                                                   const Eigen::Vector2d& icp, double omega,
                                                   double swing_time) {
  requireFinite(icp, "icp");
  requireAtLeast(omega, 0.0, true, "omega");
  requireAtLeast(swing_time, 0.0, false, "swing_time");
  // e^{ωt} − 1 by expm1: exactly 0 at t = 0, accurate for short swings
  const double growth = std::expm1(omega * swing_time);
  if (!std::isfinite(growth)) {
    throw std::invalid_argument(
        "ow::lipm: expected omega * swing_time small enough for "
        "e^{omega t} to be finite, got " +
        number(omega * swing_time));
  }
  // (L13): the ICP at touchdown with the CoP held at corner c, ξ + (e^{ωt} − 1)(ξ − c)
  std::vector<Eigen::Vector2d> projected;
  projected.reserve(support.vertices().size());
  for (const Eigen::Vector2d& c : support.vertices()) projected.push_back(icp + (icp - c) * growth);
  for (const Eigen::Vector2d& p : projected) {
    if (!p.allFinite()) {
      throw std::invalid_argument(
          "ow::lipm: a projected corner overflows: icp, support or "
          "omega * swing_time too large");
    }
  }
  return projected;
}

std::vector<Eigen::Vector2d> reachablePolygon(const StepReach& reach) {
  reach.validate();
  // an inscribed polygon has no point w ≥ r to the side
  if (reach.min_width >= reach.max_distance) return {};
  // (L14): reach polygon ∩ swing-side half plane
  return intersectConvex(reachPolygon(reach), swingSideStrip(reach));
}

CaptureRegion oneStepCaptureRegion(const ConvexPolygon& support, const Eigen::Vector2d& icp,
                                   double omega, double swing_time, const StepReach& reach) {
  CaptureRegion out;
  // touchdown ICPs the CoP can still produce (L13)
  out.projected = projectSupportPolygon(support, icp, omega, swing_time);
  // where the swing foot can land (L14)
  out.reachable = reachablePolygon(reach);
  if (out.reachable.empty()) {
    out.status = CaptureRegionStatus::kNoReachableStep;
    return out;
  }
  const std::vector<Eigen::Vector2d> reach_polygon = reachPolygon(reach);
  // t = 0 (or nearly): every corner lands on ξ, the region is at most that point
  if (extent(out.projected) < kPointProjectionSize) {
    pointRegion(reach_polygon, out);
    return out;
  }
  // the capture region: both at once
  out.region = intersectConvex(out.projected, out.reachable);
  if (!out.region.empty()) {
    out.area = bg::area(toBoost(out.region));
    return out;
  }
  // empty: out of reach altogether, or only on the stance side
  out.status = intersectConvex(out.projected, reach_polygon).empty()
                   ? CaptureRegionStatus::kOutOfReach
                   : CaptureRegionStatus::kWrongSide;
  return out;
}

}  // namespace ow::lipm

// One-step capture region of the LIPM as a polygon (docs/lipm.md, "One-step capture region"):
// the touchdown ICPs the CoP can still produce, (L13), intersected with where the swing foot can
// land, (L14). Polygon intersections are Boost.Geometry's.
//
// All points are 2-D in the world frame W (x, y; z up), in SI units. Equations are numbered as in
// docs/lipm.md.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "ow/scenarios/lipm.hpp"

namespace ow::lipm {

/// The swing foot: the left one (the step lands left of the stance foot) or the right one.
enum class SwingSide { kLeft, kRight };

/// Where the swing foot may land, relative to the stance foot (L14).
struct StepReach {
  /// stance-foot centre in W (m): centre of the reach circle, a point of the no-crossing line
  Eigen::Vector2d stance_centre = Eigen::Vector2d::Zero();
  /// stance-foot yaw ψ about z in W (rad); the foot's heading is (cos ψ, sin ψ)
  double stance_yaw = 0.0;
  /// leg reach r (m), > 0: largest distance from the stance-foot centre to the landing point
  double max_distance = 0.5;
  /// which foot swings; the step must land on that side of the line through the stance-foot
  /// centre along its heading
  SwingSide swing_side = SwingSide::kLeft;
  /// least lateral distance w (m), ≥ 0, of the landing point from that line (legs do not cross)
  double min_width = 0.0;
  /// sides n of the regular polygon inscribed in the reach circle (3 … 1024); inscribed, so every
  /// point of it is reachable; it falls short of the circle by at most r (1 − cos(π/n)), 0.48 %
  /// of r for the default 32
  int polygon_sides = 32;

  /// Throws std::invalid_argument naming the field if a value is not finite or out of range.
  void validate() const;
};

/// Why a capture region is empty, or that it is not.
enum class CaptureRegionStatus {
  /// the region has at least one point
  kNonEmpty,
  /// min_width leaves no point of the reach polygon on the swing side: no step is possible
  kNoReachableStep,
  /// the projected polygon does not meet the reach polygon: the ICP runs out of reach
  kOutOfReach,
  /// the projected polygon meets the reach polygon only on the stance side of the no-crossing
  /// line (or within min_width of it): capturing would need crossed legs
  kWrongSide,
};

/// Short name of `status` for output: "ok", "no_reachable_step", "out_of_reach", "wrong_side".
const char* statusName(CaptureRegionStatus status) noexcept;

/// The one-step capture region and the two polygons it is the intersection of (W, m).
struct CaptureRegion {
  /// ξ_c(t) of each support-polygon corner c (L13), in the support polygon's (CCW) order; all
  /// equal to ξ when t = 0
  std::vector<Eigen::Vector2d> projected;
  /// reach polygon ∩ swing-side half plane (L14), CCW; empty when status is kNoReachableStep
  std::vector<Eigen::Vector2d> reachable;
  /// projected ∩ reachable, CCW: where stepping puts the touchdown ICP under the new foot;
  /// empty when there is none; one vertex, ξ, when t = 0 (the projection is a point)
  std::vector<Eigen::Vector2d> region;
  /// area of `region` (m²); 0 when empty or a point
  double area = 0.0;
  /// whether `region` is empty, and why
  CaptureRegionStatus status = CaptureRegionStatus::kNonEmpty;

  /// True if no step captures the ICP (status is not kNonEmpty).
  bool empty() const noexcept { return status != CaptureRegionStatus::kNonEmpty; }
};

/// Corners of `support` (W, m) projected to touchdown: ξ_c(t) = c + (ξ − c) e^{ωt} for the ICP
/// `icp` (W, m), ω `omega` (1/s) and remaining swing time `swing_time` (s), in the support's CCW
/// order  (L13); throws std::invalid_argument naming the field on a non-finite ICP, ω ≤ 0,
/// t < 0 or an e^{ωt} that overflows.
std::vector<Eigen::Vector2d> projectSupportPolygon(const ConvexPolygon& support,
                                                   const Eigen::Vector2d& icp, double omega,
                                                   double swing_time);

/// The reach polygon of `reach` clipped to its swing-side half plane (W, m), CCW; empty if
/// min_width leaves nothing of it  (L14); throws std::invalid_argument from reach.validate().
std::vector<Eigen::Vector2d> reachablePolygon(const StepReach& reach);

/// One-step capture region (W, m) of the ICP `icp` with the CoP anywhere in `support`, ω
/// `omega` (1/s), `swing_time` (s) left before touchdown and the landing limits `reach`:
/// (L13) ∩ (L14); clipped vertices are good to ~1e-7 of the scene's extent (Boost's overlay
/// grid). An empty region is a status, not an error; throws std::invalid_argument naming the
/// field on bad inputs.
CaptureRegion oneStepCaptureRegion(const ConvexPolygon& support, const Eigen::Vector2d& icp,
                                   double omega, double swing_time, const StepReach& reach);

}  // namespace ow::lipm

#include "ow/scenarios/step_recovery.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ow/sim/ground_truth.hpp"

namespace ow::walking {

namespace {

Eigen::Vector2d heading(double yaw) {
  return {std::cos(yaw), std::sin(yaw)};
}

/// The point of segment [a, b] nearest to p.
Eigen::Vector2d nearestOnSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                 const Eigen::Vector2d& p) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double s = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return a + s * ab;
}

/// Which foot swings: the one on the side the ICP left toward across the feet's mean heading;
/// ahead or behind (within a tenth of the offset), the one carrying less weight.
Side swingSide(const Stance& stance, const Eigen::Vector2d& icp,
               const std::array<double, 2>& load) {
  const Eigen::Vector2d left_of_path = (stance.left.position - stance.right.position).normalized();
  const Eigen::Vector2d offset = icp - stance.midpoint();
  const double across = offset.dot(left_of_path);
  if (std::abs(across) > 0.1 * offset.norm()) return across > 0.0 ? Side::kLeft : Side::kRight;
  return load[0] <= load[1] ? Side::kLeft : Side::kRight;
}

}  // namespace

std::vector<Eigen::Vector2d> soleCorners(const FootPose& foot, const SoleHalfSize& half) {
  const Eigen::Vector2d x = heading(foot.yaw);
  const Eigen::Vector2d y(-x.y(), x.x());
  const Eigen::Vector2d ex = half.x() * x, ey = half.y() * y;
  return {foot.position - ex - ey, foot.position + ex - ey, foot.position + ex + ey,
          foot.position - ex + ey};
}

ow::lipm::ConvexPolygon supportPolygon(const Stance& stance,
                                       const std::array<SoleHalfSize, 2>& soles) {
  std::array<Eigen::Vector2d, 8> points;
  const std::vector<Eigen::Vector2d> left = soleCorners(stance.left, soles[0]);
  const std::vector<Eigen::Vector2d> right = soleCorners(stance.right, soles[1]);
  std::copy(left.begin(), left.end(), points.begin());
  std::copy(right.begin(), right.end(), points.begin() + 4);
  ow::sim::SupportPolygon hull;
  ow::sim::convexHull(points.data(), static_cast<int>(points.size()), hull);
  return ow::lipm::ConvexPolygon(
      std::vector<Eigen::Vector2d>(hull.vertices.begin(), hull.vertices.begin() + hull.size));
}

Eigen::Vector2d nearestPoint(const std::vector<Eigen::Vector2d>& polygon,
                             const Eigen::Vector2d& p) {
  if (polygon.empty()) return p;
  bool inside = polygon.size() >= 3;
  for (std::size_t i = 0; inside && i < polygon.size(); ++i) {
    const Eigen::Vector2d edge = polygon[(i + 1) % polygon.size()] - polygon[i];
    const Eigen::Vector2d to_p = p - polygon[i];
    inside = edge.x() * to_p.y() - edge.y() * to_p.x() >= 0.0;  // left of every CCW edge
  }
  if (inside) return p;
  Eigen::Vector2d best = polygon.front();
  double best_distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d q = nearestOnSegment(polygon[i], polygon[(i + 1) % polygon.size()], p);
    if ((q - p).norm() < best_distance) {
      best_distance = (q - p).norm();
      best = q;
    }
  }
  return best;
}

bool needsStep(const ow::lipm::ConvexPolygon& support, const Eigen::Vector2d& icp,
               const SteppingSpec& spec) noexcept {
  return icp.allFinite() && -support.margin(icp) > spec.trigger_margin;
}

RecoveryStep chooseRecoveryStep(const Stance& stance, const std::array<SoleHalfSize, 2>& soles,
                                const Eigen::Vector2d& icp, double omega,
                                const std::array<double, 2>& load, const SteppingSpec& spec) {
  return landingFor(stance, soles, icp, omega, swingSide(stance, icp, load),
                    spec.weight_shift_time + spec.swing_time, spec);
}

RecoveryStep landingFor(const Stance& stance, const std::array<SoleHalfSize, 2>& soles,
                        const Eigen::Vector2d& icp, double omega, Side swing,
                        double time_to_touchdown, const SteppingSpec& spec) {
  RecoveryStep out;
  const Side support = opposite(swing);
  const FootPose& stance_foot = stance.foot(support);
  const double t = std::max(time_to_touchdown, 0.0);

  // the capture region: the stance sole's corners projected to touchdown, within reach
  ow::lipm::StepReach reach;
  reach.stance_centre = stance_foot.position;
  reach.stance_yaw = stance_foot.yaw;
  reach.max_distance = spec.reach;
  reach.swing_side =
      swing == Side::kLeft ? ow::lipm::SwingSide::kLeft : ow::lipm::SwingSide::kRight;
  reach.min_width = spec.min_width;
  const SoleHalfSize& half = soles[footIndex(support)];
  const ow::lipm::ConvexPolygon sole(soleCorners(stance_foot, half));
  out.region = ow::lipm::oneStepCaptureRegion(sole, icp, omega, t, reach);

  // the landing: the touchdown ICP with the CoP held at the sole's point nearest to the ICP (the
  // ankles' utmost), or the region's point nearest to it (the reachable polygon's when the
  // region is empty)
  const double margin = spec.controller.cop_margin;
  const SoleHalfSize inner = (half.array() - margin).cwiseMax(0.0).matrix();
  out.cop = nearestPoint(soleCorners(stance_foot, inner), icp);
  out.icp_at_touchdown = out.cop + (icp - out.cop) * std::exp(omega * t);
  const std::vector<Eigen::Vector2d>& where =
      out.region.empty() ? out.region.reachable : out.region.region;
  out.footstep.foot = swing;
  out.footstep.position = nearestPoint(where, out.icp_at_touchdown);
  out.footstep.yaw = stance.foot(swing).yaw;
  out.footstep.step_time = spec.swing_time;
  out.footstep.double_support_time = spec.weight_shift_time;
  out.in_region = !out.region.empty();
  return out;
}

RecoveryWalk::RecoveryWalk(const Stance& stance, const Footstep& footstep,
                           const Eigen::Vector2d& icp, const Eigen::Vector3d& com,
                           const Eigen::Vector2d& cop, double omega,
                           double final_double_support_time, double start_time)
    : stance_(stance),
      footstep_(footstep),
      icp_(icp),
      cop_(cop),
      com_(com),
      omega_(omega),
      settle_time_(0.5 * final_double_support_time),
      start_time_(start_time) {}

void RecoveryWalk::dcmAt(double tau, Eigen::Vector2d& xi, Eigen::Vector2d& xi_dot,
                         Eigen::Vector2d& x) const noexcept {
  // until touchdown: the CoP at c; x = c + (A/2) e^{ωτ} + (x₀ − c − A/2) e^{−ωτ}, A = ξ₀ − c
  const double t = std::min(tau, touchdown());
  const Eigen::Vector2d a = icp_ - cop_;
  const Eigen::Vector2d x0 = com_.head<2>();
  xi = cop_ + a * std::exp(omega_ * t);
  xi_dot = omega_ * (xi - cop_);
  x = cop_ + 0.5 * a * std::exp(omega_ * t) + (x0 - cop_ - 0.5 * a) * std::exp(-omega_ * t);
  if (tau <= touchdown()) return;
  // after: ξ = m + B e^{−λs}, x = m + D e^{−λs} + (x_T − m − D) e^{−ωs}, D = ω B / (ω − λ)
  const Stance after = [&] {
    Stance s = stance_;
    (footstep_.foot == Side::kLeft ? s.left : s.right) =
        FootPose{footstep_.position, footstep_.yaw};
    return s;
  }();
  const Eigen::Vector2d m = after.midpoint();
  const double s = tau - touchdown();
  double lambda = 1.0 / settle_time_;
  if (std::abs(omega_ - lambda) < 1e-3 * omega_) lambda *= 1.01;  // D's pole
  const Eigen::Vector2d b = xi - m;
  const Eigen::Vector2d d = omega_ * b / (omega_ - lambda);
  const Eigen::Vector2d x_t = x;
  xi = m + b * std::exp(-lambda * s);
  xi_dot = -lambda * b * std::exp(-lambda * s);
  x = m + d * std::exp(-lambda * s) + (x_t - m - d) * std::exp(-omega_ * s);
}

void RecoveryWalk::sample(double t, ow::sim::WalkReference& out) const noexcept {
  const double tau = std::max(t - start_time_, 0.0);
  Eigen::Vector2d xi, xi_dot, x;
  dcmAt(tau, xi, xi_dot, x);
  out.dcm << xi, com_.z();
  out.dcm_velocity << xi_dot, 0.0;
  out.com << x, com_.z();
  // the feet: both standing until lift-off and after touchdown, the footstep's swinging between
  const FootPose landed{footstep_.position, footstep_.yaw};
  const bool down = tau >= touchdown();
  const bool lifted = tau >= footstep_.double_support_time;
  for (std::size_t k = 0; k < 2; ++k) {
    ow::sim::FootReference& f = out.feet[k];
    const FootPose& from = k == 0 ? stance_.left : stance_.right;
    const bool stepping = (k == 0) == (footstep_.foot == Side::kLeft);
    const FootPose& lift = stepping && down ? landed : from;
    const FootPose& land = stepping && lifted ? landed : from;
    f.lift_position = lift.position;
    f.lift_yaw = lift.yaw;
    f.land_position = land.position;
    f.land_yaw = land.yaw;
    f.swinging = stepping && lifted && !down;
    f.progress = f.swinging ? (tau - footstep_.double_support_time) / footstep_.step_time : 0.0;
  }
  out.steps_landed = down ? 1 : 0;
}

}  // namespace ow::walking

#include "ow/scenarios/walk_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace ow::scenarios {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// a tick this close before a phase boundary counts as after it (s): MuJoCo's accumulated time
/// is off the exact multiple of the step by rounding (~1e-12 s over an hour's run), and without
/// it a tick on a boundary would fall on either side by chance
constexpr double kBoundaryTolerance = 1e-9;

using ow::walking::footIndex;
using ow::walking::Phase;
using ow::walking::Side;

}  // namespace

double WalkMetrics::Rms::value() const {
  return n == 0 ? kNaN : std::sqrt(sum / static_cast<double>(n));
}

WalkMetrics::WalkMetrics(const ow::walking::PlannedWalk* walk, double settle_s, double dt)
    : walk_(walk), settle_s_(settle_s), dt_(dt) {}

const ow::walking::DcmPlan::Segment& WalkMetrics::segmentAt(double t) {
  const std::vector<ow::walking::DcmPlan::Segment>& segments = walk_->dcmPlan().segments();
  const double tau = t - walk_->startTime() + kBoundaryTolerance;
  while (segment_ + 1 < segments.size() && segments[segment_ + 1].begin <= tau) ++segment_;
  return segments[segment_];
}

void WalkMetrics::add(const WalkTick& k) {
  if (walk_ == nullptr || walk_->dcmPlan().segments().empty()) return;
  const double t = k.t + kBoundaryTolerance;
  if (t < walk_->startTime() || t >= walk_->endTime()) return;
  const ow::walking::DcmPlan::Segment& s = segmentAt(k.t);
  trackTouchdown(k, s);
  trackSlip(k, s);
  if (k.t < settle_s_) return;
  addErrors(k, kWalk);
  if (s.phase == Phase::kDoubleSupport) addErrors(k, kDouble);
  if (s.phase == Phase::kSingleSupport) addErrors(k, kSingle);
  if (k.t < window_end_) addErrors(k, kTouchdown);
  real_vs_cmd_.add((k.dcm_est - k.dcm_cmd).head<2>().squaredNorm());
}

/// Each swing foot is watched from its footstep's single support's start until it touches down
/// or swings again: its true contact ends (lift-off, possibly already in the double support
/// before), then begins again (the touchdown, once), also after the other foot's swing began.
void WalkMetrics::trackTouchdown(const WalkTick& k, const ow::walking::DcmPlan::Segment& s) {
  const int steps = static_cast<int>(walk_->footsteps().size());
  if (s.phase == Phase::kSingleSupport && s.step_index != last_swing_ && s.step_index < steps) {
    last_swing_ = s.step_index;
    const std::size_t f =
        footIndex(walk_->footsteps()[static_cast<std::size_t>(s.step_index)].foot);
    watching_[f] = true;
    lifted_[f] = false;
  }
  for (std::size_t f = 0; f < 2; ++f) {
    if (!watching_[f]) continue;
    if (!k.contact[f]) {
      lifted_[f] = true;
    } else if (lifted_[f]) {
      watching_[f] = false;
      ++touchdowns_;
      window_end_ = k.t + kTouchdownWindow - 0.5 * dt_;
    }
  }
}

/// A foot is in stance while the plan stands on it (both feet in double support, the support
/// foot in single support) and its true sole contact holds; its slip is the sole centre's
/// horizontal distance from where it entered stance.
void WalkMetrics::trackSlip(const WalkTick& k, const ow::walking::DcmPlan::Segment& s) {
  for (std::size_t f = 0; f < 2; ++f) {
    const bool planned = s.phase != Phase::kSingleSupport ||
                         (s.support_foot.has_value() && footIndex(*s.support_foot) == f);
    const bool stance = planned && k.contact[f];
    if (stance && !in_stance_[f]) anchor_[f] = k.sole[f];
    in_stance_[f] = stance;
    if (!stance) continue;
    slip_seen_ = true;
    slip_max_ = std::max(slip_max_, (k.sole[f] - anchor_[f]).norm());
  }
}

void WalkMetrics::addErrors(const WalkTick& k, Window w) {
  dcm_est_[w].add((k.dcm_est - k.dcm_true).head<2>().squaredNorm());
  dcm_lpf_[w].add((k.dcm_lpf - k.dcm_true).head<2>().squaredNorm());
  com_est_[w].add((k.com_est - k.com_true).squaredNorm());
  comvel_est_[w].add((k.comvel_est - k.comvel_true).squaredNorm());
}

void WalkMetrics::write(MetricValues& m) const {
  const char* window[kWindows] = {"", "_ds", "_ss", "_touchdown"};
  for (int w = 0; w < kWindows; ++w) {
    const std::string suffix = window[w];
    m["walk_dcm_est_rmse" + suffix + "_m"] = dcm_est_[w].value();
    m["walk_dcm_lpf_rmse" + suffix + "_m"] = dcm_lpf_[w].value();
    m["walk_com_est_rmse" + suffix + "_m"] = com_est_[w].value();
    m["walk_comvel_est_rmse" + suffix + "_mps"] = comvel_est_[w].value();
  }
  m["walk_dcm_est_to_lpf_rmse_ratio"] = dcm_est_[kWalk].value() / dcm_lpf_[kWalk].value();
  m["walk_dcm_real_vs_cmd_rmse_m"] = real_vs_cmd_.value();
  m["walk_foot_slip_max_m"] = slip_seen_ ? slip_max_ : kNaN;
}

}  // namespace ow::scenarios

#include "ow/scenarios/planned_walk.hpp"

#include <algorithm>

namespace ow::walking {

namespace {

FootPose& footOf(Stance& s, Side side) {
  return side == Side::kLeft ? s.left : s.right;
}

void setFoot(ow::sim::FootReference& f, const FootPose& pose) {
  f.lift_position = f.land_position = pose.position;
  f.lift_yaw = f.land_yaw = pose.yaw;
  f.swinging = false;
  f.progress = 0.0;
}

}  // namespace

PlannedWalk::PlannedWalk(const Stance& stance, std::vector<Footstep> steps, const DcmStart& start,
                         const DcmPlanParams& params, double start_time)
    : steps_(std::move(steps)),
      plan_(plan(stance, steps_, start, params)),
      start_time_(start_time) {
  // both feet before each footstep, and the start of each swing (docs/walking.md, Timeline)
  Stance s = stance;
  double t = 0.0;
  for (const Footstep& step : steps_) {
    before_.push_back(s);
    t += step.double_support_time;
    swing_begin_.push_back(t);
    t += step.step_time;
    footOf(s, step.foot) = FootPose{step.position, step.yaw};
  }
  before_.push_back(s);
}

void PlannedWalk::sample(double t, ow::sim::WalkReference& out) const noexcept {
  const double tau = std::max(t - start_time_, 0.0);
  const DcmSample p = plan_.sample(tau);
  out.dcm = p.dcm;
  out.dcm_velocity = p.dcm_velocity;
  out.com = p.com;
  // the feet: where they stand before the next footstep; its foot swings in single support
  const auto k =
      static_cast<std::size_t>(std::clamp(p.step_index, 0, static_cast<int>(steps_.size())));
  const Stance& s = before_[k];
  setFoot(out.feet[0], s.left);
  setFoot(out.feet[1], s.right);
  out.steps_landed = static_cast<int>(k);
  if (p.phase == Phase::kSingleSupport && k < steps_.size()) {
    const Footstep& step = steps_[k];
    ow::sim::FootReference& f = out.feet[footIndex(step.foot)];
    f.land_position = step.position;
    f.land_yaw = step.yaw;
    f.swinging = true;
    f.progress = std::clamp((tau - swing_begin_[k]) / step.step_time, 0.0, 1.0);
  }
}

}  // namespace ow::walking

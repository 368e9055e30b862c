// A walk for the harness: footsteps from a WalkGenerator, their DCM plan (dcm_plan.hpp), and the
// per-tick reference the walking controller tracks (ow::sim::WalkReferenceSource): the plan's DCM
// and CoM, each foot's lift-off and landing pose and its swing progress. Frames W; SI units.
#pragma once

#include <vector>

#include "ow/scenarios/dcm_plan.hpp"
#include "ow/scenarios/footsteps.hpp"
#include "ow/sim/walking_controller.hpp"

namespace ow::walking {

/// The plan of a walk started at simulation time `start_time`; before it the reference holds
/// the start state, after it the final stance.
class PlannedWalk final : public ow::sim::WalkReferenceSource {
 public:
  /// Plans `steps` from `stance` and `start` with `params`; throws std::invalid_argument (plan()).
  PlannedWalk(const Stance& stance, std::vector<Footstep> steps, const DcmStart& start,
              const DcmPlanParams& params, double start_time);

  void sample(double t, ow::sim::WalkReference& out) const noexcept override;

  const DcmPlan& dcmPlan() const noexcept { return plan_; }
  const std::vector<Footstep>& footsteps() const noexcept { return steps_; }
  /// simulation time at which the plan ends (DCM at rest over the final mid-feet point) (s)
  double endTime() const noexcept { return start_time_ + plan_.duration(); }
  double startTime() const noexcept { return start_time_; }
  /// the stance the walk starts from
  const Stance& stance() const noexcept { return before_.front(); }
  /// simulation time footstep k lifts off (its single support begins) (s)
  double liftTime(std::size_t k) const noexcept { return start_time_ + swing_begin_[k]; }

 private:
  std::vector<Footstep> steps_;
  DcmPlan plan_;
  double start_time_ = 0.0;
  std::vector<Stance> before_;       // both feet before footstep k lifts off; [N] = final
  std::vector<double> swing_begin_;  // start of footstep k's single support (s since start)
};

}  // namespace ow::walking

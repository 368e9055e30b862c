// Push recovery by stepping (issue 15 item 4): while the robot stands on the balancer, a step is
// taken once the ICP leaves what the ankles can capture, and placed in the one-step capture region
// (capture_region.hpp, docs/lipm.md L13–L14).
//
//   trigger   the ICP ξ more than `trigger_margin` outside the support polygon of both soles;
//             the step is chosen `decision_delay` later, for the ICP then
//   swing     the foot on the side the ICP left toward (across the mid-feet heading); ahead or
//             behind, the foot carrying less weight
//   landing   ξ_T = c + (ξ − c) e^{ωT}: the ICP at touchdown with the CoP held at the stance sole's
//             point c nearest to ξ (the ankles' utmost), T = weight shift + swing time; the nearest
//             point of the capture region (the stance sole's corners projected by T, within reach
//             and on the swing side) when ξ_T is outside it; no step when that region is empty
//             (the runner's choice: the ankles go on)
//   execution a reference for that one footstep (RecoveryWalk) from the measured CoM and DCM,
//             tracked by the walking controller (Harness::setWalk) in place of the balancer;
//             while the foot swings the landing is re-chosen every tick for the ICP then and the
//             time left (step adjustment), until `freeze_time` before touchdown
//
// All points are 2-D in W (x, y; z up), SI units. Eigen and the LIPM library; nothing needs
// MuJoCo. Allocates (harness side).
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "ow/scenarios/capture_region.hpp"
#include "ow/scenarios/footsteps.hpp"
#include "ow/sim/walking_controller.hpp"

namespace ow::walking {

/// Settings of the recovery step (scenario `stepping:`).
struct SteppingSpec {
  /// step once the ICP is this far outside the two soles' support polygon (m); negative = inside
  double trigger_margin = 0.0;
  /// after the trigger the balancer goes on for this long (s) before the step is chosen and the
  /// walking controller takes over (0: at once; 0.05 s lets a push still acting at the trigger
  /// end first: step_push_forward 7/8 recover at 40 N s and 5/8 at 42, against 8/8 and 8/8)
  double decision_delay = 0.0;
  /// double support before lift-off (s), > 0
  double weight_shift_time = 0.02;
  /// single support: the swing (s), > 0
  double swing_time = 0.5;
  /// after the landing the reference DCM decays to the mid-feet point with time constant half
  /// this (s), > 0
  double final_double_support_time = 0.8;
  /// while the foot swings, the landing is re-chosen every tick for the ICP then and the time
  /// left, until this long before touchdown (s); the swing time then stays (step adjustment)
  double freeze_time = 0.05;
  /// leg reach: largest distance of the landing sole centre from the stance sole centre (m)
  double reach = 0.45;
  /// least distance of the landing sole centre from the stance sole's centre line (m): the
  /// footstep limits' (footsteps.hpp), a 0.10 m sole and 2 cm between the soles
  double min_width = 0.12;
  /// once a step has landed, the ICP is watched again on the new stance: at most this many steps
  int max_steps = 1;
  /// the walking controller's gains
  ow::sim::WalkingConfig controller;
};

/// Sole rectangle half sizes along the foot's x and y (m).
using SoleHalfSize = Eigen::Vector2d;

/// The recovery step chosen for one ICP.
struct RecoveryStep {
  /// the footstep (swing foot, landing sole centre and yaw, times)
  Footstep footstep;
  /// the one-step capture region it was chosen in
  ow::lipm::CaptureRegion region;
  /// the CoP held on the stance sole: its point nearest to the ICP, cop_margin inside (m)
  Eigen::Vector2d cop = Eigen::Vector2d::Zero();
  /// the ICP at touchdown with the CoP held there (m)
  Eigen::Vector2d icp_at_touchdown = Eigen::Vector2d::Zero();
  /// whether the landing is inside the region (false when the region is empty: then the landing
  /// is the point within reach nearest to icp_at_touchdown)
  bool in_region = false;
};

/// The sole of `foot` as a CCW polygon (W, m).
std::vector<Eigen::Vector2d> soleCorners(const FootPose& foot, const SoleHalfSize& half);

/// Support polygon of both soles of `stance` (W, m): the convex hull of their corners.
ow::lipm::ConvexPolygon supportPolygon(const Stance& stance,
                                       const std::array<SoleHalfSize, 2>& soles);

/// The point of the convex CCW polygon `polygon` nearest to `p` (p itself if inside); `p` if
/// the polygon is empty.
Eigen::Vector2d nearestPoint(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p);

/// Whether the ICP `icp` needs a step: more than spec.trigger_margin outside the support.
bool needsStep(const ow::lipm::ConvexPolygon& support, const Eigen::Vector2d& icp,
               const SteppingSpec& spec) noexcept;

/// The recovery step for the ICP `icp` (m) from `stance`, ω `omega` (1/s) and the feet's loads
/// `load` {left, right} (N): the swing side, then landingFor() with T = weight shift + swing
/// time. Throws std::invalid_argument (capture_region.hpp) on bad inputs.
RecoveryStep chooseRecoveryStep(const Stance& stance, const std::array<SoleHalfSize, 2>& soles,
                                const Eigen::Vector2d& icp, double omega,
                                const std::array<double, 2>& load, const SteppingSpec& spec);

/// The landing of `swing` for the ICP `icp` with `time_to_touchdown` (s) left: ξ_T and the
/// capture region of the other foot's sole (the file's comment); the footstep's times are
/// spec's. Throws std::invalid_argument (capture_region.hpp) on bad inputs.
RecoveryStep landingFor(const Stance& stance, const std::array<SoleHalfSize, 2>& soles,
                        const Eigen::Vector2d& icp, double omega, Side swing,
                        double time_to_touchdown, const SteppingSpec& spec);

/// The recovery step's reference, what the walking controller tracks (not a DcmPlan: that one
/// plans from the DCM at rest over the feet, and its CoM command pulled a pushed robot back):
///
///   until touchdown  ξ_ref = c + (ξ₀ − c) e^{ωτ}: the DCM the pushed robot has with its CoP held
///                    at c, the stance sole's point nearest to ξ₀ (cop_margin inside)
///   after it         ξ_ref = m + (ξ_T − m) e^{−(τ − T)/τ_s}, m the mid-feet point, ξ_T the
///                    reference at touchdown, τ_s half the final double support
///   CoM              ẋ = −ω (x − ξ_ref) integrated exactly from the measured CoM x₀
///
/// The footstep's landing may move while the foot swings (moveLanding()).
class RecoveryWalk final : public ow::sim::WalkReferenceSource {
 public:
  /// From `stance`, the ICP `icp` and the CoM `com` (W, m) at simulation time `start_time`, ω
  /// `omega`, the CoP `cop` held on the stance sole (W, m).
  RecoveryWalk(const Stance& stance, const Footstep& footstep, const Eigen::Vector2d& icp,
               const Eigen::Vector3d& com, const Eigen::Vector2d& cop, double omega,
               double final_double_support_time, double start_time);

  void sample(double t, ow::sim::WalkReference& out) const noexcept override;

  /// Moves the footstep's landing to `position` (W, m).
  void moveLanding(const Eigen::Vector2d& position) noexcept { footstep_.position = position; }
  const Footstep& footstep() const noexcept { return footstep_; }
  /// simulation times the reference starts and the foot lands (s)
  double startTime() const noexcept { return start_time_; }
  double landingTime() const noexcept { return start_time_ + touchdown(); }

 private:
  double touchdown() const noexcept { return footstep_.double_support_time + footstep_.step_time; }
  /// ξ_ref, ξ̇_ref and the CoM at τ (s since the start)
  void dcmAt(double tau, Eigen::Vector2d& xi, Eigen::Vector2d& xi_dot,
             Eigen::Vector2d& x) const noexcept;

  Stance stance_;
  Footstep footstep_;
  Eigen::Vector2d icp_, cop_;
  Eigen::Vector3d com_;
  double omega_ = 1.0;
  double settle_time_ = 0.4;  // τ_s
  double start_time_ = 0.0;
};

}  // namespace ow::walking

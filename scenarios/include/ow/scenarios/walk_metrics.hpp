// The metrics through the gait (issue 15, item 6): the estimator's errors per phase of the walk's
// plan (double support, single support, the 50 ms after each touchdown), the real-vs-commanded
// DCM difference, the stance feet's slip. Accumulated tick by tick in constant memory (sums and
// counts, one watch and one anchor per foot), like online_metrics.hpp. The phase is the plan's
// (what the controller tracks); a touchdown is the tick the swinging foot's true sole contact
// begins again after it left the ground (watched until that foot swings again: a late landing
// after the other foot's swing began counts); the slip is from the true sole poses. Frames W,
// SI units. Nothing here needs MuJoCo: the runner fills a WalkTick from its StepRecord and mjData.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>

#include "ow/scenarios/metrics.hpp"
#include "ow/scenarios/planned_walk.hpp"

namespace ow::scenarios {

/// What WalkMetrics reads of one tick (W, m, m/s).
struct WalkTick {
  /// simulation time (s)
  double t = 0.0;
  /// DCM: true, estimated (real robot), low-pass baseline, commanded robot's estimate
  Eigen::Vector3d dcm_true = Eigen::Vector3d::Zero();
  Eigen::Vector3d dcm_est = Eigen::Vector3d::Zero();
  Eigen::Vector3d dcm_lpf = Eigen::Vector3d::Zero();
  Eigen::Vector3d dcm_cmd = Eigen::Vector3d::Zero();
  /// CoM position and velocity: true and estimated
  Eigen::Vector3d com_true = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_est = Eigen::Vector3d::Zero();
  Eigen::Vector3d comvel_true = Eigen::Vector3d::Zero();
  Eigen::Vector3d comvel_est = Eigen::Vector3d::Zero();
  /// true sole contact with the floor and the true sole centre (x, y), left and right
  std::array<bool, 2> contact{};
  std::array<Eigen::Vector2d, 2> sole{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
};

/// The per-phase metrics of one walk (walk_* in metricCatalog()).
class WalkMetrics {
 public:
  /// Length of the window after each touchdown (s).
  static constexpr double kTouchdownWindow = 0.05;

  /// For `walk` (null: a run that does not walk, every metric NaN), the error samples from
  /// `settle_s` on, ticks of `dt` (s). `walk` must outlive this.
  WalkMetrics(const ow::walking::PlannedWalk* walk, double settle_s, double dt);

  /// Adds tick `k` (times increasing).
  void add(const WalkTick& k);

  /// walk_dcm_*, walk_com_*, walk_comvel_*, walk_foot_slip_max_m into `m`.
  void write(MetricValues& m) const;

  /// touchdowns found so far (at most one per footstep)
  int touchdowns() const noexcept { return touchdowns_; }

  /// sum of squares and count of one error, RMS = √(sum / n) (NaN without samples)
  struct Rms {
    double sum = 0.0;
    std::size_t n = 0;
    void add(double squared) {
      sum += squared;
      ++n;
    }
    double value() const;
  };
  /// where a sample falls: the whole walk, double support, single support, after a touchdown
  enum Window { kWalk, kDouble, kSingle, kTouchdown, kWindows };

 private:
  /// the plan's segment at time t (its cursor only moves forward)
  const ow::walking::DcmPlan::Segment& segmentAt(double t);
  void trackTouchdown(const WalkTick& k, const ow::walking::DcmPlan::Segment& s);
  void trackSlip(const WalkTick& k, const ow::walking::DcmPlan::Segment& s);
  void addErrors(const WalkTick& k, Window w);

  const ow::walking::PlannedWalk* walk_;
  double settle_s_, dt_;
  std::size_t segment_ = 0;
  // touchdown: the last single support's footstep; per foot, watched for its touchdown, left the
  // ground; the end of the last touchdown's window
  int last_swing_ = -1;
  std::array<bool, 2> watching_{}, lifted_{};
  double window_end_ = -1.0;
  int touchdowns_ = 0;
  // slip: per foot, in stance now, where it entered stance, the largest displacement since
  std::array<bool, 2> in_stance_{};
  std::array<Eigen::Vector2d, 2> anchor_{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  double slip_max_ = 0.0;
  bool slip_seen_ = false;
  // errors per window: DCM est, DCM lpf, CoM est (3-D), CoM velocity est (3-D)
  std::array<Rms, kWindows> dcm_est_{}, dcm_lpf_{}, com_est_{}, comvel_est_{};
  Rms real_vs_cmd_;
};

}  // namespace ow::scenarios

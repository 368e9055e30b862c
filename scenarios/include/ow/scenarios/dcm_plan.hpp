// DCM walking pattern generator after Englsberger, Ott, Albu-Schäffer, "Three-Dimensional
// Bipedal Walking Control Based on Divergent Component of Motion", IEEE T-RO 31(2), 2015:
// constant CoM height, one VRP waypoint per support foot, end-of-step DCMs by a backward
// recursion from rest at the final mid-feet point, continuous double support by a cubic (Hermite)
// DCM between the exponential single-support pieces, and the CoM by exact integration of
// ẋ = −ω (x − ξ) piece by piece.
//
// All vectors are in the world frame W (z up, flat ground z = 0), SI units. Equations are
// numbered as in docs/walking.md (W1 …). plan() allocates (harness side); DcmPlan::sample()
// allocates nothing. Eigen only; nothing needs MuJoCo.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "ow/scenarios/footsteps.hpp"

namespace ow::walking {

/// Parameters of the plan.
struct DcmPlanParams {
  /// constant CoM height z₀ above the ground z = 0 (m); the VRP is z₀ above each foot  (W1)
  double com_height = 0.9;
  /// gravitational acceleration magnitude g (m/s²); ω = √(g / z₀)  (W1)
  double gravity = 9.81;
  /// fraction α ∈ [0, 1] of each double support before the nominal VRP switch (the paper's
  /// Δt_DS,ini = α Δt_DS, Δt_DS,end = (1 − α) Δt_DS); the start shift has all of it after  (W6, W8)
  double double_support_split = 0.5;
  /// double support after the last footstep lands, in which the DCM comes to rest over the
  /// final mid-feet point (s), > 0
  double final_double_support_time = 0.6;
};

/// State the plan starts from.
struct DcmStart {
  /// CoM position in W (m); z normally z₀
  Eigen::Vector3d com{0.0, 0.0, 0.9};
  /// CoM velocity in W (m/s); the DCM starts at ξ₀ = x₀ + ẋ₀/ω  (W2)
  Eigen::Vector3d com_velocity = Eigen::Vector3d::Zero();
  /// DCM velocity in W (m/s), ω (ξ₀ − r_vrp(0)); zero when starting at rest
  Eigen::Vector3d dcm_velocity = Eigen::Vector3d::Zero();
};

/// What the robot is standing on.
enum class Phase {
  /// both feet, the DCM moving from one VRP to the next (cubic, W9)
  kDoubleSupport,
  /// one foot, the other swinging; the VRP is fixed over the support foot (exponential, W5)
  kSingleSupport,
  /// both feet after the plan's end: DCM at rest over the final mid-feet point
  kStanding,
};

/// The plan at one instant, all in W.
struct DcmSample {
  /// time since the plan's start (s)
  double time = 0.0;
  /// DCM ξ (m)
  Eigen::Vector3d dcm = Eigen::Vector3d::Zero();
  /// DCM velocity ξ̇ (m/s)
  Eigen::Vector3d dcm_velocity = Eigen::Vector3d::Zero();
  /// virtual repellent point r_vrp = ξ − ξ̇/ω (m)  (W2)
  Eigen::Vector3d vrp = Eigen::Vector3d::Zero();
  /// enhanced CMP r_vrp − (0, 0, z₀) (m), on the ground; the CoP when the angular momentum
  /// about the CoM is constant
  Eigen::Vector3d ecmp = Eigen::Vector3d::Zero();
  /// CoM x from ẋ = −ω (x − ξ), integrated exactly from the start (m)  (W10–W12)
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  /// CoM velocity ẋ = −ω (x − ξ) (m/s)
  Eigen::Vector3d com_velocity = Eigen::Vector3d::Zero();
  Phase phase = Phase::kStanding;
  /// the support foot in single support; nullopt with both feet down
  std::optional<Side> support_foot;
  /// index of the next footstep to land (its double support and swing); the number of
  /// footsteps once the last has landed
  int step_index = 0;
};

/// A planned DCM trajectory; built by plan().
class DcmPlan {
 public:
  /// The plan at time `t` (s since the start); t < 0 or NaN is sampled at 0, t past duration()
  /// gives the DCM at rest and the CoM converging to it. Allocates nothing.
  DcmSample sample(double t) const noexcept;

  /// ω = √(g / z₀) (1/s)  (W1).
  double omega() const noexcept { return omega_; }
  /// Time the DCM comes to rest over the final mid-feet point (s): the final double support's end.
  double duration() const noexcept;
  /// VRP waypoints (W, m): r_vrp,k over the support foot of footstep k, k < N, and
  /// r_vrp,N over the final mid-feet point  (W4)
  const std::vector<Eigen::Vector3d>& vrpWaypoints() const noexcept { return vrp_; }
  /// DCM at the nominal switch into VRP k, ξ_ini,k = ξ_eos,k−1 (W, m)  (W7)
  const std::vector<Eigen::Vector3d>& initialDcm() const noexcept { return ini_; }
  /// DCM at the nominal switch out of VRP k, ξ_eos,k = ξ_ini,k+1, and ξ_eos,N = r_vrp,N (W, m) (W7)
  const std::vector<Eigen::Vector3d>& endOfStepDcm() const noexcept { return eos_; }
  /// Nominal switch time into VRP k (s): 0 for k = 0, then α into each double support  (W6)
  const std::vector<double>& switchTimes() const noexcept { return switch_; }
  /// Times (s) at which a phase ends and the next begins, in order; the last is duration().
  std::vector<double> phaseBoundaries() const;

  /// One piece of the trajectory, [begin, end) in time.
  struct Segment {
    enum class Kind { kExponential, kCubic, kRest };
    Kind kind = Kind::kRest;
    /// start time (s)
    double begin = 0.0;
    /// exponential and rest: the constant VRP (W, m)
    Eigen::Vector3d vrp = Eigen::Vector3d::Zero();
    /// exponential: ξ at `begin` (W, m)
    Eigen::Vector3d dcm_begin = Eigen::Vector3d::Zero();
    /// cubic: ξ(s) = Σ c_k s^k, s = t − begin, column k = c_k (W, m/s^k)
    Eigen::Matrix<double, 3, 4> cubic = Eigen::Matrix<double, 3, 4>::Zero();
    /// CoM at `begin` (W, m)
    Eigen::Vector3d com_begin = Eigen::Vector3d::Zero();
    Phase phase = Phase::kStanding;
    std::optional<Side> support_foot;
    int step_index = 0;
  };
  /// The pieces in time order; the last is the rest after duration().
  const std::vector<Segment>& segments() const noexcept { return segments_; }

 private:
  friend DcmPlan plan(const Stance&, const std::vector<Footstep>&, const DcmStart&,
                      const DcmPlanParams&);
  double omega_ = 1.0;
  double com_height_ = 0.9;
  std::vector<Eigen::Vector3d> vrp_;
  std::vector<Eigen::Vector3d> ini_;
  std::vector<Eigen::Vector3d> eos_;
  std::vector<double> switch_;
  std::vector<Segment> segments_;
  std::vector<double> begins_;  // segments_[i].begin, for the search in sample()
};

/// The DCM plan of `steps` walked from `stance`, starting from `start`: VRP waypoints (W4),
/// end-of-step DCMs backwards from rest (W7), cubic double supports (W8, W9), CoM (W10–W12).
/// Throws std::invalid_argument naming the value if a parameter is out of range, a footstep
/// pose or the start is not finite, or a footstep time is not > 0 (check reach and overlap with
/// validate() first). An empty `steps` plans only the final shift to the stance's mid-feet point.
DcmPlan plan(const Stance& stance, const std::vector<Footstep>& steps, const DcmStart& start,
             const DcmPlanParams& params = {});

}  // namespace ow::walking

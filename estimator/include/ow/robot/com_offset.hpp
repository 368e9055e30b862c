// The horizontal CoM offset of the robot-side mass model, estimated from the ankle F/T centre of
// pressure (the ZMP) and the CoM acceleration (Xinjilefu et al. 2014; the DCM bias of
// state-observation's LipmDcmEstimator, which mc_rtc's stabilizer uses, is the peer).
//
// A URDF whose masses are off (a heavier arm, an unmodeled battery or payload) puts the kinematic
// CoM c_k a distance δ from the true one: c = c_k + δ. The ground reaction balances the robot
// about its true CoM: with the ZMP p measured by the ankle F/T sensors, the LIPM relation
// c̈ = ω²(c − p) + f/m (horizontal, f an external force, ω = 1/b) gives
//
//     p − c_k + b² c̈ = δ + b² f/m                                                        (O1)
//
// The acceleration is taken as the derivative of the CoMM's filtered CoM velocity, through a
// first-order low-pass L of time constant τ applied to the whole relation:
//
//     y = L(p − c_k) + (b²/τ)(ċ − L(ċ)) = δ + b² L(f)/m                                   (O2)
//
// since L(c̈) = (ċ − L(ċ))/τ. So a motion the LIPM explains (a sway, the balancer moving the CoM
// after δ̂ changed) does not move y, and the accelerometer is not needed: the CoMM's acceleration
// output carries the accelerometer's residual bias and the pelvis's vibration, measured standing
// as a slow part of up to 4 mm and a per-tick spread of 110 mm in b²c̈ (docs/robot.md,
// *CoM offset*), where the velocity's derivative through L is unbiased.
//
// δ is a random walk (a payload picked up moves it). y's error is taken as white noise through L
// (per-sample standard deviation σ): of low-frequency spectral density D = σ²·2τ, entered as
// variance D/dt per tick, the same information per second at any tick rate, so the covariance
// does not shrink faster than the data allow. In steady state δ̂ averages y over √D/random_walk.
//
// An offset and a persistent push: a constant horizontal force f is, through (O2), the offset
// b²f/m, and the DCM corrected by it, ξ' = ξ + b²f/m, obeys the forceless LIPM ξ̇' = ω(ξ' − p):
// the CoP that holds ξ' still is the one that balances the force. So a force that lasts (a
// slope, a cable pulling) is absorbed on purpose, at the random walk's rate; a push (hundreds of
// N for a fraction of a second: b²f/m ≥ 0.1 m) fails the χ² gate, and δ then stays frozen for
// hold_time, through the recovery.
//
// Observable only when it should be: the caller says whether the robot stands on flat feet
// (ComOffsetObservation::disturbed: a loaded foot rolling, no foot loaded) and whether this
// tick's inputs are usable (observable: the weight on the feet, the wrenches read, the CoMM
// trusting its kinematics). Disturbed, faster than quasi_static_speed or gated: δ is only
// propagated, and for hold_time after; an unusable tick is left out on its own.
#pragma once

#include <Eigen/Core>

#include <string>

#include "ow/estimator/kalman_filter.hpp"

namespace ow {

/// Settings of the CoM offset estimator. Defaults: the project humanoid with default sensors
/// (docs/robot.md, *CoM offset*, says where each number comes from).
struct ComOffsetConfig {
  /// estimate the offset (false: δ stays 0 and the estimates are the CoMM's). Off by default: on
  /// a robot whose URDF is right it costs the standing DCM ~0.6 mm (the measured ZMP of the
  /// project humanoid stands 1.6 mm behind its CoM on average, which the offset takes in);
  /// switch it on for a robot whose mass model is in doubt (docs/robot.md, *CoM offset*)
  bool enabled = false;
  /// prior standard deviation of δ per axis (m): how far a robot's URDF CoM may be off
  double initial_stddev = 0.03;
  /// random walk of δ (m/√s): how fast the mass distribution may change (a payload of 2 kg
  /// placed 0.4 m off a 40 kg robot's CoM moves it 20 mm; tracked in about √D / random_walk s)
  double random_walk = 1e-4;
  /// time constant τ of the observation's low-pass L (s) and the standard deviation σ of the
  /// filtered observation (O2) standing (m): its error's low-frequency density is D = σ²·2τ
  double observation_time_constant = 0.1;
  double observation_stddev = 0.002;
  /// the LIPM is a linearization about standing: the CoMM's horizontal CoM speed below this
  /// (m/s)
  double quasi_static_speed = 0.1;
  /// |δ| per axis is kept within this bound (m): a larger offset is another robot
  double max_offset = 0.06;
  /// χ² gate of the observation against δ̂ with the per-tick variance σ² + P (2 degrees of
  /// freedom): beyond it the tick is a push, not information about the model (5.3 σ: a
  /// per-tick outlier of the noise every few minutes, each freezing δ for hold_time)
  double gate_probability = 1.0 - 1e-6;
  /// after a tick that was not observable or gated, δ stays frozen this long (s)
  double hold_time = 0.3;
  /// the ZMP relation holds only while the feet carry the robot's weight: total normal load
  /// within (1 ± load_tolerance)·m g (not in flight, not at an impact; standing, the ankle
  /// sensors read 75–105 % of the weight from tick to tick: the feet's own weight is below
  /// them and the legs vibrate)
  double load_tolerance = 0.5;

  /// An empty string if every setting is valid, else the first bad one named.
  std::string validate() const;
};

/// One tick's observation of the offset (W, m; horizontal).
struct ComOffsetObservation {
  /// measured ZMP p: the ankle CoPs weighted by their normal loads
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();
  /// the model's CoM c_k and its velocity (the CoMM's filtered ones, before the offset; m/s)
  Eigen::Vector2d com = Eigen::Vector2d::Zero();
  Eigen::Vector2d com_velocity = Eigen::Vector2d::Zero();
  /// DCM time constant b = 1/ω (s)
  double dcm_time_constant = 0.0;
  /// this tick's inputs are usable (the weight on the feet, the wrenches read, the kinematics
  /// trusted); a tick that is not is left out on its own
  bool observable = false;
  /// the robot is not standing on flat feet (a loaded foot rolling, none loaded): frozen, and
  /// held for hold_time after, as when com_velocity fails the quasi-static test
  bool disturbed = false;
};

/// What one ComOffsetEstimator::update() did.
enum class ComOffsetResult {
  kDisabled,  ///< estimation switched off: δ = 0
  kUpdated,   ///< the observation corrected δ
  kFrozen,    ///< not observable, not quasi-static, or within hold_time of such a tick: δ
              ///< propagated only
  kGated,     ///< the observation failed the χ² gate (a push): δ propagated only, hold starts
  kClamped,   ///< corrected, and δ reached max_offset on an axis: kept at the bound
};

/// Kalman filter of the horizontal CoM offset δ (2 states, random walk). update() is noexcept,
/// allocates nothing and runs in constant time.
class ComOffsetEstimator {
 public:
  /// `config` must be valid (validate() empty) and outlive the estimator.
  explicit ComOffsetEstimator(const ComOffsetConfig& config) noexcept;

  /// One tick of dt seconds (> 0): the random walk, then (O1) unless frozen or gated.
  ComOffsetResult update(const ComOffsetObservation& o, double dt) noexcept;

  /// Back to the prior (δ = 0, initial_stddev).
  void clear() noexcept;

  /// estimated offset δ = true CoM − model CoM (W, m) and its covariance (m²)
  Eigen::Vector2d offset() const noexcept { return kf_.state(); }
  const Eigen::Matrix2d& covariance() const noexcept { return kf_.covariance(); }

 private:
  using OffsetKf = KalmanFilter<2, 1, 2>;
  // stages of update()
  void propagate(double dt) noexcept;
  Eigen::Vector2d filterObservation(const ComOffsetObservation& o, double dt) noexcept;
  bool gate(const Eigen::Vector2d& y) const noexcept;
  ComOffsetResult correct(const Eigen::Vector2d& y, double dt) noexcept;

  const ComOffsetConfig* config_;
  double gate_threshold_ = 0.0;  // χ²(2) quantile at gate_probability
  OffsetKf kf_;
  double frozen_for_ = 0.0;  // time left before observations are used again (s)
  // the observation's low-passes L(p − c_k), L(ċ) (W, m and m/s), started at the first tick
  bool filter_started_ = false;
  Eigen::Vector2d lp_pc_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d lp_velocity_ = Eigen::Vector2d::Zero();
};

}  // namespace ow

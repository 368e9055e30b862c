#include "ow/robot/com_offset.hpp"

#include <algorithm>
#include <cmath>

namespace ow {

namespace {

bool positiveFinite(double x) {
  return x > 0.0 && std::isfinite(x);
}

}  // namespace

std::string ComOffsetConfig::validate() const {
  const std::pair<const char*, double> positive[] = {
      {"initial_stddev", initial_stddev},
      {"observation_stddev", observation_stddev},
      {"observation_time_constant", observation_time_constant},
      {"max_offset", max_offset},
      {"quasi_static_speed", quasi_static_speed},
  };
  for (const auto& [name, value] : positive) {
    if (!positiveFinite(value))
      return std::string("com_offset.") + name + ": expected a number > 0";
  }
  if (!(random_walk >= 0.0) || !std::isfinite(random_walk)) {
    return "com_offset.random_walk: expected a finite number >= 0";
  }
  if (!(gate_probability > 0.0 && gate_probability < 1.0)) {
    return "com_offset.gate_probability: expected a number in (0, 1)";
  }
  if (!(hold_time >= 0.0) || !std::isfinite(hold_time)) {
    return "com_offset.hold_time: expected a finite number >= 0";
  }
  if (!(load_tolerance > 0.0 && load_tolerance < 1.0)) {
    return "com_offset.load_tolerance: expected a number in (0, 1)";
  }
  return {};
}

ComOffsetEstimator::ComOffsetEstimator(const ComOffsetConfig& config) noexcept
    : config_(&config),
      // the χ² quantile of 2 degrees of freedom in closed form: P(x) = 1 − e^(−x/2)
      gate_threshold_(-2.0 * std::log1p(-config.gate_probability)) {
  clear();
}

void ComOffsetEstimator::clear() noexcept {
  // disabled: δ = 0 exactly, with no variance to add to the estimates
  const double s = config_->enabled ? config_->initial_stddev : 0.0;
  kf_.reset(OffsetKf::State::Zero(), OffsetKf::StateMatrix::Identity() * (s * s));
  frozen_for_ = 0.0;
  filter_started_ = false;
}

ComOffsetResult ComOffsetEstimator::update(const ComOffsetObservation& o, double dt) noexcept {
  if (!config_->enabled) return ComOffsetResult::kDisabled;
  // random walk over the tick
  propagate(dt);
  frozen_for_ = std::max(0.0, frozen_for_ - dt);
  // the observation's low-passes run on every tick with finite inputs, used or not, so they are
  // settled whenever the observation is usable again
  const double b = o.dcm_time_constant;
  if (!o.zmp.allFinite() || !o.com.allFinite() || !o.com_velocity.allFinite() || !(b > 0.0) ||
      !std::isfinite(b)) {
    return ComOffsetResult::kFrozen;
  }
  const Eigen::Vector2d y = filterObservation(o, dt);
  // not while the robot is disturbed (a foot rolling, in flight) or moving fast, nor for
  // hold_time after (longer than the low-pass's memory)
  const bool slow = o.com_velocity.norm() <= config_->quasi_static_speed;
  if (o.disturbed || !slow) {
    frozen_for_ = config_->hold_time;
    return ComOffsetResult::kFrozen;
  }
  // a tick whose inputs are not usable is left out on its own (a vibration's load peak)
  if (!o.observable) return ComOffsetResult::kFrozen;
  // far from δ̂ by its noise: an external force (a push), frozen as well
  if (!gate(y)) {
    frozen_for_ = config_->hold_time;
    return ComOffsetResult::kGated;
  }
  if (frozen_for_ > 0.0) return ComOffsetResult::kFrozen;
  return correct(y, dt);
}

Eigen::Vector2d ComOffsetEstimator::filterObservation(const ComOffsetObservation& o,
                                                      double dt) noexcept {
  const Eigen::Vector2d pc = o.zmp - o.com;
  if (!filter_started_) {
    // the low-passes start at this tick's values (the first tick); hold_time lets them settle
    lp_pc_ = pc;
    lp_velocity_ = o.com_velocity;
    filter_started_ = true;
    frozen_for_ = std::max(frozen_for_, config_->hold_time);
  }
  // first-order low-pass L of time constant τ: L(p − c_k) and L(ċ), exact for inputs constant
  // over the tick
  const double tau = config_->observation_time_constant;
  const double gain = -std::expm1(-dt / tau);
  lp_pc_ += gain * (pc - lp_pc_);
  lp_velocity_ += gain * (o.com_velocity - lp_velocity_);
  // (O2): L(p − c_k) + b² L(c̈), with L(c̈) = (ċ − L(ċ))/τ
  const double b = o.dcm_time_constant;
  return lp_pc_ + (b * b / tau) * (o.com_velocity - lp_velocity_);
}

void ComOffsetEstimator::propagate(double dt) noexcept {
  // P grows by q·dt up to the prior (an offset unobserved for long is as unknown as at start)
  const double q = config_->random_walk * config_->random_walk * dt;
  const double prior = config_->initial_stddev * config_->initial_stddev;
  OffsetKf::StateMatrix& P = kf_.mutableCovariance();
  for (int i = 0; i < 2; ++i) P(i, i) = std::min(P(i, i) + q, prior);
}

bool ComOffsetEstimator::gate(const Eigen::Vector2d& y) const noexcept {
  // normalized residual against δ̂ with the filtered observation's variance σ² + P (not the
  // spectral density's per-tick equivalent, which is made for averaging, not for telling a push
  // from a sway)
  const double s2 = config_->observation_stddev * config_->observation_stddev;
  const Eigen::Matrix2d S = kf_.covariance() + Eigen::Matrix2d::Identity() * s2;
  const Eigen::Vector2d r = y - kf_.state();
  const double nis = r.dot(S.ldlt().solve(r));
  return nis <= gate_threshold_;
}

ComOffsetResult ComOffsetEstimator::correct(const Eigen::Vector2d& y, double dt) noexcept {
  // the observation's error is white noise through L: low-frequency density D = σ²·2τ, as white
  // noise of variance D/dt per tick
  const double s = config_->observation_stddev;
  const double r = s * s * 2.0 * config_->observation_time_constant / dt;
  const auto saved_x = kf_.state();
  const auto saved_P = kf_.covariance();
  if (kf_.update(y, OffsetKf::MeasurementMatrix::Identity(),
                 OffsetKf::MeasurementCovariance::Identity() * r) !=
          KalmanUpdateResult::kAccepted ||
      !kf_.state().allFinite() || !kf_.covariance().allFinite()) {
    kf_.reset(saved_x, saved_P);
    return ComOffsetResult::kFrozen;
  }
  // bounded: an offset beyond max_offset is another robot, not a model error
  OffsetKf::State& x = kf_.mutableState();
  const OffsetKf::State clamped = x.cwiseMax(-config_->max_offset).cwiseMin(config_->max_offset);
  if (clamped == x) return ComOffsetResult::kUpdated;
  x = clamped;
  return ComOffsetResult::kClamped;
}

}  // namespace ow

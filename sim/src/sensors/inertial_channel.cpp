#include "ow/sim/sensors/inertial_channel.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ow::sim {

namespace {

[[noreturn]] void fail(const std::string& what, const std::string& field, const std::string& rule,
                       double got) {
  std::ostringstream msg;
  msg << what << ": " << field << " must be " << rule << " (got " << got << ")";
  throw std::invalid_argument(msg.str());
}

void requireNonNegative(const std::string& what, const std::string& field, double value) {
  if (!(value >= 0.0) || std::isinf(value)) fail(what, field, "finite and >= 0", value);
}

}  // namespace

void InertialChannelConfig::validate(const std::string& what) const {
  requireNonNegative(what, "noise_density", noise_density);
  requireNonNegative(what, "bias_random_walk", bias_random_walk);
  requireNonNegative(what, "scale_factor_sigma", scale_factor_sigma);
  for (int i = 0; i < 3; ++i) {
    requireNonNegative(what, "turn_on_bias_sigma", turn_on_bias_sigma[i]);
    if (!std::isfinite(constant_bias[i])) fail(what, "constant_bias", "finite", constant_bias[i]);
    if (!std::isfinite(scale_factor_error[i]) || scale_factor_error[i] <= -1.0)
      fail(what, "scale_factor_error", "finite and > -1", scale_factor_error[i]);
  }
  if (!(range > 0.0)) fail(what, "range", "> 0 (infinity for none)", range);
  if (adc_bits < 0 || adc_bits > 32) fail(what, "adc_bits", "in 0..32", adc_bits);
  if (adc_bits > 0 && std::isinf(range))
    fail(what, "adc_bits", "0 when the range is infinite", adc_bits);
}

double saturateAndQuantize(double value, double range, double lsb) noexcept {
  // clamp (NaN stays NaN: the compares are false), then the nearest code
  double out = value < -range ? -range : (value > range ? range : value);
  if (lsb > 0.0) out = lsb * std::nearbyint(out / lsb);
  return out;
}

InertialChannel::InertialChannel(const InertialChannelConfig& config, double sample_rate_hz,
                                 std::uint64_t seed)
    : config_(config), rng_(seed) {
  config.validate("InertialChannel");
  if (!(sample_rate_hz > 0.0) || std::isinf(sample_rate_hz))
    fail("InertialChannel", "sample_rate_hz", "finite and > 0", sample_rate_hz);
  // discretization of the continuous densities at the sample rate (docs/sensors.md)
  white_sigma_ = config.noise_density * std::sqrt(sample_rate_hz);
  walk_sigma_ = config.bias_random_walk / std::sqrt(sample_rate_hz);
  lsb_ = config.adc_bits > 0 ? 2.0 * config.range / std::ldexp(1.0, config.adc_bits) : 0.0;
  // per-run errors, drawn in a fixed order: turn-on bias, then scale factor
  for (int i = 0; i < 3; ++i)
    fixed_bias_[i] = config.constant_bias[i] + config.turn_on_bias_sigma[i] * rng_.gaussian();
  for (int i = 0; i < 3; ++i)
    scale_error_[i] = config.scale_factor_error[i] + config.scale_factor_sigma * rng_.gaussian();
}

Eigen::Vector3d InertialChannel::sample(const Eigen::Vector3d& truth) noexcept {
  Eigen::Vector3d out;
  for (int i = 0; i < 3; ++i) {
    // bias random walk advances once per sample, then white noise on top
    walk_bias_[i] += walk_sigma_ * rng_.gaussian();
    const double noise = white_sigma_ * rng_.gaussian();
    const double raw = (1.0 + scale_error_[i]) * truth[i] + fixed_bias_[i] + walk_bias_[i] + noise;
    out[i] = saturateAndQuantize(raw, config_.range, lsb_);
  }
  return out;
}

}  // namespace ow::sim

// Error model of one triaxial inertial sensor (accelerometer or gyroscope): scale-factor error,
// constant and random-walk bias, white noise, saturation and output quantization.
// Discretization (docs/sensors.md): per-sample white σ = N·√fs, bias increment σ = K/√fs.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>

#include "ow/sim/sensors/rng.hpp"

namespace ow::sim {

/// Parameters of one triaxial channel, in the channel's unit u (m/s² for an accelerometer,
/// rad/s for a gyroscope), all three axes alike unless the member is a vector.
struct InertialChannelConfig {
  /// white noise density N (u/√Hz); Allan deviation at τ = 1 s equals N
  double noise_density = 0.0;
  /// bias random walk ("rate random walk") K (u/s/√Hz = u/√s³); Allan deviation K·√(τ/3)
  double bias_random_walk = 0.0;
  /// standard deviation of the turn-on bias drawn once per run, per axis (u)
  Eigen::Vector3d turn_on_bias_sigma = Eigen::Vector3d::Zero();
  /// bias added on top of the drawn one, for scenarios that want a known offset (u)
  Eigen::Vector3d constant_bias = Eigen::Vector3d::Zero();
  /// standard deviation of the scale-factor error drawn once per run, per axis (relative, 0.01 = 1
  /// %)
  double scale_factor_sigma = 0.0;
  /// scale-factor error added on top of the drawn one, per axis (relative)
  Eigen::Vector3d scale_factor_error = Eigen::Vector3d::Zero();
  /// measurement range ±range (u); outputs saturate there; infinity = no saturation
  double range = std::numeric_limits<double>::infinity();
  /// ADC resolution over the full range 2·range (bits); 0 = no quantization; LSB = 2·range/2^bits
  int adc_bits = 0;

  /// Throws std::invalid_argument naming `what` and the offending field if a value is out of
  /// its domain (negative noise, non-positive range, bits outside 0..32 or bits without range).
  void validate(const std::string& what) const;
};

/// Errors of one triaxial channel, drawn at construction and evolved one sample at a time.
class InertialChannel {
 public:
  /// Channel with `config` sampled at `sample_rate_hz` (Hz), drawing from the stream `seed`;
  /// throws std::invalid_argument if the config is invalid or the rate is not positive.
  InertialChannel(const InertialChannelConfig& config, double sample_rate_hz, std::uint64_t seed);

  /// Measured value of the true value `truth` (u, sensor frame): advances the bias random walk
  /// and draws white noise once, then applies scale, bias, noise, saturation and quantization.
  Eigen::Vector3d sample(const Eigen::Vector3d& truth) noexcept;

  /// Current total bias, turn-on + constant + random walk (u, sensor frame).
  Eigen::Vector3d bias() const noexcept { return fixed_bias_ + walk_bias_; }
  /// Scale-factor error of each axis drawn for this run (relative).
  const Eigen::Vector3d& scaleFactorError() const noexcept { return scale_error_; }
  /// Output resolution (u); 0 when the output is not quantized.
  double lsb() const noexcept { return lsb_; }

 private:
  InertialChannelConfig config_;
  Rng rng_;
  double white_sigma_;  // per-sample white noise σ = N·√fs (u)
  double walk_sigma_;   // per-sample bias increment σ = K/√fs (u)
  double lsb_;          // quantization step (u), 0 = none
  Eigen::Vector3d fixed_bias_;
  Eigen::Vector3d walk_bias_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d scale_error_;
};

/// Clamps `value` to ±range and rounds it to the nearest multiple of `lsb` (lsb 0: no rounding);
/// NaN stays NaN.
double saturateAndQuantize(double value, double range, double lsb) noexcept;

}  // namespace ow::sim

// Joint encoders: absolute angle quantized to the encoder's resolution, optional additive noise,
// and joint velocity by finite differences of successive readings, as real drives deliver it.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "ow/sim/sensors/rng.hpp"
#include "ow/sim/sensors/sampling.hpp"

namespace ow::sim {

/// Parameters of one joint encoder (all joints of a JointEncoders array share them).
struct EncoderConfig {
  /// the real sensor (and robot) this configuration models, printed in reports
  std::string name = "unnamed encoder";
  /// resolution in bits per revolution, LSB = 2π / 2^bits (rad); 0 = no quantization
  int bits_per_revolution = 0;
  /// additive white noise on the angle before quantization, per sample (rad)
  double noise_sigma = 0.0;
  /// cut-off of an optional first-order low-pass on the finite-difference velocity (Hz); 0 = off
  double velocity_filter_cutoff_hz = 0.0;
  /// output rate (Hz), the rate of the finite differences; must not exceed the physics rate
  double output_rate_hz = 1000.0;
  /// delay between the true angles and their delivery (physics steps)
  int latency_steps = 0;

  /// Throws std::invalid_argument naming this encoder and the field if a value is out of domain.
  void validate() const;
  /// Quantization step 2π / 2^bits (rad); 0 when bits_per_revolution is 0.
  double lsb() const noexcept;
};

/// One encoder: quantizer, noise stream and finite-difference velocity state.
class EncoderModel {
 public:
  /// Encoder with `config` producing samples every `sample_period` (s) from the stream `seed`.
  EncoderModel(const EncoderConfig& config, double sample_period, std::uint64_t seed);

  /// Measured angle of the true joint angle `q_true` (rad): noise, then rounding to the nearest
  /// code, so |error| ≤ ½ LSB without noise; updates the velocity; allocates nothing.
  double sample(double q_true) noexcept;

  /// Latest measured angle (rad).
  double position() const noexcept { return q_; }
  /// Latest velocity (rad/s): (q_k − q_{k−1}) / T, optionally low-pass filtered; 0 at the first
  /// sample.
  double velocity() const noexcept { return dq_; }

 private:
  Rng rng_;
  double lsb_;
  double inv_lsb_;  // 1/LSB (0 without quantization)
  double noise_sigma_;
  double rate_;   // 1/T
  double alpha_;  // low-pass factor 1 − exp(−2π fc T); 1 = unfiltered
  double q_ = 0.0;
  double dq_ = 0.0;
  bool has_previous_ = false;
};

/// Measured joint state of all encoders; held between samples.
struct EncoderReading {
  /// time the reading is delivered (s)
  double stamp = 0.0;
  /// physics time of the true angles it was computed from, stamp − latency (s)
  double sample_time = 0.0;
  /// number of samples produced so far (the first sample is 1)
  std::uint64_t sequence = 0;
  /// true on the physics step that produced this sample, false while it is held
  bool fresh = false;
  /// measured joint angles (rad)
  Eigen::VectorXd q;
  /// joint velocities by finite differences of the measured angles (rad/s)
  Eigen::VectorXd dq;
};

/// Encoders of `n` joints stepped once per physics step; all storage sized in the constructor.
class JointEncoders {
 public:
  /// `n_joints` encoders with `config`, stepped every `physics_dt` (s); joint j draws from
  /// streamSeed(seed, "encoder", j), so adding joints does not change the others' noise.
  /// Throws std::invalid_argument for an invalid config, n_joints < 0 or a rate above physics.
  JointEncoders(const EncoderConfig& config, int n_joints, double physics_dt, std::uint64_t seed);

  /// Advances one physics step at time `t` (s) with the true joint angles `q_true` (rad, size
  /// n_joints, checked by assertion only); returns the current reading. Allocates nothing.
  const EncoderReading& step(double t, const Eigen::Ref<const Eigen::VectorXd>& q_true) noexcept;

  /// Latest reading.
  const EncoderReading& reading() const noexcept { return reading_; }
  /// Number of joints.
  int size() const noexcept { return static_cast<int>(encoders_.size()); }
  /// The configuration these encoders were built from.
  const EncoderConfig& config() const noexcept { return config_; }

 private:
  struct Stamped {
    double time = 0.0;
    Eigen::VectorXd q;
  };

  EncoderConfig config_;
  SampleClock clock_;
  DelayLine<Stamped> delay_;
  std::vector<EncoderModel> encoders_;
  Stamped incoming_;
  EncoderReading reading_;
};

namespace encoder_presets {

/// iCub joint-side absolute magnetic encoders (AEA board, AMS AS5045, 12 bits per revolution),
/// quantization only, 1 kHz (the iCub EMS control loop); the project's default: the low end of
/// the 12–19 bit range of humanoid drives, so no figure rests on a flattering encoder.
EncoderConfig icubAea12bit();

/// A generic 19-bit absolute joint encoder, the upper end of humanoid drives.
EncoderConfig absolute19bit();

/// Ideal encoder: exact angles (velocity is still a finite difference at 1 kHz).
EncoderConfig ideal();

}  // namespace encoder_presets

}  // namespace ow::sim

#include "ow/sim/sensors/encoder_model.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace ow::sim {

namespace {

[[noreturn]] void fail(const std::string& what, const char* field, const char* rule, double got) {
  std::ostringstream msg;
  msg << what << ": " << field << " must be " << rule << " (got " << got << ")";
  throw std::invalid_argument(msg.str());
}

}  // namespace

void EncoderConfig::validate() const {
  const std::string what = "EncoderConfig '" + name + "'";
  if (bits_per_revolution < 0 || bits_per_revolution > 32)
    fail(what, "bits_per_revolution", "in 0..32", bits_per_revolution);
  if (!(noise_sigma >= 0.0) || std::isinf(noise_sigma))
    fail(what, "noise_sigma", "finite and >= 0", noise_sigma);
  if (!(velocity_filter_cutoff_hz >= 0.0) || std::isinf(velocity_filter_cutoff_hz))
    fail(what, "velocity_filter_cutoff_hz", "finite and >= 0", velocity_filter_cutoff_hz);
  if (!(output_rate_hz > 0.0) || std::isinf(output_rate_hz))
    fail(what, "output_rate_hz", "finite and > 0", output_rate_hz);
  if (latency_steps < 0) fail(what, "latency_steps", ">= 0", latency_steps);
}

double EncoderConfig::lsb() const noexcept {
  return bits_per_revolution > 0 ? 2.0 * std::numbers::pi / std::ldexp(1.0, bits_per_revolution)
                                 : 0.0;
}

EncoderModel::EncoderModel(const EncoderConfig& config, double sample_period, std::uint64_t seed)
    : rng_(seed),
      lsb_(config.lsb()),
      inv_lsb_(lsb_ > 0.0 ? 1.0 / lsb_ : 0.0),
      noise_sigma_(config.noise_sigma),
      rate_(1.0 / sample_period),
      alpha_(config.velocity_filter_cutoff_hz > 0.0
                 ? 1.0 - std::exp(-2.0 * std::numbers::pi * config.velocity_filter_cutoff_hz *
                                  sample_period)
                 : 1.0) {
  config.validate();
}

double EncoderModel::sample(double q_true) noexcept {
  // noise, then the code nearest to the noisy angle (no draw without noise: the 12-bit preset
  // is quantization only, and 0·N(0, 1) would add nothing but the cost of the draw)
  double q = q_true;
  if (noise_sigma_ != 0.0) q += noise_sigma_ * rng_.gaussian();
  if (lsb_ > 0.0) q = lsb_ * std::nearbyint(q * inv_lsb_);
  // velocity as the drive computes it: backward difference of readings, optional low-pass
  if (has_previous_) {
    const double raw = (q - q_) * rate_;
    dq_ += alpha_ * (raw - dq_);
  }
  has_previous_ = true;
  q_ = q;
  return q_;
}

namespace {

double checkedPeriod(const EncoderConfig& config, int n_joints, double physics_dt) {
  config.validate();
  const std::string what = "JointEncoders '" + config.name + "'";
  if (n_joints < 0) fail(what, "n_joints", ">= 0", n_joints);
  if (!(physics_dt > 0.0) || std::isinf(physics_dt))
    fail(what, "physics_dt", "finite and > 0", physics_dt);
  // 1e-9 relative slack for rounding of e.g. 1000 Hz · 0.001 s
  if (config.output_rate_hz * physics_dt > 1.0 + 1e-9)
    fail(what, "output_rate_hz", "<= the physics rate", config.output_rate_hz);
  return 1.0 / config.output_rate_hz;
}

}  // namespace

JointEncoders::JointEncoders(const EncoderConfig& config, int n_joints, double physics_dt,
                             std::uint64_t seed)
    : config_(config),
      clock_(config.output_rate_hz, physics_dt),
      delay_(static_cast<std::size_t>(std::max(config.latency_steps, 0)),
             Stamped{0.0, Eigen::VectorXd::Zero(std::max(n_joints, 0))}),
      incoming_{0.0, Eigen::VectorXd::Zero(std::max(n_joints, 0))} {
  const double period = checkedPeriod(config, n_joints, physics_dt);
  encoders_.reserve(static_cast<std::size_t>(n_joints));
  for (int j = 0; j < n_joints; ++j)
    encoders_.emplace_back(config, period, streamSeed(seed, "encoder", static_cast<unsigned>(j)));
  reading_.q = Eigen::VectorXd::Zero(n_joints);
  reading_.dq = Eigen::VectorXd::Zero(n_joints);
}

const EncoderReading& JointEncoders::step(
    double t, const Eigen::Ref<const Eigen::VectorXd>& q_true) noexcept {
  assert(q_true.size() == size());
  // latency: copy the truth into preallocated storage, get the one latency_steps old
  incoming_.time = t;
  incoming_.q = q_true;
  const Stamped& seen = delay_.push(incoming_);
  reading_.fresh = clock_.tick();
  if (!reading_.fresh) return reading_;
  reading_.stamp = t;
  reading_.sample_time = seen.time;
  ++reading_.sequence;
  for (int j = 0; j < size(); ++j) {
    auto& encoder = encoders_[static_cast<std::size_t>(j)];
    reading_.q[j] = encoder.sample(seen.q[j]);
    reading_.dq[j] = encoder.velocity();
  }
  return reading_;
}

namespace encoder_presets {

EncoderConfig icubAea12bit() {
  EncoderConfig c;
  c.name = "iCub joint absolute magnetic encoder (AEA, AMS AS5045, 12 bit/rev)";
  c.bits_per_revolution = 12;
  c.noise_sigma = 0.0;  // assumed: quantization dominates; transition noise not modelled
  c.velocity_filter_cutoff_hz = 0.0;
  c.output_rate_hz = 1000.0;
  c.latency_steps = 0;
  return c;
}

EncoderConfig absolute19bit() {
  EncoderConfig c;
  c.name = "generic 19-bit absolute joint encoder";
  c.bits_per_revolution = 19;
  c.output_rate_hz = 1000.0;
  return c;
}

EncoderConfig ideal() {
  EncoderConfig c;
  c.name = "ideal encoder (exact angles)";
  c.bits_per_revolution = 0;
  c.output_rate_hz = 1000.0;
  return c;
}

}  // namespace encoder_presets

}  // namespace ow::sim

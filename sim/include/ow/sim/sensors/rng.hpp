// Deterministic random numbers for the sensor models: xoshiro256** seeded by splitmix64, with
// an own Gaussian (a ziggurat), so a seed gives the same noise whatever the standard library.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <string_view>

namespace ow::sim {

namespace rng_detail {

/// The ziggurat of the standard normal density's right half, f(x) = exp(−x²/2) unnormalized
/// (Marsaglia & Tsang 2000, "The ziggurat method for generating random variables", with the
/// 128-layer constants of their paper; drawn as in Doornik 2005, layer index and uniform from
/// independent bits). Layer i ≥ 1 is the rectangle [0, x[i]] × [f(x[i]), f(x[i+1])]; layer 0 is
/// [0, x[0]] × [0, f(R)] plus the tail beyond R = x[1], of the same area V.
struct Ziggurat {
  static constexpr int kLayers = 128;
  static constexpr double kR = 3.442619855899;       // where the tail starts
  static constexpr double kV = 9.91256303526217e-3;  // area of each layer
  std::array<double, kLayers + 1> x{};
  std::array<double, kLayers> ratio{};  // x[i+1] / x[i]: |u| below it is inside f for sure

  Ziggurat() noexcept {
    double f = std::exp(-0.5 * kR * kR);
    x[0] = kV / f;
    x[1] = kR;
    for (int i = 2; i < kLayers; ++i) {
      x[i] = std::sqrt(-2.0 * std::log(kV / x[i - 1] + f));
      f = std::exp(-0.5 * x[i] * x[i]);
    }
    x[kLayers] = 0.0;
    for (int i = 0; i < kLayers; ++i) ratio[i] = x[i + 1] / x[i];
  }
};

/// the one table, built on first use
inline const Ziggurat& ziggurat() noexcept {
  static const Ziggurat table;
  return table;
}

}  // namespace rng_detail

/// One step of splitmix64 on `state` (advances it); returns the next 64-bit output.
constexpr std::uint64_t splitmix64(std::uint64_t& state) noexcept {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// 64-bit FNV-1a hash of a sensor id string (stable across platforms and compilers).
constexpr std::uint64_t fnv1a64(std::string_view text) noexcept {
  std::uint64_t h = 0xCBF29CE484222325ull;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001B3ull;
  }
  return h;
}

/// Seed of the noise stream of one sensor, derived from the scenario seed and the sensor's id
/// (and an index, e.g. a joint or axis number), so adding a sensor leaves the others' noise alone.
constexpr std::uint64_t streamSeed(std::uint64_t scenario_seed, std::string_view sensor_id,
                                   std::uint64_t index = 0) noexcept {
  std::uint64_t s = scenario_seed;
  std::uint64_t mixed = splitmix64(s) ^ fnv1a64(sensor_id);
  mixed = splitmix64(mixed) ^ (index * 0xD6E8FEB86659FD93ull);
  return splitmix64(mixed);
}

/// xoshiro256** generator (Blackman & Vigna 2018) with uniform and standard-normal draws.
/// Value type, no allocation; copying it forks the stream.
class Rng {
 public:
  /// Generator whose 256-bit state is filled from `seed` by splitmix64 (never all zero).
  explicit constexpr Rng(std::uint64_t seed = 0) noexcept {
    for (auto& word : s_) word = splitmix64(seed);
  }

  /// Next 64 random bits.
  constexpr std::uint64_t next() noexcept {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  /// Uniform double in [0, 1) with 53 random bits.
  constexpr double uniform() noexcept { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  /// Standard normal draw N(0, 1) by the ziggurat: one 64-bit draw, a table lookup and a compare
  /// for 97 % of the tries (the rectangles' share); the layers' edges (wedges) and the tail take
  /// exponentials.
  double gaussian() noexcept {
    const rng_detail::Ziggurat& z = rng_detail::ziggurat();
    for (;;) {
      const std::uint64_t bits = next();
      const int i = static_cast<int>(bits & (rng_detail::Ziggurat::kLayers - 1));  // low 7 bits
      const double u = static_cast<double>(bits >> 11) * 0x1.0p-52 - 1.0;  // [−1, 1), 53 bits
      if (std::abs(u) < z.ratio[i]) return u * z.x[i];
      if (i == 0) return tail(u < 0.0);
      // a wedge: accept if a uniform height in [f(x[i]), f(x[i+1])] lies below f(x)
      const double x = u * z.x[i];
      const double f0 = std::exp(-0.5 * (z.x[i] * z.x[i] - x * x));          // f(x[i]) / f(x)
      const double f1 = std::exp(-0.5 * (z.x[i + 1] * z.x[i + 1] - x * x));  // f(x[i+1]) / f(x)
      if (f1 + (f0 - f1) * uniform() < 1.0) return x;
    }
  }

 private:
  // a draw beyond R from the normal tail (Marsaglia 1964): x = −ln(U₁)/R, kept if
  // −2 ln(U₂) > x², gives R + x
  double tail(bool negative) noexcept {
    constexpr double R = rng_detail::Ziggurat::kR;
    double x = 0.0;
    double y = 0.0;
    do {
      x = -std::log(openUniform()) / R;
      y = -std::log(openUniform());
    } while (2.0 * y <= x * x);
    return negative ? -(R + x) : R + x;
  }
  // uniform in (0, 1), never 0 (for the logarithms)
  double openUniform() noexcept { return (static_cast<double>(next() >> 11) + 0.5) * 0x1.0p-53; }

  static constexpr std::uint64_t rotl(std::uint64_t x, int k) noexcept {
    return (x << k) | (x >> (64 - k));
  }

  std::uint64_t s_[4] = {};
};

}  // namespace ow::sim

// The project's own random numbers: moments of the draws, determinism, stream separation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "ow/sim/sensors/rng.hpp"

namespace ow::sim {
namespace {

TEST(Rng, UniformAndGaussianMoments) {
  Rng rng(42);
  constexpr int n = 400000;
  double su = 0.0;
  double sg = 0.0;
  double sg2 = 0.0;
  double sg4 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    su += u;
    const double g = rng.gaussian();
    sg += g;
    sg2 += g * g;
    sg4 += g * g * g * g;
  }
  // tolerances ≈ 5 standard errors for n = 4e5: mean(u) 0.5 ± 4.6e-4, mean(g) 0 ± 1.6e-3,
  // var(g) 1 ± 2.2e-3 (sd √2/√n), E[g⁴] 3 ± 1.0e-2 (sd √96/√n)
  EXPECT_NEAR(su / n, 0.5, 2.3e-3);
  EXPECT_NEAR(sg / n, 0.0, 8e-3);
  EXPECT_NEAR(sg2 / n, 1.0, 1.1e-2);
  EXPECT_NEAR(sg4 / n, 3.0, 5e-2);
}

// The ziggurat's table closes: the recursion from (R, V) ends with a top layer [0, x127] ×
// [f(x127), 1] of area V, to the precision of the published 13-digit constants (measured 1.2e-9
// relative; 1e-8), and the edges fall
TEST(Rng, ZigguratLayersHaveEqualAreaAndDescendToZero) {
  const rng_detail::Ziggurat& z = rng_detail::ziggurat();
  constexpr int n = rng_detail::Ziggurat::kLayers;
  for (int i = 1; i < n; ++i) ASSERT_LT(z.x[i + 1], z.x[i]) << i;
  EXPECT_EQ(z.x[n], 0.0);
  const double top = z.x[n - 1] * (1.0 - std::exp(-0.5 * z.x[n - 1] * z.x[n - 1]));
  EXPECT_NEAR(top, rng_detail::Ziggurat::kV, 1e-8 * rng_detail::Ziggurat::kV);
  // a middle layer: width x[i] times the density's rise over it
  const int i = 40;
  const double layer =
      z.x[i] * (std::exp(-0.5 * z.x[i + 1] * z.x[i + 1]) - std::exp(-0.5 * z.x[i] * z.x[i]));
  EXPECT_NEAR(layer, rng_detail::Ziggurat::kV, 1e-12);
}

// The Gaussian's shape, not only its moments: Kolmogorov–Smirnov distance to Φ over 1e6 draws,
// and the frequency of the tail the ziggurat draws separately (|g| > R = 3.4426: p = 5.76e-4)
TEST(Rng, GaussianMatchesTheNormalDistribution) {
  Rng rng(2024);
  constexpr int n = 1000000;
  std::vector<double> g(n);
  int tail = 0;
  for (double& v : g) {
    v = rng.gaussian();
    tail += std::abs(v) > rng_detail::Ziggurat::kR ? 1 : 0;
  }
  std::sort(g.begin(), g.end());
  double ks = 0.0;
  for (int i = 0; i < n; ++i) {
    const double cdf = 0.5 * std::erfc(-g[static_cast<std::size_t>(i)] / std::sqrt(2.0));
    ks = std::max({ks, std::abs(cdf - static_cast<double>(i) / n),
                   std::abs(cdf - static_cast<double>(i + 1) / n)});
  }
  // 0.1 % critical value of the KS statistic: 1.95/√n; a wrong wedge or tail shows at 1e-2
  EXPECT_LT(ks, 1.95 / std::sqrt(static_cast<double>(n)));
  // binomial: 576 expected, sd 24; 5 sd
  const double p_tail = std::erfc(rng_detail::Ziggurat::kR / std::sqrt(2.0));
  EXPECT_NEAR(tail, p_tail * n, 5.0 * std::sqrt(p_tail * n));
  // the extremes the tail reaches are normal ones: beyond 4.5 σ (p = 6.8e-6) a handful
  EXPECT_LT(g.front(), -4.0);
  EXPECT_GT(g.back(), 4.0);
}

TEST(Rng, SameSeedSameStreamDifferentSeedDifferentStream) {
  Rng a(7);
  Rng b(7);
  Rng c(8);
  int differ = 0;
  for (int i = 0; i < 1000; ++i) {
    const std::uint64_t va = a.next();
    ASSERT_EQ(va, b.next());
    differ += va != c.next() ? 1 : 0;
  }
  EXPECT_EQ(differ, 1000);
}

TEST(Rng, StreamSeedsDependOnScenarioIdAndIndex) {
  EXPECT_EQ(streamSeed(1, "imu/pelvis"), streamSeed(1, "imu/pelvis"));
  EXPECT_NE(streamSeed(1, "imu/pelvis"), streamSeed(2, "imu/pelvis"));
  EXPECT_NE(streamSeed(1, "imu/pelvis"), streamSeed(1, "imu/torso"));
  EXPECT_NE(streamSeed(1, "encoder", 0), streamSeed(1, "encoder", 1));
  // FNV-1a reference value of "a" (published test vector)
  EXPECT_EQ(fnv1a64("a"), 0xAF63DC4C8601EC8Cull);
}

}  // namespace
}  // namespace ow::sim

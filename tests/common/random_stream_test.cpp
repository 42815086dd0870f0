#include "common/random_stream.h"

#include <cmath>

#include <gtest/gtest.h>

namespace navbench {
namespace {

TEST(RandomStream, SameSeedAndNameGiveSameDraws) {
  RandomStream a(42, "accel.white_noise"), b(42, "accel.white_noise"), c(42, "gyro.white_noise");
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const double x = a.normal();
    EXPECT_EQ(x, b.normal());
    differs |= x != c.normal();
  }
  EXPECT_TRUE(differs);
}

TEST(RandomStream, NormalHasUnitVarianceOverSeveralSeeds) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    RandomStream rng(seed, "stats");
    const int n = 200000;
    double sum = 0, sum_sq = 0;
    for (int i = 0; i < n; ++i) {
      const double x = rng.normal();
      sum += x;
      sum_sq += x * x;
    }
    const double mean = sum / n, var = sum_sq / n - mean * mean;
    EXPECT_NEAR(mean, 0.0, 5.0 / std::sqrt(n));          // 5 sigma
    EXPECT_NEAR(var, 1.0, 5.0 * std::sqrt(2.0 / n));      // 5 sigma
  }
}

TEST(RandomStream, UniformStaysInItsInterval) {
  RandomStream rng(3, "u");
  for (int i = 0; i < 10000; ++i) {
    const double u = rng.uniform(2.0, 3.0);
    EXPECT_GE(u, 2.0);
    EXPECT_LT(u, 3.0);
  }
}

}  // namespace
}  // namespace navbench

// The rest detector against signals whose answer is known by construction: a board at rest
// (white noise about gravity), and the same board rolling at constant speed with a vibration
// only a little stronger than its noise, as a trolley on a smooth floor.
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "common/frames.h"
#include "estimator/ins/motion_detectors.h"

namespace navbench::estimator::ins {
namespace {

constexpr double kDt_s = 0.01;
constexpr double kG = 9.81;

// n samples of gravity plus white noise of sigma per axis (m/s^2), then n more with a
// vertical vibration of the given RMS (m/s^2) at 13 Hz added.
std::vector<Vec3> rest_then_rolling(std::size_t n, double sigma_mps2, double vibration_rms_mps2, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma_mps2);
  std::vector<Vec3> f(2 * n);
  for (std::size_t k = 0; k < f.size(); ++k) {
    f[k] = Vec3(noise(rng), noise(rng), kG + noise(rng));
    if (k >= n) f[k].z() += std::sqrt(2.0) * vibration_rms_mps2 * std::sin(2.0 * std::numbers::pi * 13.0 * static_cast<double>(k) * kDt_s);
  }
  return f;
}

double fraction_still(const std::vector<bool>& still, std::size_t from, std::size_t to) {
  std::size_t count = 0;
  for (std::size_t k = from; k < to; ++k) count += still[k];
  return static_cast<double>(count) / static_cast<double>(to - from);
}

// The seed's board reads 0.08 m/s^2 of spread at rest; rolling quietly it reads 0.11, under
// the fixed limit of 0.15: only the limit relative to the rest tells the two apart.
TEST(StillDetector, QuietRollingIsNotTakenForRest) {
  const std::size_t n = 1000;
  const double sigma = 0.047;  // per axis: a spread of 0.081
  const auto f = rest_then_rolling(n, sigma, 0.075, 7);
  const std::vector<Vec3> w(f.size(), Vec3::Zero());
  const double rest_spread = sigma * std::sqrt(3.0);  // as the static start measures it (EskfStart.RestSpreadIsTheSampleStandardDeviationOfTheVector)

  StillDetectorOptions options;
  const auto still = detect_still(f, w, kDt_s, kG, rest_spread, options);
  EXPECT_GT(fraction_still(still, 100, n - 100), 0.95);
  EXPECT_LT(fraction_still(still, n + 100, 2 * n), 0.02);

  // without it (the fixed limit alone, as for a walker) the rolling board looks at rest
  options.spread_over_rest = 0.0;
  const auto fixed_only = detect_still(f, w, kDt_s, kG, rest_spread, options);
  EXPECT_GT(fraction_still(fixed_only, n + 100, 2 * n), 0.9);
}

// What is left of rolling read as rest comes in moments, a rest lasts: held for 0.6 s, none of
// the rolling is rest and the rest stays rest from 0.6 s after it began.
TEST(StillDetector, QuietRollingsMomentsOfRestAreNotHeld) {
  const std::size_t n = 1000;
  const double sigma = 0.047;
  const auto f = rest_then_rolling(n, sigma, 0.075, 11);
  const std::vector<Vec3> w(f.size(), Vec3::Zero());
  const auto still = detect_still(f, w, kDt_s, kG, sigma * std::sqrt(3.0), StillDetectorOptions{});
  const auto held = held_at_least(still, static_cast<std::size_t>(0.6 / kDt_s));
  EXPECT_EQ(fraction_still(held, n + 100, 2 * n), 0.0);
  EXPECT_GT(fraction_still(held, 100, n - 100), 0.9);
}

TEST(StillDetector, HeldAtLeastKeepsOnlyTheRunsThatLast) {
  const std::vector<bool> still{true, true, false, true, true, true, false, true, true, true, true};
  const std::vector<bool> held{false, false, false, false, false, true, false, false, false, true, true};
  EXPECT_EQ(held_at_least(still, 3), held);
  EXPECT_EQ(held_at_least(still, 1), still);
  EXPECT_EQ(held_at_least(still, 0), still);  // no hold at all
}

TEST(StillDetector, TurningOnTheSpotIsNotRest) {
  const std::size_t n = 400;
  std::vector<Vec3> f(n, Vec3(0.0, 0.0, kG)), w(n, Vec3::Zero());
  for (std::size_t k = n / 2; k < n; ++k) w[k].z() = 2.0 * kRadPerDeg;  // 2 deg/s, over the 1 deg/s limit
  const auto turning = detect_still(f, w, kDt_s, kG, 0.05, {});
  EXPECT_EQ(fraction_still(turning, 0, n / 2 - 50), 1.0);
  EXPECT_EQ(fraction_still(turning, n / 2 + 50, n), 0.0);
}

}  // namespace
}  // namespace navbench::estimator::ins

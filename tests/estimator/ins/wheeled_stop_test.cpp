// A wheeled carrier's stop is credible where the filter knows it is slow or the force braked
// it (estimator/ins/wheeled_stop.h): the cases a cart and a car meet, each worked by hand,
// and the history the test reads the braking from.
#include <gtest/gtest.h>

#include "estimator/ins/wheeled_stop.h"

namespace navbench::estimator::ins {
namespace {

constexpr double kSlow = 0.3, kBraking = 0.2;

TEST(WheeledStop, BrakingFromRollingIsAStopWhateverTheFiltersSpeedDriftedTo) {
  // rolling at 0.8 m/s, braked to rest: the filter's speed fell with the force
  EXPECT_TRUE(wheeled_stop_credible(0.8, 0.02, 0.05, -0.78, kSlow, kBraking));
  // its speed had drifted to -0.1 while the cart rolled at 0.8: the braking takes it to -0.9,
  // still a braking of 0.8 m/s
  EXPECT_TRUE(wheeled_stop_credible(-0.1, -0.9, 0.3, -0.8, kSlow, kBraking));
  // a car reversing at 2 m/s brakes by speeding up along its forward axis
  EXPECT_TRUE(wheeled_stop_credible(-2.0, -0.1, 0.1, 1.9, kSlow, kBraking));
}

TEST(WheeledStop, RollingOnOrPullingAwayIsNot) {
  // a smooth ride at a steady 0.7 m/s: the speed drifts by 0.05 m/s in the lookback
  EXPECT_FALSE(wheeled_stop_credible(0.72, 0.70, 0.05, -0.05, kSlow, kBraking));
  // its drift has taken the filter's speed to 0.15 m/s, but the filter's own sigma says it
  // does not know that it is slow
  EXPECT_FALSE(wheeled_stop_credible(0.27, 0.15, 0.17, -0.12, kSlow, kBraking));
  // pulling away from rest: the force sped the cart up by 0.7 m/s
  EXPECT_FALSE(wheeled_stop_credible(0.0, 0.7, 0.02, 0.7, kSlow, kBraking));
}

TEST(WheeledStop, AFilterThatKnowsItIsSlowTakesTheStop) {
  // creeping at 0.1 m/s within 0.05: 0.1 + 2 x 0.05 under 0.3
  EXPECT_TRUE(wheeled_stop_credible(0.12, 0.1, 0.05, -0.02, kSlow, kBraking));
  EXPECT_FALSE(wheeled_stop_credible(0.12, 0.1, 0.1, -0.02, kSlow, kBraking));  // 0.3: not under
}

TEST(WheeledStop, TheHistoryGivesTheEpochALookbackAgo) {
  TrackMotionHistory h;
  EXPECT_EQ(h.before(100, 10).speed_mps, 0.0);  // none held
  EXPECT_EQ(h.integrated_mps(), 0.0);
  for (std::size_t k = 0; k <= 100; k += 5) h.push({k, 0.01 * static_cast<double>(k), 0.1 * static_cast<double>(k)}, 20);
  // 20 samples before 100: the epoch at 80
  EXPECT_EQ(h.before(100, 20).sample, 80u);
  EXPECT_DOUBLE_EQ(h.before(100, 20).speed_mps, 0.8);
  EXPECT_DOUBLE_EQ(h.integrated_mps(), 10.0);
  // between epochs: the newest at or before 100 - 22 = 78 is 75
  EXPECT_EQ(h.before(100, 22).sample, 80u);  // 75 was dropped: 80 is old enough for a lookback of 20
  // asked further back than it keeps: the oldest held
  EXPECT_EQ(h.before(100, 50).sample, 80u);
  // early in the recording, before a lookback has passed: the first epoch
  TrackMotionHistory young;
  young.push({0, 0.0, 0.0}, 20);
  young.push({5, 0.3, 1.0}, 20);
  EXPECT_EQ(young.before(5, 20).sample, 0u);
}

}  // namespace
}  // namespace navbench::estimator::ins

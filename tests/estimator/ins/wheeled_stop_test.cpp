// A wheeled carrier's stop is credible where the filter knows it is slow or the force braked
// it against the carrier's direction of travel (estimator/ins/wheeled_stop.h): the cases a
// cart and a car meet, each worked by hand, the direction a departure sets, and the history
// the test reads the braking from.
#include <gtest/gtest.h>

#include "estimator/ins/wheeled_stop.h"

namespace navbench::estimator::ins {
namespace {

constexpr double kSlow = 0.3, kBraking = 0.2, kFraction = 0.5, kForward = 1.0, kReverse = -1.0;

bool credible(TrackSpeed before, TrackSpeed now, double braked_mps, double direction = kForward) {
  return wheeled_stop_credible(before, now, braked_mps, direction, kSlow, kBraking, kFraction);
}

TEST(WheeledStop, BrakingIsAStopWhateverTheFiltersSpeedDriftedTo) {
  // rolling at 0.8 m/s, braked to rest: the filter's speed fell with the force
  EXPECT_TRUE(credible({0.8, 0.05}, {0.02, 0.2}, -0.78));
  // its speed had drifted to -0.5 m/s (sure of it: 0.1 sigma) while the cart rolled forward
  // at 0.8: the braking takes the filter to -1.3, and is still a forward carrier's braking
  EXPECT_TRUE(credible({-0.5, 0.1}, {-1.3, 0.3}, -0.8));
  // a car reversing at 2 m/s brakes by speeding up along its forward axis
  EXPECT_TRUE(credible({-2.0, 0.1}, {-0.4, 0.2}, 1.6, kReverse));
}

TEST(WheeledStop, RollingOnOrPullingAwayIsNot) {
  // a smooth ride at a steady 0.7 m/s: the speed drifts by 0.05 m/s in the lookback
  EXPECT_FALSE(credible({0.72, 0.05}, {0.70, 0.05}, -0.05));
  // its drift has taken the filter's speed from 0.57 to 0.19 m/s in the lookback, a fall of
  // 0.2 m/s but not of half of 0.57; and the filter's own sigma says it does not know that it
  // is slow
  EXPECT_FALSE(credible({0.57, 0.29}, {0.19, 0.38}, -0.20));
  // pulling away from rest, forward or in reverse: nothing braked, the carrier stood before
  EXPECT_FALSE(credible({0.0, 0.01}, {0.7, 0.08}, 0.7));
  EXPECT_FALSE(credible({0.0, 0.01}, {-0.6, 0.06}, -0.6, kReverse));
  // speeding up in reverse is not a forward carrier's braking once the departure said reverse
  EXPECT_FALSE(credible({-0.3, 0.05}, {-0.6, 0.06}, -0.3, kReverse));
  EXPECT_TRUE(credible({-0.3, 0.05}, {-0.6, 0.06}, -0.3, kForward));
}

TEST(WheeledStop, AFilterThatKnowsItIsSlowTakesTheStop) {
  // creeping at 0.1 m/s within 0.05: 0.1 + 2 x 0.05 under 0.3
  EXPECT_TRUE(credible({0.12, 0.05}, {0.1, 0.05}, -0.02));
  EXPECT_FALSE(credible({0.12, 0.05}, {0.1, 0.1}, -0.02));  // 0.3: not under
}

TEST(WheeledStop, TheDepartureSetsTheDirectionUntilTheNextStop) {
  TravelDirection d;
  EXPECT_EQ(d.direction(), kForward);
  const std::size_t within = 10;
  d.update(0, true, 0.0, kBraking, within);
  d.update(3, false, -0.1, kBraking, within);
  EXPECT_EQ(d.direction(), kForward);  // not yet a braking's worth
  d.update(5, false, -0.3, kBraking, within);
  EXPECT_EQ(d.direction(), kReverse);  // pulled away backwards
  // rolling on, the force's drift cannot turn it round: only a stop can
  d.update(40, false, 0.9, kBraking, within);
  EXPECT_EQ(d.direction(), kReverse);
  // a stop, then a departure too slow to tell (a drift reaching 0.2 m/s only after `within`):
  // the direction stays the one before
  d.update(50, true, 0.9, kBraking, within);
  d.update(55, false, 0.95, kBraking, within);
  d.update(70, false, 1.2, kBraking, within);
  EXPECT_EQ(d.direction(), kReverse);
  d.update(80, true, 1.2, kBraking, within);
  d.update(82, false, 1.5, kBraking, within);
  EXPECT_EQ(d.direction(), kForward);
}

TEST(WheeledStop, TheHistoryGivesTheEpochALookbackAgo) {
  TrackMotionHistory h;
  EXPECT_EQ(h.before(100, 10).speed.mps, 0.0);  // none held
  EXPECT_EQ(h.integrated_mps(), 0.0);
  for (std::size_t k = 0; k <= 100; k += 5) h.push({k, {0.01 * static_cast<double>(k), 0.05}, 0.1 * static_cast<double>(k)}, 20);
  // 20 samples before 100: the epoch at 80
  EXPECT_EQ(h.before(100, 20).sample, 80u);
  EXPECT_DOUBLE_EQ(h.before(100, 20).speed.mps, 0.8);
  EXPECT_DOUBLE_EQ(h.before(100, 20).speed.sigma_mps, 0.05);
  EXPECT_DOUBLE_EQ(h.integrated_mps(), 10.0);
  // further back than it keeps (75 was dropped once 80 was old enough): the oldest held
  EXPECT_EQ(h.before(100, 22).sample, 80u);
  EXPECT_EQ(h.before(100, 50).sample, 80u);
  // early in the recording, before a lookback has passed: the first epoch
  TrackMotionHistory young;
  young.push({0, {0.0, 0.01}, 0.0}, 20);
  young.push({5, {0.3, 0.02}, 1.0}, 20);
  EXPECT_EQ(young.before(5, 20).sample, 0u);
}

}  // namespace
}  // namespace navbench::estimator::ins

#include "bench/metrics.h"

#include <cmath>

#include <gtest/gtest.h>

#include "bench/scoreboard.h"

namespace navbench::bench {
namespace {

Truth straight_truth() {
  Truth truth;
  for (int k = 0; k <= 100; ++k) {
    TruthSample s;
    s.t_ns = from_seconds(k * 0.1);
    s.p_n = {k * 0.1, 0, 0};  // 1 m/s east
    s.v_n = {1, 0, 0};
    truth.samples.push_back(s);
  }
  return truth;
}

// Hand-computed: errors 0, 3, 4 m at three times -> RMSE sqrt(25/3), max 4, final 4.
TEST(Metrics, HandComputedCase) {
  const Truth truth = straight_truth();
  Track track;
  track.samples = {{from_seconds(0.0), Vec3(0, 0, 0), {}},
                   {from_seconds(2.55), Vec3(2.55, 3, 0), {}},  // between truth samples: Hermite is exact here
                   {from_seconds(10.0), Vec3(10, 0, 4), {}}};
  const Metrics m = position_metrics(track, truth);
  ASSERT_EQ(m[0].first, "ate_rmse_m");
  EXPECT_NEAR(m[0].second, std::sqrt(25.0 / 3.0), 1e-12);
  EXPECT_NEAR(m[1].second, 4.0, 1e-12);
  EXPECT_NEAR(m[2].second, 4.0, 1e-12);
  EXPECT_EQ(m[3].first, "max_excursion_x_m");
  EXPECT_NEAR(m[3].second, 10.0, 1e-12);
  EXPECT_NEAR(m[4].second, 10.0, 1e-12);
}

TEST(Scoreboard, PercentilesAreNearestRank) {
  EXPECT_DOUBLE_EQ(percentile({3, 1, 2}, 50), 2);
  EXPECT_DOUBLE_EQ(percentile({4, 1, 2, 3}, 50), 2.5);
  EXPECT_DOUBLE_EQ(percentile({1, 2, 3, 4, 5, 6, 7, 8, 9, 10}, 90), 9);
}

}  // namespace
}  // namespace navbench::bench

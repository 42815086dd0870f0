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

// A track that is the truth rotated and shifted: unaligned error is large, aligned is zero.
TEST(Metrics, UmeyamaRemovesARigidTransform) {
  std::vector<Vec3> truth, est;
  const Mat3 R = Eigen::AngleAxisd(0.3, Vec3(0.2, -0.1, 1).normalized()).toRotationMatrix();
  const Vec3 t(5, -2, 1);
  for (int i = 0; i < 50; ++i) {
    truth.emplace_back(std::cos(0.1 * i) * 10, std::sin(0.13 * i) * 7, 0.01 * i);
    est.push_back(R.transpose() * (truth.back() - t));  // truth = R est + t
  }
  const RigidAlignment a = umeyama_alignment(est, truth);
  EXPECT_NEAR((a.R - R).norm(), 0.0, 1e-9);
  EXPECT_NEAR((a.t - t).norm(), 0.0, 1e-9);
}

// RPE over 5 m: a constant scale error of 10 % gives 0.5 m on every 5 m segment.
TEST(Metrics, RpeOfAScaleErrorIsTheScaleTimesDelta) {
  std::vector<Vec3> truth, est;
  for (int i = 0; i <= 200; ++i) {  // steps exact in binary, so 5 m is exactly 40 steps
    truth.emplace_back(0.125 * i, 0, 0);
    est.emplace_back(0.1375 * i, 0, 0);
  }
  EXPECT_NEAR(rpe_rmse_m(est, truth, 5.0), 0.5, 1e-9);
  EXPECT_TRUE(std::isnan(rpe_rmse_m(est, truth, 100.0)));
}

TEST(Scoreboard, PercentilesAreNearestRank) {
  EXPECT_DOUBLE_EQ(percentile({3, 1, 2}, 50), 2);
  EXPECT_DOUBLE_EQ(percentile({4, 1, 2, 3}, 50), 2.5);
  EXPECT_DOUBLE_EQ(percentile({1, 2, 3, 4, 5, 6, 7, 8, 9, 10}, 90), 9);
}

}  // namespace
}  // namespace navbench::bench

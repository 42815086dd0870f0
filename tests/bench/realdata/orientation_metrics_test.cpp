// BROAD's error metric in closed form: a pure heading error is all heading, a pure tilt all
// inclination; unscored samples and samples without truth are left out; a track that covers
// too little is refused.
#include <gtest/gtest.h>

#include "bench/realdata/orientation_metrics.h"
#include "common/error.h"
#include "common/frames.h"

namespace navbench::realdata {
namespace {

TEST(OrientationError, SplitsHeadingFromInclination) {
  const Quat q_true(Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()));
  const OrientationError h = orientation_error(Quat(Eigen::AngleAxisd(10 * kRadPerDeg, Vec3::UnitZ())) * q_true, q_true);
  EXPECT_NEAR(h.total_deg, 10.0, 1e-9);
  EXPECT_NEAR(h.heading_deg, 10.0, 1e-9);
  EXPECT_NEAR(h.inclination_deg, 0.0, 1e-6);
  const OrientationError t = orientation_error(Quat(Eigen::AngleAxisd(7 * kRadPerDeg, Vec3::UnitX())) * q_true, q_true);
  EXPECT_NEAR(t.total_deg, 7.0, 1e-9);
  EXPECT_NEAR(t.heading_deg, 0.0, 1e-9);
  EXPECT_NEAR(t.inclination_deg, 7.0, 1e-6);
  // the sign of a quaternion does not matter
  const OrientationError n = orientation_error(Quat(-h.total_deg, 0, 0, 0).normalized(), Quat::Identity());
  EXPECT_NEAR(n.total_deg, 0.0, 1e-9);
}

TEST(BroadScores, RmseOverScoredSamplesWithTruthOnly) {
  OrientationTruth truth;
  Track track;
  for (int k = 0; k < 100; ++k) {
    const TimeNs t = k * 10'000'000LL;
    OrientationTruthSample s{t, Quat::Identity(), std::nullopt, k >= 20};
    if (k == 50) s.q_nb.reset();  // markers hidden
    truth.samples.push_back(s);
    const double err_deg = k < 20 ? 90.0 : (k % 2 ? 3.0 : 4.0);  // unscored samples are way off
    track.samples.push_back({t, Vec3::Zero(), Quat(Eigen::AngleAxisd(err_deg * kRadPerDeg, Vec3::UnitZ()))});
  }
  const BroadScores s = broad_scores(track, truth);
  EXPECT_EQ(s.scored_samples, 79);
  EXPECT_NEAR(s.heading_rmse_deg, std::sqrt((40 * 9.0 + 39 * 16.0) / 79.0), 1e-6);  // k = 50 (even) dropped
  EXPECT_NEAR(s.inclination_rmse_deg, 0.0, 1e-5);  // acos near 1 loses digits
  track.samples.resize(50);
  EXPECT_THROW(broad_scores(track, truth), SolveError);  // 30 of 79 scored samples covered
}

}  // namespace
}  // namespace navbench::realdata

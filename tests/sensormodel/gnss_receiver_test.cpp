#include "sensormodel/gnss_receiver.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "common/frames.h"

namespace navbench::sensormodel {
namespace {

// The receiver's settings; the recording's length comes with the truth.
SensorSpec receiver_scenario() {
  SensorSpec s;
  s.gnss.enabled = true;
  s.gnss.rate_hz = 1;
  s.gnss.white_sigma_h_m = 0.5;
  s.gnss.correlated_sigma_h_m = 1.5;
  s.gnss.correlation_time_s = 20;
  s.gnss.outages = {{100, 130}};
  return s;
}

Truth resting(double duration_s) {
  Truth t;
  t.duration_s = duration_s;
  for (int k = 0; k <= static_cast<int>(duration_s * 10); ++k) {
    TruthSample s;
    s.t_ns = from_seconds(k * 0.1);
    t.samples.push_back(s);
  }
  return t;
}

// Latency: a receiver 0.4 s late on a board going east at 1.5 m/s reports positions 0.6 m
// behind, and the answer key says so.
TEST(GnssReceiver, LatencyPutsTheFixBehindTheBoard) {
  auto scenario = receiver_scenario();
  scenario.gnss.white_sigma_h_m = scenario.gnss.white_sigma_v_m = 0;
  scenario.gnss.correlated_sigma_h_m = scenario.gnss.correlated_sigma_v_m = 0;
  scenario.gnss.outages.clear();
  scenario.gnss.latency_s = 0.4;
  Truth moving = resting(60);
  for (auto& s : moving.samples) {
    s.v_n = Vec3(1.5, 0, 0);
    s.p_n = Vec3(1.5 * to_seconds(s.t_ns), 0, 0);
  }
  const auto rec = simulate_gnss(scenario, moving, 1);
  for (std::size_t i = 5; i < rec.error_n.size(); ++i) EXPECT_NEAR((rec.error_n[i] - Vec3(-0.6, 0, 0)).norm(), 0.0, 1e-6) << i;
}

TEST(GnssReceiver, NoFixesDuringAnOutage) {
  const auto rec = simulate_gnss(receiver_scenario(), resting(300), 1);
  EXPECT_EQ(rec.fixes.size(), 301u - 30u);
  for (TimeNs t : rec.t_ns) EXPECT_FALSE(t >= from_seconds(100) && t < from_seconds(130));
}

// Statistics over seeds: the per-axis error has the variance of white + Gauss-Markov, and
// consecutive errors are correlated by exp(-dt / tau) times the Gauss-Markov share.
TEST(GnssReceiver, ErrorStatisticsMatchTheModel) {
  auto scenario = receiver_scenario();
  scenario.gnss.outages.clear();
  double sum_sq = 0, sum_lag = 0;
  long n = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const auto rec = simulate_gnss(scenario, resting(2000), seed);
    for (std::size_t i = 1; i < rec.error_n.size(); ++i) {
      sum_sq += rec.error_n[i].x() * rec.error_n[i].x();
      sum_lag += rec.error_n[i].x() * rec.error_n[i - 1].x();
      ++n;
    }
  }
  const double variance = 0.5 * 0.5 + 1.5 * 1.5;
  EXPECT_NEAR(sum_sq / n / variance, 1.0, 0.1);
  const double lag1 = std::exp(-1.0 / 20.0) * 1.5 * 1.5 / variance;
  EXPECT_NEAR(sum_lag / sum_sq, lag1, 0.05);
}

// A board starting turned by 90 deg gets the same horizontal error relative to its path, so
// a scenario turned to face north meets the receiver's error as it did facing east; the
// vertical error is the same.
TEST(GnssReceiver, HorizontalErrorTurnsWithTheBoardsStartingHeading) {
  const Truth east = resting(60);
  Truth north = east;
  const Quat turn(Eigen::AngleAxisd(std::numbers::pi / 2.0, Vec3::UnitZ()));
  for (auto& s : north.samples) s.q_nb = turn;
  const auto a = simulate_gnss(receiver_scenario(), east, 7), b = simulate_gnss(receiver_scenario(), north, 7);
  ASSERT_EQ(a.error_n.size(), b.error_n.size());
  double largest = 0;
  for (std::size_t i = 0; i < a.error_n.size(); ++i) {
    EXPECT_NEAR((b.error_n[i] - turn * a.error_n[i]).norm(), 0.0, 1e-9) << i;
    largest = std::max(largest, a.error_n[i].head<2>().norm());
  }
  EXPECT_GT(largest, 0.5);  // there was an error to turn
}

// The Doppler velocity: the truth's horizontal velocity plus a white error of the stated
// sigma per axis, uncorrelated from fix to fix; its stream leaves the positions' draws alone.
TEST(GnssReceiver, VelocityErrorIsWhiteWithTheStatedSigmaAndMovesNoPosition) {
  auto scenario = receiver_scenario();
  scenario.gnss.outages.clear();
  scenario.gnss.velocity_sigma_mps = 0.1;
  Truth moving = resting(2000);
  for (auto& s : moving.samples) {
    s.v_n = Vec3(1.2, -0.5, 0.3);
    s.p_n = s.v_n * to_seconds(s.t_ns);
  }
  double sum_sq = 0, sum_lag = 0;
  long n = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const auto rec = simulate_gnss(scenario, moving, seed);
    Vec3 previous = Vec3::Zero();
    for (std::size_t i = 0; i < rec.fixes.size(); ++i) {
      const auto& f = rec.fixes[i];
      ASSERT_TRUE(f.has_velocity);
      const double course = f.course_deg * kRadPerDeg;
      const Vec3 error(f.speed_mps * std::sin(course) - 1.2, f.speed_mps * std::cos(course) + 0.5, 0.0);
      sum_sq += error.squaredNorm() / 2;
      if (i > 0) sum_lag += error.dot(previous) / 2;
      previous = error;
      ++n;
    }
  }
  EXPECT_NEAR(std::sqrt(sum_sq / n), 0.1, 0.005);
  EXPECT_NEAR(sum_lag / sum_sq, 0.0, 0.05);
  auto exact = scenario;
  exact.gnss.velocity_sigma_mps = 0;
  const auto a = simulate_gnss(scenario, moving, 3), b = simulate_gnss(exact, moving, 3);
  ASSERT_EQ(a.error_n.size(), b.error_n.size());
  for (std::size_t i = 0; i < a.error_n.size(); ++i) EXPECT_EQ(a.error_n[i], b.error_n[i]) << i;
  EXPECT_NEAR(b.fixes[10].speed_mps, std::hypot(1.2, 0.5), 1e-12);
}

TEST(GnssReceiver, DateOfYear) {
  int y, m, d;
  date_of_year(2026.0, y, m, d);
  EXPECT_EQ(y * 10000 + m * 100 + d, 20260101);
  date_of_year(2026.5, y, m, d);
  EXPECT_EQ(y * 10000 + m * 100 + d, 20260702);
}

}  // namespace
}  // namespace navbench::sensormodel

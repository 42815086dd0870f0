#include "sensormodel/gnss_receiver.h"

#include <cmath>

#include <gtest/gtest.h>

namespace navbench::sensormodel {
namespace {

sim::ScenarioSpec receiver_scenario(double duration_s) {
  sim::ScenarioSpec s;
  s.duration_s = duration_s;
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
  for (int k = 0; k <= static_cast<int>(duration_s * 10); ++k) {
    TruthSample s;
    s.t_ns = from_seconds(k * 0.1);
    t.samples.push_back(s);
  }
  return t;
}

TEST(GnssReceiver, NoFixesDuringAnOutage) {
  const auto rec = simulate_gnss(receiver_scenario(300), resting(300), 1);
  EXPECT_EQ(rec.fixes.size(), 301u - 30u);
  for (TimeNs t : rec.t_ns) EXPECT_FALSE(t >= from_seconds(100) && t < from_seconds(130));
}

// Statistics over seeds: the per-axis error has the variance of white + Gauss-Markov, and
// consecutive errors are correlated by exp(-dt / tau) times the Gauss-Markov share.
TEST(GnssReceiver, ErrorStatisticsMatchTheModel) {
  auto scenario = receiver_scenario(2000);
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

TEST(GnssReceiver, DateOfYear) {
  int y, m, d;
  date_of_year(2026.0, y, m, d);
  EXPECT_EQ(y * 10000 + m * 100 + d, 20260101);
  date_of_year(2026.5, y, m, d);
  EXPECT_EQ(y * 10000 + m * 100 + d, 20260702);
}

}  // namespace
}  // namespace navbench::sensormodel

// The climb model: a height profile of level ground, a flight up, a landing and a flight
// down is read back as such, with the rise it was climbed at whatever the nominal; a bump
// too short for a flight is none; the measurement holds the stride's mean climb to the rise
// times the cadence.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "estimator/ins/climb_fusion.h"

namespace navbench::estimator::ins {
namespace {

constexpr double kSample_s = 0.01;
constexpr double kCadence_hz = 1.6;

// A walk of `segments` (duration s, climb m/s), the height bobbing 3 cm once a step, sampled
// at 100 Hz, as a first pass's track at every sample; steps at the cadence throughout.
struct Walk {
  Track track;
  std::vector<Step> steps;
  SampleClock clock{1.0, 1};
  std::vector<double> climb_mps;  // the truth's, per sample
};

Walk walk(const std::vector<std::pair<double, double>>& segments) {
  double duration_s = 0;
  for (const auto& s : segments) duration_s += s.first;
  const auto n = static_cast<std::size_t>(std::round(duration_s / kSample_s));
  Walk w;
  w.clock = SampleClock(duration_s, n);
  double z = 0, t_end = 0;
  std::size_t segment = 0;
  t_end = segments[0].first;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = w.clock.sample_time_s(k);
    while (t > t_end && segment + 1 < segments.size()) t_end += segments[++segment].first;
    z += segments[segment].second * kSample_s;
    TrackSample s;
    s.t_ns = w.clock.sample_time_ns(k);
    s.p_n = Vec3(0, 0, z + 0.03 * std::sin(2 * std::numbers::pi * kCadence_hz * t));
    w.track.samples.push_back(s);
    w.climb_mps.push_back(segments[segment].second);
  }
  for (double t = 0.5; t < duration_s; t += 1.0 / kCadence_hz)
    w.steps.push_back(Step{static_cast<std::size_t>(t / kSample_s), kCadence_hz});
  return w;
}

TEST(ClimbFusion, ReadsFlightsAndLandingsAndTheRiseTheyWereClimbedAt) {
  const double rise_m = 0.16, climb_mps = rise_m * kCadence_hz;
  const Walk w = walk({{10, 0}, {12, climb_mps}, {5, 0}, {12, -climb_mps}, {10, 0}});
  for (const double nominal_m : {0.14, 0.18}) {  // 12 % either side of the staircase's
    ClimbModel model;
    model.rise_m = nominal_m;
    const ClimbProfile p = classify_climbs(w.track, w.clock, w.steps, 300, model);
    ASSERT_EQ(p.climbs.size(), w.climb_mps.size());
    EXPECT_TRUE(p.any_flight());
    EXPECT_NEAR(p.rise_m, rise_m, 0.01 * rise_m) << nominal_m;
    // a stride wholly on one segment is read as that segment; one across a change may be unknown
    const auto stride_n = static_cast<std::size_t>(std::round(2.0 / kCadence_hz / kSample_s));
    int wrong = 0, unknown = 0, whole = 0;
    for (std::size_t k = stride_n; k < p.climbs.size(); ++k) {
      bool one_segment = true;
      for (std::size_t j = k - stride_n; j <= k; ++j) one_segment = one_segment && w.climb_mps[j] == w.climb_mps[k];
      if (!one_segment) continue;
      ++whole;
      const Climb truth = w.climb_mps[k] > 0 ? Climb::kUp : w.climb_mps[k] < 0 ? Climb::kDown : Climb::kLevel;
      if (p.climbs[k] == Climb::kUnknown || p.climbs[k] == Climb::kFlightEnd) ++unknown;
      else if (p.climbs[k] != truth) ++wrong;
    }
    EXPECT_EQ(wrong, 0) << nominal_m;
    EXPECT_LT(unknown, whole / 100) << nominal_m;
  }
}

TEST(ClimbFusion, ABumpTooShortForAFlightIsNone) {
  ClimbModel model;
  const double climb_mps = model.rise_m * kCadence_hz;
  // three steps up onto a porch, as steep as a flight: a stride within a rise of it for 1.3 s
  const Walk w = walk({{10, 0}, {3.0 / kCadence_hz, climb_mps}, {10, 0}});
  EXPECT_FALSE(classify_climbs(w.track, w.clock, w.steps, 300, model).any_flight());
  model.min_flight_s = 0.5;
  EXPECT_TRUE(classify_climbs(w.track, w.clock, w.steps, 300, model).any_flight());
}

// A first pass whose height drifts down while the walker stands (a disturbed magnetometer
// did that on the modern board in the elevator lobby) has not seen a flight: nobody climbs
// stairs without stepping.
TEST(ClimbFusion, StandingIsNeverAFlight) {
  ClimbModel model;
  const double climb_mps = model.rise_m * kCadence_hz;
  Walk w = walk({{10, 0}, {15, -climb_mps}, {10, 0}});
  std::erase_if(w.steps, [](const Step& s) { return s.sample >= 1000 && s.sample < 2500; });
  EXPECT_FALSE(classify_climbs(w.track, w.clock, w.steps, 300, model).any_flight());
  // the same drift while stepping reads as a flight down
  const Walk stepping = walk({{10, 0}, {15, -climb_mps}, {10, 0}});
  EXPECT_TRUE(classify_climbs(stepping.track, stepping.clock, stepping.steps, 300, model).any_flight());
}

TEST(ClimbFusion, TheStridesMeanClimbIsHeldToTheRiseTimesTheCadence) {
  RecentMotion motion(300);
  for (int k = 0; k < 200; ++k) motion.push(Vec3(0.4, 0.0, 0.3));
  const std::size_t n = 125;
  const Measurement up = stride_climb_measurement(motion, n, Climb::kUp, 0.17, 1.6, 0.3, 0.05);
  EXPECT_NEAR(up.residual[0], 0.17 * 1.6 - 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(up.H(0, kV + 2), 1.0);
  EXPECT_DOUBLE_EQ(up.R(0, 0), 0.05 * 0.05);
  const Measurement down = stride_climb_measurement(motion, n, Climb::kDown, 0.17, 1.6, 0.3, 0.05);
  EXPECT_NEAR(down.residual[0], -0.17 * 1.6 - 0.3, 1e-12);
  const Measurement level = stride_climb_measurement(motion, n, Climb::kLevel, 0.17, 1.6, 0.3, 0.05);
  EXPECT_NEAR(level.residual[0], -0.3, 1e-12);
  EXPECT_DOUBLE_EQ(level.R(0, 0), 0.3 * 0.3);
}

TEST(ClimbFusion, AStepOnAFlightGoesOneTreadAlong) {
  NominalState x;
  x.v_n = Vec3(0.3, 0.4, 0.2);  // 0.5 m/s over the ground
  x.step_length_m = 0.7;        // the walker's level step, which a flight does not use
  const Measurement m = flight_step_speed_measurement(x, 0.29, 1.6, 0.15);
  EXPECT_NEAR(m.residual[0], 0.29 * 1.6 - 0.5, 1e-12);
  EXPECT_NEAR(m.H(0, kV), 0.6, 1e-12);
  EXPECT_NEAR(m.H(0, kV + 1), 0.8, 1e-12);
  EXPECT_DOUBLE_EQ(m.H(0, kStep), 0.0);
}

// The steps just before and after a flight, where the stride holds both, are the flight's.
TEST(ClimbFusion, TheUnknownStridesBesideAFlightAreItsEnds) {
  ClimbModel model;
  model.rise_m = 0.16;
  const Walk w = walk({{10, 0}, {12, 0.16 * kCadence_hz}, {10, 0}});
  const ClimbProfile p = classify_climbs(w.track, w.clock, w.steps, 300, model);
  int ends = 0, unknown = 0;
  for (const Climb c : p.climbs) ends += c == Climb::kFlightEnd, unknown += c == Climb::kUnknown;
  EXPECT_GT(ends, 0);
  EXPECT_EQ(unknown, 0);
}

}  // namespace
}  // namespace navbench::estimator::ins

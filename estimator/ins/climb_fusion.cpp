#include "estimator/ins/climb_fusion.h"

#include <algorithm>
#include <cmath>

#include "estimator/ins/step_fusion.h"

namespace navbench::estimator::ins {
namespace {

// The track's height at every board sample (linear between its samples, held at its ends).
std::vector<double> heights_at_samples(const Track& track, const SampleClock& clock) {
  std::vector<double> h(clock.samples(), 0.0);
  if (track.samples.empty()) return h;
  std::size_t j = 0;
  for (std::size_t k = 0; k < h.size(); ++k) {
    const TimeNs t = clock.sample_time_ns(k);
    while (j + 1 < track.samples.size() && track.samples[j + 1].t_ns <= t) ++j;
    const TrackSample& a = track.samples[j];
    if (j + 1 == track.samples.size() || t <= a.t_ns) {
      h[k] = a.p_n.z();
      continue;
    }
    const TrackSample& b = track.samples[j + 1];
    const double u = static_cast<double>(t - a.t_ns) / static_cast<double>(b.t_ns - a.t_ns);
    h[k] = a.p_n.z() + u * (b.p_n.z() - a.p_n.z());
  }
  return h;
}

// A run of climbing samples too short to be a flight is not read as one.
void drop_short_flights(std::vector<Climb>& climbs, std::size_t min_samples) {
  for (std::size_t i = 0; i < climbs.size();) {
    const Climb c = climbs[i];
    std::size_t j = i;
    while (j < climbs.size() && climbs[j] == c) ++j;
    if (on_a_flight(c) && j - i < min_samples)
      std::fill(climbs.begin() + static_cast<std::ptrdiff_t>(i), climbs.begin() + static_cast<std::ptrdiff_t>(j), Climb::kUnknown);
    i = j;
  }
}

// The median of per-sample values over the flights' samples (`none` when there is no flight).
double median_on_flights(const std::vector<Climb>& climbs, const std::vector<double>& values, double none) {
  std::vector<double> on_flights;
  for (std::size_t k = 0; k < climbs.size(); ++k)
    if (on_a_flight(climbs[k])) on_flights.push_back(values[k]);
  if (on_flights.empty()) return none;
  const auto mid = on_flights.begin() + static_cast<std::ptrdiff_t>(on_flights.size() / 2);
  std::nth_element(on_flights.begin(), mid, on_flights.end());
  return *mid;
}

// A run of unknown strides next to a flight is its start or end: the steps there are on
// the stairs too.
void mark_flight_ends(std::vector<Climb>& climbs) {
  for (std::size_t i = 0; i < climbs.size();) {
    std::size_t j = i;
    while (j < climbs.size() && climbs[j] == climbs[i]) ++j;
    const bool borders_flight = (i > 0 && on_a_flight(climbs[i - 1])) || (j < climbs.size() && on_a_flight(climbs[j]));
    if (climbs[i] == Climb::kUnknown && borders_flight)
      std::fill(climbs.begin() + static_cast<std::ptrdiff_t>(i), climbs.begin() + static_cast<std::ptrdiff_t>(j), Climb::kFlightEnd);
    i = j;
  }
}

}  // namespace

ClimbProfile classify_climbs(const Track& first_pass, const SampleClock& clock, const std::vector<Step>& steps, std::size_t capacity,
                             const ClimbModel& model) {
  const std::vector<double> h = heights_at_samples(first_pass, clock);
  const double dt_s = clock.dt_s();
  ClimbProfile profile;
  std::vector<Climb>& climbs = profile.climbs;
  climbs.assign(h.size(), Climb::kLevel);
  std::vector<double> rise_m(h.size(), 0.0);  // each stride's climb per step (m)
  std::size_t next_step = 0, last_step = 0;
  double cadence_hz = 0.0;
  for (std::size_t k = 0; k < h.size(); ++k) {
    // the filter's cadence at k: the last step detected at or before it
    while (next_step < steps.size() && steps[next_step].sample <= k) last_step = steps[next_step].sample, cadence_hz = steps[next_step++].cadence_hz;
    const std::size_t n = stride_window(cadence_hz, model.default_stride_s, dt_s, capacity);
    // no step yet, or none in the stride (the walker stands): level, as the filter took it;
    // nobody climbs stairs without stepping
    if (cadence_hz <= 0 || k < n || k - last_step > n) continue;
    // the mean velocity over the stride's samples k-n+1..k is the height change since k-n
    const double climb_mps = (h[k] - h[k - n]) / (static_cast<double>(n) * dt_s);
    rise_m[k] = std::abs(climb_mps) / cadence_hz;
    const double rises_per_step = climb_mps / (model.rise_m * cadence_hz);
    const double nearest = std::clamp(std::round(rises_per_step), -1.0, 1.0);
    climbs[k] = std::abs(rises_per_step - nearest) <= model.tolerance ? static_cast<Climb>(static_cast<int>(nearest)) : Climb::kUnknown;
  }
  drop_short_flights(climbs, static_cast<std::size_t>(std::ceil(model.min_flight_s / dt_s)));
  mark_flight_ends(climbs);
  profile.rise_m = median_on_flights(climbs, rise_m, model.rise_m);
  return profile;
}

bool ClimbProfile::any_flight() const {
  return std::any_of(climbs.begin(), climbs.end(), on_a_flight);
}

Measurement stride_climb_measurement(const RecentMotion& motion, std::size_t n, Climb climb, double rise_m, double cadence_hz,
                                     double level_sigma_mps, double climb_sigma_mps) {
  if (climb == Climb::kLevel) return stride_vertical_measurement(motion, n, level_sigma_mps);
  Measurement m = stride_vertical_measurement(motion, n, climb_sigma_mps);
  m.name = "stride_climb";
  m.residual[0] += static_cast<double>(static_cast<int>(climb)) * rise_m * cadence_hz;
  return m;
}

Measurement flight_step_speed_measurement(const NominalState& x, double tread_m, double cadence_hz, double sigma_mps) {
  NominalState on_flight = x;
  on_flight.step_length_m = tread_m;
  Measurement m = step_speed_measurement(on_flight, cadence_hz, sigma_mps);
  m.name = "flight_step_speed";
  m.H(0, kStep) = 0.0;
  return m;
}

}  // namespace navbench::estimator::ins

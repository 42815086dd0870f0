#include "sim/simulate.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "common/error.h"
#include "common/normal_gravity.h"
#include "sim/walker.h"

namespace navbench::sim {

double local_gravity_mps2(const GeodeticOrigin& origin) {
  return normal_gravity_mps2(origin.lat_deg, origin.height_m);
}

namespace {

// The trolley is the walker's model without gait, on a stiff mount that follows the floor.
PhysicsSpec as_walker(const PhysicsSpec& spec) {
  PhysicsSpec out = spec;
  WalkerSpec& w = out.walker;
  w.bob_m = w.sway_m = w.surge_m = 0.0;
  w.tilt_wander_deg = spec.trolley.floor_tilt_deg;
  w.yaw_wander_deg = spec.trolley.heading_wander_deg;
  w.wrist_natural_hz = spec.trolley.mount_natural_hz;
  w.vibration_rms_mps2 = spec.trolley.vibration_rms_mps2;
  return out;
}

// The runner is the walker at running cadence with a larger bob and surge: the gait's
// amplitudes grow with speed up to 1.5 times, so 0.027 m becomes a 4 cm bob (8 cm peak to
// peak, about 1.2 g at 2.7 Hz), as measured on runners' centre of mass.
PhysicsSpec as_runner(const PhysicsSpec& spec) {
  PhysicsSpec out = spec;
  WalkerSpec& w = out.walker;
  w.running = true;
  w.bob_m = std::max(w.bob_m, 0.027);
  w.surge_m = std::max(w.surge_m, 0.02);
  return out;
}

// The car is the trolley's stiff mount on the road, with the body's roll and pitch.
PhysicsSpec as_car(const PhysicsSpec& spec) {
  PhysicsSpec out = spec;
  WalkerSpec& w = out.walker;
  w.bob_m = w.sway_m = w.surge_m = 0.0;
  w.hold = "flat";
  w.tilt_wander_deg = spec.car.road_tilt_deg;
  w.yaw_wander_deg = 0.0;
  w.wrist_natural_hz = spec.car.mount_natural_hz;
  w.vibration_rms_mps2 = spec.car.vibration_rms_mps2;
  w.body_tilt_deg_per_g = spec.car.body_tilt_deg_per_g;
  return out;
}

}  // namespace

namespace {

Truth simulate_platform(const PhysicsSpec& spec, std::uint64_t seed) {
  const double g = local_gravity_mps2(spec.origin);
  if (spec.platform == "walker") return simulate_walker(spec, seed, g);
  if (spec.platform == "trolley") return simulate_walker(as_walker(spec), seed, g);
  if (spec.platform == "runner") return simulate_walker(as_runner(spec), seed, g);
  if (spec.platform == "car") return simulate_walker(as_car(spec), seed, g);
  throw InputError(spec.file, 0, "platform", "unknown platform '" + spec.platform + "'");
}

}  // namespace

Truth simulate(const PhysicsSpec& spec, std::uint64_t seed) {
  Truth truth = simulate_platform(spec, seed);
  truth.duration_s = spec.duration_s;
  truth.origin = spec.origin;
  return truth;
}

Truth decimate(const Truth& truth, double rate_hz) {
  Truth out;
  out.gravity_mps2 = truth.gravity_mps2;
  out.duration_s = truth.duration_s;
  out.origin = truth.origin;
  const TimeNs period_ns = from_seconds(1.0 / rate_hz);
  const TimeNs end_ns = truth.samples.back().t_ns;
  const auto& in = truth.samples;
  out.samples.reserve(static_cast<std::size_t>(end_ns / period_ns) + 1);
  std::size_t i = 0;  // in[i].t_ns <= t < in[i + 1].t_ns: one walk through the samples
  for (TimeNs t = 0; t <= end_ns; t += period_ns) {
    while (i + 1 < in.size() && in[i + 1].t_ns <= t) ++i;
    out.samples.push_back(i + 1 < in.size() ? interpolate_between(in[i], in[i + 1], t) : in[i]);
  }
  return out;
}

Truth decimate(Truth&& truth, double rate_hz) {
  const TimeNs period_ns = from_seconds(1.0 / rate_hz);
  const auto& s = truth.samples;
  bool on_grid = !s.empty() && s.front().t_ns == 0;
  for (std::size_t i = 1; on_grid && i < s.size(); ++i) on_grid = s[i].t_ns - s[i - 1].t_ns == period_ns;
  if (on_grid) return std::move(truth);
  return decimate(static_cast<const Truth&>(truth), rate_hz);
}

}  // namespace navbench::sim

#include "sim/simulate.h"

#include <cmath>

#include "common/error.h"
#include "common/normal_gravity.h"
#include "sim/walker.h"

namespace navbench::sim {

double local_gravity_mps2(const GeodeticOrigin& origin) {
  return normal_gravity_mps2(origin.lat_deg, origin.height_m);
}

namespace {

// The trolley is the walker's model without gait, on a stiff mount that follows the floor.
ScenarioSpec as_walker(const ScenarioSpec& spec) {
  ScenarioSpec out = spec;
  WalkerSpec& w = out.walker;
  w.bob_m = w.sway_m = w.surge_m = 0.0;
  w.tilt_wander_deg = spec.trolley.floor_tilt_deg;
  w.yaw_wander_deg = spec.trolley.heading_wander_deg;
  w.wrist_natural_hz = spec.trolley.mount_natural_hz;
  w.vibration_rms_mps2 = spec.trolley.vibration_rms_mps2;
  return out;
}

}  // namespace

Truth simulate(const ScenarioSpec& spec, std::uint64_t seed) {
  const double g = local_gravity_mps2(spec.origin);
  if (spec.platform == "walker") return simulate_walker(spec, seed, g);
  if (spec.platform == "trolley") return simulate_walker(as_walker(spec), seed, g);
  throw InputError(spec.file, 0, "platform", "unknown platform '" + spec.platform + "'");
}

Truth decimate(const Truth& truth, double rate_hz) {
  Truth out;
  out.gravity_mps2 = truth.gravity_mps2;
  const TimeNs period_ns = from_seconds(1.0 / rate_hz);
  const TimeNs end_ns = truth.samples.back().t_ns;
  for (TimeNs t = 0; t <= end_ns; t += period_ns) out.samples.push_back(interpolate_truth(truth, t));
  return out;
}

}  // namespace navbench::sim

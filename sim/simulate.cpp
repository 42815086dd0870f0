#include "sim/simulate.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "common/error.h"
#include "common/normal_gravity.h"
#include "sim/carrier.h"
#include "sim/platform.h"

namespace navbench::sim {

double local_gravity_mps2(const GeodeticOrigin& origin) {
  return normal_gravity_mps2(origin.lat_deg, origin.height_m);
}

Truth simulate(const PhysicsSpec& spec, std::uint64_t seed) {
  const auto platform = make_platform(spec, seed);
  Truth truth = simulate_carrier(spec, *platform, local_gravity_mps2(spec.origin));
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

#include "common/truth.h"

#include <algorithm>
#include <cmath>

namespace navbench {

double initial_yaw_rad(const Truth& truth) {
  const Vec3 x_n = truth.samples.front().q_nb * Vec3::UnitX();
  return std::atan2(x_n.y(), x_n.x());
}

TruthSample interpolate_truth(const Truth& truth, TimeNs t_ns) {
  const auto& s = truth.samples;
  if (t_ns <= s.front().t_ns) return s.front();
  if (t_ns >= s.back().t_ns) return s.back();
  const auto upper = std::upper_bound(s.begin(), s.end(), t_ns,
                                      [](TimeNs t, const TruthSample& x) { return t < x.t_ns; });
  return interpolate_between(*(upper - 1), *upper, t_ns);
}

TruthSample interpolate_between(const TruthSample& a, const TruthSample& b, TimeNs t_ns) {
  if (t_ns == a.t_ns) return a;
  const double h = to_seconds(b.t_ns - a.t_ns);
  const double u = to_seconds(t_ns - a.t_ns) / h;
  // cubic Hermite basis: position from both ends' positions and velocities
  const double h00 = (1 + 2 * u) * (1 - u) * (1 - u), h10 = u * (1 - u) * (1 - u);
  const double h01 = u * u * (3 - 2 * u), h11 = u * u * (u - 1);
  TruthSample out = a;
  out.t_ns = t_ns;
  out.p_n = h00 * a.p_n + h10 * h * a.v_n + h01 * b.p_n + h11 * h * b.v_n;
  out.v_n = (1 - u) * a.v_n + u * b.v_n;
  out.q_nb = a.q_nb.slerp(u, b.q_nb);
  out.f_b = (1 - u) * a.f_b + u * b.f_b;
  out.omega_b = (1 - u) * a.omega_b + u * b.omega_b;
  out.temperature_degC = (1 - u) * a.temperature_degC + u * b.temperature_degC;
  out.stationary = a.stationary && b.stationary;
  out.floor = u < 0.5 ? a.floor : b.floor;
  out.distance_m = (1 - u) * a.distance_m + u * b.distance_m;
  return out;
}

}  // namespace navbench

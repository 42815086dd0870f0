#include "sim/path.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace navbench::sim {

LegPath::LegPath(const PathSpec& spec) : start_(spec.start) {
  if (!spec.route.shape.empty()) route_.emplace(spec.route, spec.start, spec.yaw_deg * std::numbers::pi / 180.0, spec.ramp_s);
  Vec3 from = spec.start;
  double previous_arrival = 0.0;
  for (const Leg& leg : spec.legs) {
    Segment s;
    s.from = from;
    const Vec3 delta = leg.to - from;
    s.length_m = delta.norm();
    s.dir_n = s.length_m > 0 ? Vec3(delta / s.length_m) : Vec3(Vec3::UnitX());
    const Vec3 horizontal(delta.x(), delta.y(), 0.0);
    s.forward_n = horizontal.norm() > 1e-9 ? Vec3(horizontal.normalized()) : Vec3(Vec3::UnitX());
    s.t0 = leg.depart_s;
    s.t1 = leg.arrive_s;
    s.ramp_s = std::min(spec.ramp_s, 0.5 * (s.t1 - s.t0));
    s.cruise_mps = s.length_m / (s.t1 - s.t0 - s.ramp_s);
    s.interval_start_s = previous_arrival;
    legs_.push_back(s);
    from = leg.to;
    previous_arrival = leg.arrive_s;
  }
}

PathState LegPath::route_at(double t) const {
  PathState out;
  Kin g;
  const Kin d = route_->distance(t, &g);
  const RoutePoint r = route_->at_distance(d.p);
  const Vec3 forward(std::cos(r.heading_rad), std::sin(r.heading_rad), 0.0), left(-forward.y(), forward.x(), 0.0);
  out.p_n = r.p_n;
  out.v_n = d.v * forward;
  out.a_n = d.a * forward + d.v * d.v * r.curvature * left;  // along and centripetal
  out.intensity = g;
  out.forward_n = forward;
  out.cruise_speed_mps = route_->cruise_speed_mps();
  out.leg = 0;
  out.stationary = d.v <= 0.0;
  // psi(d(t)): psi' = kappa d', psi'' = kappa' d'^2 + kappa d''
  out.route_yaw = Kin{r.heading_rad, r.curvature * d.v, r.curvature_rate * d.v * d.v + r.curvature * d.a};
  return out;
}

PathState LegPath::at(double t) const {
  if (route_) return route_at(t);
  PathState out;
  out.p_n = start_;
  for (std::size_t i = 0; i < legs_.size(); ++i) {
    const Segment& s = legs_[i];
    if (t < s.interval_start_s) break;
    out.leg = static_cast<int>(i);
    out.forward_n = s.forward_n;
    out.cruise_speed_mps = s.cruise_mps;
    if (t <= s.t0) {  // standing before departure
      out.p_n = s.from;
      continue;
    }
    if (t >= s.t1) {  // arrived
      out.p_n = s.from + s.dir_n * s.length_m;
      continue;
    }
    // along-track distance, speed and acceleration
    Kin g;
    const Kin d = ramped_distance(t, s.t0, s.t1, s.ramp_s, s.cruise_mps, s.length_m, &g);
    const double dist = d.p, speed = d.v, accel = d.a;
    out.p_n = s.from + s.dir_n * dist;
    out.v_n = s.dir_n * speed;
    out.a_n = s.dir_n * accel;
    out.intensity = g;
    out.stationary = false;
    out.leg_distance = d;
    out.leg_length_m = s.length_m;
    out.leg_rise_m = s.dir_n.z() * s.length_m;
  }
  return out;
}

HeadingProfile::HeadingProfile(const PathSpec& spec) : initial_(spec.yaw_deg * std::numbers::pi / 180.0) {
  double current = initial_, previous_arrival = 0.0;
  for (const Leg& leg : spec.legs) {
    if (!std::isnan(leg.yaw_deg)) {
      const double target = leg.yaw_deg * std::numbers::pi / 180.0;
      if (target != current) {
        const double duration = std::min(2.0, leg.depart_s - previous_arrival);
        turns_.push_back({leg.depart_s - duration, leg.depart_s, current, target});
        current = target;
      }
    }
    previous_arrival = leg.arrive_s;
  }
}

Kin HeadingProfile::at(double t) const {
  double yaw = initial_;
  for (const Turn& turn : turns_) {
    if (t <= turn.t0) break;
    if (t >= turn.t1) {
      yaw = turn.to;
      continue;
    }
    const double T = turn.t1 - turn.t0, u = (t - turn.t0) / T, d = turn.to - turn.from;
    return {turn.from + d * smooth(u), d * smooth_d1(u) / T, d * smooth_d2(u) / (T * T)};
  }
  return {yaw, 0.0, 0.0};
}

}  // namespace navbench::sim

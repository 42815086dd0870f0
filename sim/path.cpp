#include "sim/path.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/frames.h"

namespace navbench::sim {
namespace {

Vec3 horizontal_direction(double heading_rad) { return {std::cos(heading_rad), std::sin(heading_rad), 0.0}; }

// An arc from `from` to leg.to turning by leg.turn_deg starts along the chord turned back by
// half the turn (a circle's tangent and chord differ by half the angle they span).
double arc_start_heading(const Vec3& from, const Leg& leg) {
  const Vec3 chord = leg.to - from;
  return std::atan2(chord.y(), chord.x()) - 0.5 * leg.turn_deg * kRadPerDeg;
}

double arc_radius_m(const Vec3& from, const Leg& leg) {
  return 0.5 * (leg.to - from).head<2>().norm() / std::sin(0.5 * std::abs(leg.turn_deg) * kRadPerDeg);
}

// A leg's speed ramp and cruise speed for its length: one ramp up, one down, within its time.
struct LegTiming {
  double ramp_s, cruise_mps;
};
LegTiming leg_timing(const PathSpec& spec, const Leg& leg, double length_m) {
  const double ramp_s = std::min(spec.ramp_s, 0.5 * (leg.arrive_s - leg.depart_s));
  return {ramp_s, length_m / (leg.arrive_s - leg.depart_s - ramp_s)};
}

}  // namespace

LegPath::LegPath(const PathSpec& spec) : start_(spec.start) {
  if (!spec.route.shape.empty()) route_.emplace(spec.route, spec.start, spec.yaw_deg * kRadPerDeg, spec.ramp_s);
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
    if (leg.turn_deg != 0.0) {
      s.turn_rad = leg.turn_deg * kRadPerDeg;
      s.radius_m = arc_radius_m(from, leg);
      s.heading0_rad = arc_start_heading(from, leg);
      s.length_m = s.radius_m * std::abs(s.turn_rad);
      s.dir_n = Vec3(delta.x(), delta.y(), 0.0).normalized();  // level: rise() 0, run() the arc's length
      // the centre lies to the left of the start for a left turn, to the right for a right one
      const Vec3 left0 = Vec3::UnitZ().cross(horizontal_direction(s.heading0_rad));
      s.center = from + std::copysign(s.radius_m, s.turn_rad) * left0;
    }
    s.t0 = leg.depart_s;
    s.t1 = leg.arrive_s;
    const LegTiming timing = leg_timing(spec, leg, s.length_m);
    s.ramp_s = timing.ramp_s;
    s.cruise_mps = timing.cruise_mps;
    s.to = leg.to;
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
    out.forward_n = s.turn_rad == 0.0 ? s.forward_n : horizontal_direction(s.heading0_rad + (t <= s.t0 ? 0.0 : s.turn_rad));
    out.cruise_speed_mps = s.cruise_mps;
    if (t <= s.t0) {  // standing before departure
      out.p_n = s.from;
      continue;
    }
    if (t >= s.t1) {  // arrived
      out.p_n = s.turn_rad == 0.0 ? Vec3(s.from + s.dir_n * s.length_m) : s.to;
      continue;
    }
    // along-track distance, speed and acceleration
    Kin g;
    const Kin d = ramped_distance(t, s.t0, s.t1, s.ramp_s, s.cruise_mps, s.length_m, &g);
    if (s.turn_rad != 0.0) {
      on_arc(s, d, out);
      out.intensity = g;
      continue;
    }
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

// Position, velocity and acceleration a distance d along an arc: the heading turns at
// d' / R, the acceleration is the along-track d'' plus the centripetal d'^2 / R towards the centre.
void LegPath::on_arc(const Segment& s, const Kin& d, PathState& out) {
  const double sign = s.turn_rad > 0 ? 1.0 : -1.0, heading = s.heading0_rad + sign * d.p / s.radius_m;
  const Vec3 tangent = horizontal_direction(heading), left = Vec3::UnitZ().cross(tangent);
  out.p_n = s.center - sign * s.radius_m * left;
  out.v_n = d.v * tangent;
  out.a_n = d.a * tangent + sign * (d.v * d.v / s.radius_m) * left;
  out.forward_n = tangent;
  out.stationary = false;
  out.leg_distance = d;
  out.leg_length_m = s.length_m;
  out.leg_rise_m = 0.0;
}

HeadingProfile::HeadingProfile(const PathSpec& spec) : initial_(spec.yaw_deg * kRadPerDeg) {
  double current = initial_, previous_arrival = 0.0;
  Vec3 from = spec.start;
  for (const Leg& leg : spec.legs) {
    if (leg.turn_deg != 0.0) {
      // turn to the arc's first direction while standing, then along the arc as it is walked
      const double start = current + std::remainder(arc_start_heading(from, leg) - current, 2.0 * std::numbers::pi);
      if (std::abs(start - current) > 1e-9) {
        const double duration = std::min(2.0, leg.depart_s - previous_arrival);
        turns_.push_back({leg.depart_s - duration, leg.depart_s, current, start, std::nullopt});
      }
      const double length_m = arc_radius_m(from, leg) * std::abs(leg.turn_deg) * kRadPerDeg;
      const LegTiming timing = leg_timing(spec, leg, length_m);
      const Walked walked{timing.ramp_s, timing.cruise_mps, length_m};
      const Turn arc{leg.depart_s, leg.arrive_s, start, start + leg.turn_deg * kRadPerDeg, walked};
      turns_.push_back(arc);
      current = arc.to;
    } else if (!std::isnan(leg.yaw_deg)) {
      const double target = leg.yaw_deg * kRadPerDeg;
      if (std::abs(target - current) > 1e-9) {
        const double duration = std::min(2.0, leg.depart_s - previous_arrival);
        turns_.push_back({leg.depart_s - duration, leg.depart_s, current, target, std::nullopt});
        current = target;
      }
    }
    previous_arrival = leg.arrive_s;
    from = leg.to;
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
    const double d = turn.to - turn.from;
    if (turn.walked) {  // the heading follows the distance walked along the arc
      const Walked& w = *turn.walked;
      const Kin s = ramped_distance(t, turn.t0, turn.t1, w.ramp_s, w.cruise_mps, w.length_m);
      return {turn.from + d * s.p / w.length_m, d * s.v / w.length_m, d * s.a / w.length_m};
    }
    const double T = turn.t1 - turn.t0, u = (t - turn.t0) / T;
    return {turn.from + d * smooth(u), d * smooth_d1(u) / T, d * smooth_d2(u) / (T * T)};
  }
  return {yaw, 0.0, 0.0};
}

}  // namespace navbench::sim

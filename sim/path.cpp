#include "sim/path.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace navbench::sim {
namespace {

// smoothstep S(u) = 10u^3 - 15u^4 + 6u^5, its derivatives, and its integral
double smooth(double u) { return u * u * u * (10 + u * (-15 + 6 * u)); }
double smooth_d1(double u) { return 30 * u * u * (1 - u) * (1 - u); }
double smooth_d2(double u) { return 60 * u * (1 - u) * (1 - 2 * u); }
double smooth_int(double u) { return u * u * u * u * (2.5 + u * (-3 + u)); }

}  // namespace

LegPath::LegPath(const PathSpec& spec) : start_(spec.start) {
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

PathState LegPath::at(double t) const {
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
    const double vc = s.cruise_mps, tr = s.ramp_s;
    double dist, speed, accel;
    Kin g;
    if (t < s.t0 + tr) {
      const double u = (t - s.t0) / tr;
      dist = vc * tr * smooth_int(u);
      speed = vc * smooth(u);
      accel = vc * smooth_d1(u) / tr;
      g = {smooth(u), smooth_d1(u) / tr, smooth_d2(u) / (tr * tr)};
    } else if (t > s.t1 - tr) {
      const double u = (s.t1 - t) / tr;
      dist = s.length_m - vc * tr * smooth_int(u);
      speed = vc * smooth(u);
      accel = -vc * smooth_d1(u) / tr;
      g = {smooth(u), -smooth_d1(u) / tr, smooth_d2(u) / (tr * tr)};
    } else {
      dist = vc * tr * 0.5 + vc * (t - s.t0 - tr);
      speed = vc;
      accel = 0.0;
      g = {1.0, 0.0, 0.0};
    }
    out.p_n = s.from + s.dir_n * dist;
    out.v_n = s.dir_n * speed;
    out.a_n = s.dir_n * accel;
    out.intensity = g;
    out.stationary = false;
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

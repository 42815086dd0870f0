#include "sim/route.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "common/error.h"

namespace navbench::sim {
namespace {

constexpr double kStep_m = 0.01;  // tabulation step along the route (m)
constexpr double kPi = std::numbers::pi;

// A stretch of the route whose curvature changes linearly with arc length.
struct Piece {
  double length_m, kappa0, kappa1;
};

std::vector<RoutePoint> tabulate(const std::vector<Piece>& pieces, double yaw, const Vec3& start) {
  std::vector<RoutePoint> table;
  double total_m = 0.0;
  for (const Piece& piece : pieces) total_m += piece.length_m;
  table.reserve(static_cast<std::size_t>(total_m / kStep_m) + pieces.size() + 1);
  RoutePoint p{start, yaw, pieces.empty() ? 0.0 : pieces.front().kappa0, 0.0};
  for (const Piece& piece : pieces) {
    if (!(piece.length_m > 0.0)) continue;  // a corner without clothoids: its transitions have no length
    const int steps = std::max(1, static_cast<int>(std::llround(piece.length_m / kStep_m)));
    const double h = piece.length_m / steps, rate = (piece.kappa1 - piece.kappa0) / piece.length_m;
    const bool straight = piece.kappa0 == 0.0 && piece.kappa1 == 0.0;
    const Vec3 along = h * Vec3(std::cos(p.heading_rad), std::sin(p.heading_rad), 0.0);  // a straight's step
    for (int i = 0; i < steps; ++i) {
      p.curvature = piece.kappa0 + rate * i * h;
      p.curvature_rate = rate;
      table.push_back(p);
      if (straight) {  // most of a sports field: no trigonometry per centimetre
        p.p_n += along;
        continue;
      }
      // exact heading (curvature is linear); position by the midpoint heading (second order)
      const double mid = p.heading_rad + p.curvature * h / 2 + rate * h * h / 8;
      p.p_n += h * Vec3(std::cos(mid), std::sin(mid), 0.0);
      p.heading_rad += p.curvature * h + rate * h * h / 2;
    }
  }
  p.curvature = pieces.empty() ? 0.0 : pieces.back().kappa1;
  table.push_back(p);  // the lap's end
  return table;
}

// A corner turning by `angle` (rad, signed): clothoid, arc, clothoid; the clothoids shrink
// when the corner is too tight for them.
std::vector<Piece> corner(double angle, double radius, double transition) {
  const double k = (angle > 0 ? 1.0 : -1.0) / radius;
  const double lt = std::min(transition, 0.9 * std::abs(angle) * radius);
  const double arc = (std::abs(angle) - lt / radius) * radius;
  return {{lt, 0.0, k}, {arc, k, k}, {lt, k, 0.0}};
}

// Distance from a corner's start to where its entry and exit lines meet (symmetric corner).
double tangent_length(double angle, double radius, double transition) {
  const auto table = tabulate(corner(angle, radius, transition), 0.0, Vec3::Zero());
  const Vec3 end = table.back().p_n;
  // entry line y = 0; exit line through `end` along heading `angle`: meets y = 0 at x
  return end.x() - end.y() / std::tan(angle);
}

double wrap_pi(double a) { return std::remainder(a, 2 * kPi); }

// The polygon start -> waypoints (-> start): straight sides shortened at both ends by their
// corners' tangent lengths. The whole route is laid out, lap after lap: the first lap leaves
// the start along its first side and the last one comes back to it along the last side
// (an open polygon ends at its last waypoint), with corners at the start in between.
std::vector<Piece> polygon_pieces(const RouteSpec& spec, const Vec3& start) {
  std::vector<Vec3> corners{start};
  for (const Vec3& w : spec.waypoints) corners.push_back(w);
  const std::size_t n = corners.size();
  if (n < (spec.closed ? 3u : 2u))
    throw InputError(fmt::format("route: a {} polygon needs at least {} waypoints", spec.closed ? "closed" : "open", spec.closed ? 2 : 1));
  const std::size_t sides = spec.closed ? n : n - 1;
  std::vector<double> length(sides), heading(sides);
  for (std::size_t i = 0; i < sides; ++i) {
    const Vec3 d = corners[(i + 1) % n] - corners[i];
    if (std::abs(d.z()) > 1e-9) throw InputError(fmt::format("route: waypoint {} is not at the start's height (polygons are level)", i + 1));
    length[i] = d.norm();
    if (length[i] < 1e-6) throw InputError(fmt::format("route: waypoint {} repeats the corner before it", i + 1));
    heading[i] = std::atan2(d.y(), d.x());
  }
  // turn at the corner where side i begins (0 at the very start and at an open end)
  auto turn = [&](std::size_t i) { return wrap_pi(heading[i % sides] - heading[(i + sides - 1) % sides]); };
  auto tangent = [&](double angle, std::size_t corner) {
    if (std::abs(angle) < 1e-9) return 0.0;
    if (std::abs(angle) > 170.0 * kPi / 180.0)
      throw InputError(fmt::format("route: the turn at corner {} ({:.0f} deg) is too sharp to walk without stopping; use legs", corner, angle * 180.0 / kPi));
    return tangent_length(angle, spec.corner_radius_m, spec.transition_m);
  };
  std::vector<Piece> pieces;
  const int laps = spec.closed ? spec.laps : 1;
  for (int lap = 0; lap < laps; ++lap)
    for (std::size_t i = 0; i < sides; ++i) {
      const bool first = lap == 0 && i == 0, last = lap == laps - 1 && i == sides - 1;
      const double in = first ? 0.0 : turn(i), out = last ? 0.0 : turn(i + 1);
      const double straight = length[i] - tangent(in, i) - tangent(out, (i + 1) % n);
      if (straight < 0.0)
        throw InputError(fmt::format("route: side {} ({:.2f} m) is too short for its corners of radius {} m", i + 1, length[i], spec.corner_radius_m));
      pieces.push_back({straight, 0.0, 0.0});
      if (!last && std::abs(out) > 1e-9)
        for (const Piece& p : corner(out, spec.corner_radius_m, spec.transition_m)) pieces.push_back(p);
    }
  return pieces;
}

std::vector<Piece> lap_pieces(const RouteSpec& spec) {
  std::vector<Piece> pieces;
  if (spec.shape == "circle") return {{2 * kPi * spec.radius_m, 1.0 / spec.radius_m, 1.0 / spec.radius_m}};
  if (spec.shape == "figure_eight") {
    // two lobes, left then right, joined by clothoids through the crossing. The heading
    // returns for any arc length A (the lap is point-symmetric); the position returns only
    // for one A, a little under 2 pi r - lt (the lobes then cross at a small angle): found
    // by the secant method on the lap's displacement along the start heading.
    const double r = spec.radius_m, lt = std::min(spec.transition_m, kPi * r);
    auto lap = [&](double arc) {
      return std::vector<Piece>{{lt / 2, 0.0, 1.0 / r}, {arc, 1.0 / r, 1.0 / r}, {lt, 1.0 / r, -1.0 / r},
                                {arc, -1.0 / r, -1.0 / r}, {lt / 2, -1.0 / r, 0.0}};
    };
    auto advance = [&](double arc) { return tabulate(lap(arc), 0.0, Vec3::Zero()).back().p_n.x(); };
    double a0 = 2 * kPi * r - lt, a1 = a0 + 0.01 * r, f0 = advance(a0), f1 = advance(a1);
    for (int i = 0; i < 8 && std::abs(f1) > 1e-6 && f1 != f0; ++i) {
      const double a2 = a1 - f1 * (a1 - a0) / (f1 - f0);
      a0 = a1;
      f0 = f1;
      a1 = a2;
      f1 = advance(a1);
    }
    return lap(a1);
  }
  if (spec.shape == "rectangle") {
    const double t = tangent_length(kPi / 2, spec.corner_radius_m, spec.transition_m);
    if (2 * t >= std::min(spec.length_m, spec.width_m))
      throw InputError(fmt::format("route: corners of radius {} m need sides longer than {:.2f} m", spec.corner_radius_m, 2 * t));
    for (const double side : {spec.length_m, spec.width_m, spec.length_m, spec.width_m}) {
      pieces.push_back({side - 2 * t, 0.0, 0.0});
      for (const Piece& p : corner(kPi / 2, spec.corner_radius_m, spec.transition_m)) pieces.push_back(p);
    }
    return pieces;
  }
  throw InputError(fmt::format("route: unknown shape '{}' (rectangle, circle, figure_eight, polygon)", spec.shape));
}

}  // namespace

Route::Route(const RouteSpec& spec, const Vec3& start_n, double start_yaw_rad, double ramp_s)
    : speed_mps_(spec.speed_mps), depart_s_(spec.depart_s), ramp_s_(ramp_s), laps_(spec.laps) {
  const bool polygon = spec.shape == "polygon";
  const std::vector<Piece> pieces = polygon ? polygon_pieces(spec, start_n) : lap_pieces(spec);
  if (polygon) {
    laps_ = 1;  // laid out whole
    const Vec3 first_side = spec.waypoints.front() - start_n;
    start_yaw_rad = std::atan2(first_side.y(), first_side.x());
  }
  // the tabulation step is the piece's own (within 1e-4 of 1 cm): take the true length
  double length = 0;
  for (const Piece& p : pieces) length += p.length_m;
  if (!(length > 0.0) || !std::isfinite(length)) throw InputError("route: its shape and sizes give no length to walk");
  if (length * laps_ > 1e5) throw InputError(fmt::format("route: {:.0f} km is longer than the 100 km the bench tabulates", length * laps_ / 1e3));
  table_ = tabulate(pieces, start_yaw_rad, start_n);
  lap_length_m_ = length;
  lap_shift_ = table_.back().p_n - table_.front().p_n;
  // the stops: where each straight meets a corner, over every lap
  std::vector<double> stops;
  if (spec.stop_at_corners_s > 0.0) {
    for (int lap = 0; lap < laps_; ++lap) {
      double at = lap * length;
      for (std::size_t i = 0; i + 1 < pieces.size(); ++i) {
        at += pieces[i].length_m;
        const bool straight = pieces[i].kappa0 == 0.0 && pieces[i].kappa1 == 0.0;
        const bool turning = pieces[i + 1].kappa0 != 0.0 || pieces[i + 1].kappa1 != 0.0;
        if (straight && turning) stops.push_back(at);
      }
    }
  }
  stops.push_back(length_m());
  double from = 0.0, t = depart_s_;
  for (const double to : stops) {
    const double leg = to - from;
    if (leg < speed_mps_ * ramp_s_)
      throw InputError(fmt::format("route: a leg of {:.2f} m between stops is too short to ramp to {} m/s and back in {} s", leg,
                                   speed_mps_, ramp_s_));
    legs_.push_back({from, leg, t, t + leg / speed_mps_ + ramp_s_});
    t = legs_.back().arrive_s + spec.stop_at_corners_s;
    from = to;
  }
  arrive_s_ = legs_.back().arrive_s;
}

RoutePoint Route::at_distance(double d) const {
  d = std::clamp(d, 0.0, length_m());
  const double lap = std::min(std::floor(d / lap_length_m_), static_cast<double>(laps_ - 1));
  const double local = d - lap * lap_length_m_;
  const double scale = static_cast<double>(table_.size() - 1) / lap_length_m_;  // table points per metre
  const auto i = std::min(static_cast<std::size_t>(local * scale), table_.size() - 2);
  const RoutePoint& a = table_[i];
  const double u = local - static_cast<double>(i) / scale;
  RoutePoint out = a;
  out.curvature = a.curvature + a.curvature_rate * u;
  out.heading_rad = a.heading_rad + a.curvature * u + a.curvature_rate * u * u / 2;
  const double mid = a.heading_rad + a.curvature * u / 2 + a.curvature_rate * u * u / 8;
  out.p_n = a.p_n + u * Vec3(std::cos(mid), std::sin(mid), 0.0) + lap * lap_shift_;
  // the heading keeps counting over the laps (2 pi per lap round a rectangle): no jump
  out.heading_rad += lap * (table_.back().heading_rad - table_.front().heading_rad);
  return out;
}

Kin Route::distance(double t, Kin* intensity) const {
  // the leg under way at t, or the last one that arrived before it
  std::size_t i = 0;
  while (i + 1 < legs_.size() && t >= legs_[i + 1].depart_s) ++i;
  const Leg& leg = legs_[i];
  Kin d = ramped_distance(t, leg.depart_s, leg.arrive_s, ramp_s_, speed_mps_, leg.length_m, intensity);
  d.p += leg.start_m;
  return d;
}

}  // namespace navbench::sim

#pragma once
// A route walked (or driven) without stopping: a rectangle with rounded corners, a circle, a
// figure-eight, or a polygon through waypoints (closed back to the start, or open). Curvature is continuous along it
// (straight -> clothoid -> arc -> clothoid -> straight at every corner): with plain
// line-plus-arc corners the yaw rate jumps and the board is jolted (DESIGN.md). The route
// is tabulated by arc length (1 cm) from its curvature profile; the board departs at rest,
// ramps up (quintic smoothstep in speed, as the legs do), goes round `laps` times and
// stops where it started. With stop_at_corners_s it also comes to rest before every corner
// (rectangle, polygon) and stands that long, as a trolley pushed round a room does.
#include <string>
#include <vector>

#include "common/frames.h"
#include "sim/kinematics.h"

namespace navbench::sim {

struct RouteSpec {
  std::string shape;              // "" (none), "rectangle", "circle", "figure_eight", "polygon"
  double length_m = 100.0;        // rectangle: side along the start heading (m)
  double width_m = 60.0;          // rectangle: the other side, to the left (m)
  double radius_m = 15.0;         // circle and figure-eight lobes (m)
  std::vector<Vec3> waypoints;    // polygon: corners after the start, ENU (m); the first side sets the start heading
  bool closed = true;             // polygon: back to the start after the last waypoint (laps), or end there
  double corner_radius_m = 3.0;   // rectangle and polygon: radius of the corner arcs (m)
  double transition_m = 2.0;      // length of each clothoid (curvature ramp) (m)
  int laps = 1;                   // times round (1)
  double speed_mps = 1.3;         // cruise speed (m/s)
  double depart_s = 2.0;          // leaves the start at rest (s)
  double stop_at_corners_s = 0.0; // rectangle and polygon: stand this long before each corner (s); 0 = no stops
  template <class V> void visit(V& v) {
    v("shape", shape, "rectangle | circle | figure_eight | polygon (empty: use legs)");
    v("length_m", length_m, "rectangle: side along the start heading (m)", 1.0, 1e5);
    v("width_m", width_m, "rectangle: side to the left (m)", 1.0, 1e5);
    v("radius_m", radius_m, "circle and figure-eight lobe radius (m)", 0.5, 1e5);
    v("waypoints", waypoints, "polygon: corners after the start, ENU (m); the first side sets the start heading");
    v("closed", closed, "polygon: back to the start after the last waypoint (true), or stop at the last one");
    v("corner_radius_m", corner_radius_m, "radius of the corner arcs (m)", 0.2, 1e4);
    v("transition_m", transition_m, "length of each clothoid (m)", 0.0, 1e3);
    v("laps", laps, "times round", 1, 10000);
    v("speed_mps", speed_mps, "cruise speed (m/s)", 0.05, 100.0);
    v("depart_s", depart_s, "departure time, from rest (s)", 0.0, 1e6);
    v("stop_at_corners_s", stop_at_corners_s, "rectangle and polygon: stand this long before each corner (s); 0 = no stops", 0.0, 1e4);
  }
};

struct RoutePoint {
  Vec3 p_n = Vec3::Zero();
  double heading_rad = 0.0;   // direction of travel, from east counter-clockwise (rad)
  double curvature = 0.0;     // (1/m), positive turning left
  double curvature_rate = 0.0;  // d curvature / d arc length (1/m^2)
};

class Route {
 public:
  // start and yaw: where the route begins and its initial direction (ENU, rad); a polygon
  // takes its initial direction from its first side.
  Route(const RouteSpec& spec, const Vec3& start_n, double start_yaw_rad, double ramp_s);
  double length_m() const { return lap_length_m_ * laps_; }
  double arrive_s() const { return arrive_s_; }
  RoutePoint at_distance(double d_m) const;
  // distance along the route at t with its derivatives (m, m/s, m/s^2); cruise intensity in [0, 1]
  Kin distance(double t_s, Kin* intensity = nullptr) const;
  double cruise_speed_mps() const { return speed_mps_; }

 private:
  // one leg between stops: it departs at rest, ramps, cruises and comes to rest again
  struct Leg {
    double start_m, length_m, depart_s, arrive_s;
  };
  std::vector<RoutePoint> table_;  // one lap (a polygon: the whole route), every kStep_m
  std::vector<Leg> legs_;          // the whole route: one leg without stops
  double lap_length_m_ = 0.0, speed_mps_, depart_s_, ramp_s_, arrive_s_;
  int laps_;
  Vec3 lap_shift_ = Vec3::Zero();  // where one lap ends relative to where it began (0 when it closes)
};

}  // namespace navbench::sim

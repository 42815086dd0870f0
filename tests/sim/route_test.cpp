#include "sim/route.h"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>
#include <algorithm>

#include <gtest/gtest.h>

#include "common/error.h"

namespace navbench::sim {
namespace {

RouteSpec rectangle() {
  RouteSpec r;
  r.shape = "rectangle";
  r.length_m = 100;
  r.width_m = 60;
  r.corner_radius_m = 3;
  r.transition_m = 2;
  r.laps = 3;
  return r;
}

// The sports field: the route closes after every lap, spans 100 m x 60 m, and its
// curvature never jumps (clothoids into and out of every corner).
TEST(Route, RectangleClosesSpansTheFieldAndHasContinuousCurvature) {
  const Route route(rectangle(), Vec3(5, -2, 0), 0.0, 2.0);
  const double lap = route.length_m() / 3;
  for (int k = 0; k <= 3; ++k) EXPECT_LT((route.at_distance(k * lap).p_n - Vec3(5, -2, 0)).norm(), 0.01) << k;
  double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9, worst_jump = 0, previous_kappa = 0;
  for (double d = 0; d < lap; d += 0.05) {
    const RoutePoint p = route.at_distance(d);
    min_x = std::min(min_x, p.p_n.x());
    max_x = std::max(max_x, p.p_n.x());
    min_y = std::min(min_y, p.p_n.y());
    max_y = std::max(max_y, p.p_n.y());
    worst_jump = std::max(worst_jump, std::abs(p.curvature - previous_kappa));
    previous_kappa = p.curvature;
  }
  EXPECT_NEAR(max_x - min_x, 100.0, 0.02);
  EXPECT_NEAR(max_y - min_y, 60.0, 0.02);
  // over 5 cm the curvature changes by at most (1/3 m) / 2 m * 5 cm
  EXPECT_LT(worst_jump, 1.01 * (1.0 / 3) / 2.0 * 0.05);
  // four corners of 90 deg per lap
  EXPECT_NEAR(route.at_distance(lap - 1e-6).heading_rad, 2 * std::numbers::pi, 1e-6);
}

// Corners without clothoids (transition 0: plain arcs, the curvature jumps): still a closed
// 100 m x 60 m lap, of the closed-form length 2 (L + W) - 8 r + 2 pi r. Found by the
// scenario fuzzer: the transitions' zero lengths had made the table NaN.
TEST(Route, RectangleWithPlainArcCornersClosesAtItsClosedFormLength) {
  RouteSpec spec = rectangle();
  spec.transition_m = 0.0;
  const Route route(spec, Vec3::Zero(), 0.0, 2.0);
  const double lap = route.length_m() / 3;
  EXPECT_NEAR(lap, 2 * (100.0 + 60.0) - 8 * 3.0 + 2 * std::numbers::pi * 3.0, 1e-3);  // the table's 1 cm steps
  for (int k = 0; k <= 3; ++k) EXPECT_LT(route.at_distance(k * lap).p_n.norm(), 0.01) << k;
  double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
  for (double d = 0; d < lap; d += 0.05) {
    const Vec3 p = route.at_distance(d).p_n;
    min_x = std::min(min_x, p.x()), max_x = std::max(max_x, p.x());
    min_y = std::min(min_y, p.y()), max_y = std::max(max_y, p.y());
  }
  EXPECT_NEAR(max_x - min_x, 100.0, 0.02);
  EXPECT_NEAR(max_y - min_y, 60.0, 0.02);
}

// A circle: every point at the radius from the centre, heading along the tangent, and the
// heading is the direction the position moves in.
TEST(Route, CircleIsACircleAndHeadingIsTheTangent) {
  RouteSpec spec;
  spec.shape = "circle";
  spec.radius_m = 15;
  spec.laps = 2;
  const Route route(spec, Vec3::Zero(), std::numbers::pi / 2, 2.0);  // start heading north: centre to the west
  const Vec3 centre(-15, 0, 0);
  for (double d = 0; d < route.length_m(); d += 1.7) {
    const RoutePoint p = route.at_distance(d);
    EXPECT_NEAR((p.p_n - centre).norm(), 15.0, 1e-4) << d;
    const Vec3 step = route.at_distance(d + 1e-3).p_n - route.at_distance(d - 1e-3).p_n;
    EXPECT_NEAR(std::remainder(std::atan2(step.y(), step.x()) - p.heading_rad, 2 * std::numbers::pi), 0.0, 1e-4) << d;
  }
}

// A figure-eight: back where it started after every lap, heading included, with a lobe to
// each side of the start.
TEST(Route, FigureEightClosesWithALobeOnEachSide) {
  RouteSpec spec;
  spec.shape = "figure_eight";
  spec.radius_m = 10;
  spec.transition_m = 3;
  spec.laps = 2;
  const Route route(spec, Vec3(1, 2, 0), 0.0, 2.0);
  const double lap = route.length_m() / 2;
  for (int k = 1; k <= 2; ++k) {
    EXPECT_LT((route.at_distance(k * lap).p_n - Vec3(1, 2, 0)).norm(), 0.01) << k;
    EXPECT_NEAR(std::remainder(route.at_distance(k * lap).heading_rad, 2 * std::numbers::pi), 0.0, 1e-6) << k;
  }
  EXPECT_NEAR(route.at_distance(lap / 4).p_n.y() - 2, 20.0, 0.5);   // top of the left lobe
  EXPECT_NEAR(route.at_distance(3 * lap / 4).p_n.y() - 2, -20.0, 0.5);  // bottom of the right lobe
}

// Time: departs at rest, cruises at the given speed, stops at the end of the last lap.
TEST(Route, DistanceRampsUpCruisesAndStops) {
  const Route route(rectangle(), Vec3::Zero(), 0.0, 2.0);
  EXPECT_EQ(route.distance(1.0).p, 0.0);
  EXPECT_NEAR(route.distance(100.0).v, 1.3, 1e-12);
  EXPECT_NEAR(route.arrive_s(), 2.0 + route.length_m() / 1.3 + 2.0, 1e-9);
  EXPECT_NEAR(route.distance(route.arrive_s() + 1).p, route.length_m(), 1e-9);
  EXPECT_EQ(route.distance(route.arrive_s() + 1).v, 0.0);
}

// Lap after lap the heading keeps counting (no 2 pi jump for the walker to spin through).
TEST(Route, HeadingIsContinuousAcrossLaps) {
  const Route route(rectangle(), Vec3::Zero(), 0.0, 2.0);
  const double lap = route.length_m() / 3;
  for (int k = 1; k < 3; ++k)
    EXPECT_NEAR(route.at_distance(k * lap + 1e-4).heading_rad - route.at_distance(k * lap - 1e-4).heading_rad, 0.0, 1e-3) << k;
}

TEST(Route, CornersTooBigForTheSidesAreAnError) {
  RouteSpec spec = rectangle();
  spec.width_m = 5;
  spec.corner_radius_m = 4;
  EXPECT_THROW(Route(spec, Vec3::Zero(), 0.0, 2.0), InputError);
  spec.shape = "hexagon";
  EXPECT_THROW(Route(spec, Vec3::Zero(), 0.0, 2.0), InputError);
}

RouteSpec polygon(std::vector<Vec3> waypoints, bool closed, int laps) {
  RouteSpec r;
  r.shape = "polygon";
  r.waypoints = std::move(waypoints);
  r.closed = closed;
  r.laps = laps;
  r.corner_radius_m = 3;
  r.transition_m = 2;
  return r;
}

// Distance from p to the segment a-b (m).
double segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const double u = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
  return (p - (a + u * (b - a))).norm();
}

// A closed polygon through waypoints, twice round: it leaves the start towards the first
// waypoint, every straight stretch lies on one of the polygon's sides and runs along it,
// the curvature never jumps, the heading turns by 2 pi per lap (a convex polygon walked
// counter-clockwise), and it ends where it started.
TEST(Route, PolygonRunsAlongItsSidesRoundsItsCornersAndCloses) {
  const std::vector<Vec3> corners{{10, 5, 0}, {90, 5, 0}, {110, 60, 0}, {30, 45, 0}};
  const Route route(polygon({corners[1], corners[2], corners[3]}, true, 2), corners[0], 123.0, 2.0);
  EXPECT_LT((route.at_distance(0).p_n - corners[0]).norm(), 1e-9);
  EXPECT_NEAR(route.at_distance(0).heading_rad, 0.0, 1e-12);  // along the first side (east)
  EXPECT_LT((route.at_distance(route.length_m()).p_n - corners[0]).norm(), 0.01);
  EXPECT_NEAR(route.at_distance(route.length_m()).heading_rad, 4 * std::numbers::pi - (std::numbers::pi - std::atan2(40.0, 20.0)), 1e-4);
  double worst_off_side = 0, worst_heading = 0, worst_jump = 0, previous_kappa = 0;
  for (double d = 0; d < route.length_m(); d += 0.05) {
    const RoutePoint p = route.at_distance(d);
    worst_jump = std::max(worst_jump, std::abs(p.curvature - previous_kappa));
    previous_kappa = p.curvature;
    if (p.curvature != 0.0) continue;
    double nearest = 1e9;
    std::size_t side = 0;
    for (std::size_t i = 0; i < corners.size(); ++i) {
      const double e = segment_distance(p.p_n, corners[i], corners[(i + 1) % corners.size()]);
      if (e < nearest) nearest = e, side = i;
    }
    worst_off_side = std::max(worst_off_side, nearest);
    const Vec3 along = corners[(side + 1) % corners.size()] - corners[side];
    worst_heading = std::max(worst_heading, std::abs(std::remainder(p.heading_rad - std::atan2(along.y(), along.x()), 2 * std::numbers::pi)));
  }
  EXPECT_LT(worst_off_side, 0.01);
  EXPECT_LT(worst_heading, 1e-6);
  EXPECT_LT(worst_jump, 1.01 * (1.0 / 3) / 2.0 * 0.05);
}

// An open polygon ends at its last waypoint, heading along its last side, after turning
// right then left.
TEST(Route, OpenPolygonEndsAtItsLastWaypoint) {
  const Route route(polygon({{50, 0, 0}, {50, -30, 0}, {80, -30, 0}}, false, 1), Vec3::Zero(), 0.0, 2.0);
  const RoutePoint end = route.at_distance(route.length_m());
  EXPECT_LT((end.p_n - Vec3(80, -30, 0)).norm(), 0.01);
  EXPECT_NEAR(end.heading_rad, 0.0, 1e-6);
  EXPECT_NEAR(route.at_distance(60.0).heading_rad, -std::numbers::pi / 2, 1e-6);  // on the southward side (53-75 m)
}

// What cannot be walked without stopping is refused with the reason.
TEST(Route, PolygonsThatCannotBeWalkedAreAnError) {
  auto message = [](const RouteSpec& spec) {
    try {
      Route(spec, Vec3::Zero(), 0.0, 2.0);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(polygon({{50, 0, 0}, {0, 1, 0}}, true, 1)).find("too sharp"), std::string::npos);  // a U-turn
  EXPECT_NE(message(polygon({{50, 0, 0}, {50, 3, 0}, {0, 3, 0}}, true, 1)).find("too short"), std::string::npos);
  EXPECT_NE(message(polygon({{50, 0, 0}}, true, 1)).find("at least 2 waypoints"), std::string::npos);
  EXPECT_NE(message(polygon({{50, 0, 0}, {50, 0, 0}}, false, 1)).find("repeats"), std::string::npos);
  EXPECT_NE(message(polygon({{50, 0, 0}, {50, 40, 2}}, false, 1)).find("height"), std::string::npos);
}

}  // namespace
}  // namespace navbench::sim

namespace navbench::sim {
namespace {

// With stops, the carrier comes to rest where each straight meets a corner, stands there for
// stop_at_corners_s, and starts again; the distance is continuous and each leg takes its
// length at cruise speed plus one ramp.
TEST(Route, StopsBeforeEveryCornerAndStandsThere) {
  RouteSpec spec = rectangle();  // as trolley_rectangle: 20 m x 10 m, twice, 0.8 m/s
  spec.length_m = 20;
  spec.width_m = 10;
  spec.corner_radius_m = 1.5;
  spec.transition_m = 1.0;
  spec.laps = 2;
  spec.speed_mps = 0.8;
  spec.depart_s = 3.0;
  spec.stop_at_corners_s = 3.0;
  const Route route(spec, Vec3::Zero(), 0.0, 2.0);
  RouteSpec plain = spec;
  plain.stop_at_corners_s = 0.0;
  const Route without(plain, Vec3::Zero(), 0.0, 2.0);
  // 8 corners: 8 stops of 3 s and 8 more ramps of 2 s than the run without stops
  EXPECT_NEAR(route.arrive_s() - without.arrive_s(), 8 * 3.0 + 8 * 2.0, 1e-9);
  int standing_spells = 0;
  bool standing = false;
  double last = 0.0, stood_from = 0.0;
  for (double t = 3.01; t < route.arrive_s() - 0.01; t += 0.01) {
    const Kin d = route.distance(t);
    EXPECT_GE(d.p, last - 1e-9) << "the distance never goes back, t = " << t;
    EXPECT_LT(std::abs(d.p - last), 0.8 * 0.01 + 1e-6) << "no jump, t = " << t;
    last = d.p;
    const bool now = std::abs(d.v) < 1e-12;
    if (now && !standing) {
      ++standing_spells;
      stood_from = t;
      // at rest where a straight meets a corner: no curvature yet, but just ahead
      EXPECT_NEAR(route.at_distance(d.p).curvature, 0.0, 0.01);  // within the 1 cm table step of the clothoid's start
      EXPECT_GT(std::abs(route.at_distance(d.p + 0.5).curvature), 0.0);
    }
    if (!now && standing) {
      EXPECT_NEAR(t - stood_from, 3.0, 0.02);
    }
    standing = now;
  }
  EXPECT_EQ(standing_spells, 8);
}

}  // namespace
}  // namespace navbench::sim

#include "sim/route.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "common/error.h"

namespace navbench::sim {
namespace {

constexpr double kPi = std::numbers::pi;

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
  EXPECT_NEAR(route.at_distance(lap - 1e-6).heading_rad, 2 * kPi, 1e-6);
}

// A circle: every point at the radius from the centre, heading along the tangent, and the
// heading is the direction the position moves in.
TEST(Route, CircleIsACircleAndHeadingIsTheTangent) {
  RouteSpec spec;
  spec.shape = "circle";
  spec.radius_m = 15;
  spec.laps = 2;
  const Route route(spec, Vec3::Zero(), kPi / 2, 2.0);  // start heading north: centre to the west
  const Vec3 centre(-15, 0, 0);
  for (double d = 0; d < route.length_m(); d += 1.7) {
    const RoutePoint p = route.at_distance(d);
    EXPECT_NEAR((p.p_n - centre).norm(), 15.0, 1e-4) << d;
    const Vec3 step = route.at_distance(d + 1e-3).p_n - route.at_distance(d - 1e-3).p_n;
    EXPECT_NEAR(std::remainder(std::atan2(step.y(), step.x()) - p.heading_rad, 2 * kPi), 0.0, 1e-4) << d;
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
    EXPECT_NEAR(std::remainder(route.at_distance(k * lap).heading_rad, 2 * kPi), 0.0, 1e-6) << k;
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

}  // namespace
}  // namespace navbench::sim

#include "sim/floor_surface.h"

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace navbench::sim {
namespace {

// A cart driven along a curve at a varying speed and heading, in closed form, so that the
// surface's rates can be checked against central differences of its values.
struct Drive {
  Vec3 p, v, a;
  Kin yaw;
};
Drive drive(double t) {
  // a circle of 6 m radius at 0.2 rad/s plus a surge
  const double w = 0.2, r = 6.0, phi = w * t + 0.05 * t * t, dphi = w + 0.1 * t, ddphi = 0.1;
  Drive d;
  d.p = {r * std::cos(phi), r * std::sin(phi), 0.0};
  d.v = {-r * std::sin(phi) * dphi, r * std::cos(phi) * dphi, 0.0};
  d.a = {-r * std::cos(phi) * dphi * dphi - r * std::sin(phi) * ddphi, -r * std::sin(phi) * dphi * dphi + r * std::cos(phi) * ddphi, 0.0};
  d.yaw = {phi + std::numbers::pi / 2, dphi, ddphi};
  return d;
}
FloorSurface::Contact contact(const FloorSurface& f, double t) {
  const Drive d = drive(t);
  return f.under(d.p, d.v, d.a, d.yaw);
}

TEST(FloorSurface, RatesAreTheDerivativesOfTheValues) {
  RandomStream rng(7, "test.floor");
  const FloorSurface floor(2e-3, 1.5, 8.0, rng);
  constexpr double h = 1e-4;
  for (double t = 0.5; t < 20.0; t += 1.7) {
    const auto c = contact(floor, t), lo = contact(floor, t - h), hi = contact(floor, t + h);
    for (const auto member : {&FloorSurface::Contact::height_m, &FloorSurface::Contact::pitch_rad, &FloorSurface::Contact::roll_rad}) {
      const Kin& k = c.*member;
      EXPECT_NEAR(k.v, ((hi.*member).p - (lo.*member).p) / (2 * h), 1e-7 + 1e-5 * std::abs(k.v)) << t;
      EXPECT_NEAR(k.a, ((hi.*member).v - (lo.*member).v) / (2 * h), 1e-6 + 1e-4 * std::abs(k.a)) << t;
    }
  }
}

// The cart climbs at the floor's slope: its height changes at the speed times the slope
// along its heading, which is its nose-up pitch; and the slope has the RMS asked for.
TEST(FloorSurface, TheCartClimbsAtItsPitchAndTheSlopeHasItsRms) {
  RandomStream rng(3, "test.floor");
  const FloorSurface floor(2e-3, 1.5, 8.0, rng);
  double sum_sq = 0.0;
  int n = 0;
  for (double t = 0.0; t < 200.0; t += 0.37) {
    const Drive d = drive(t);
    const auto c = floor.under(d.p, d.v, d.a, d.yaw);
    // moving along the heading: dh/dt = |v| * forward slope = -|v| * pitch
    EXPECT_NEAR(c.height_m.v, -d.v.norm() * c.pitch_rad.p, 1e-12 + 1e-9 * std::abs(c.height_m.v)) << t;
    sum_sq += c.pitch_rad.p * c.pitch_rad.p + c.roll_rad.p * c.roll_rad.p;
    n += 2;
  }
  const double rms = std::sqrt(sum_sq / n);
  EXPECT_GT(rms, 1e-3);  // three sinusoids an axis: the sample RMS of one draw, near 2 mrad
  EXPECT_LT(rms, 3e-3);
}

// The floor is laid in the path's axes: the same drive turned about the path's start meets the
// same floor (a scenario turned by --turn-deg scores on the same ground).
TEST(FloorSurface, TurnsWithThePath) {
  RandomStream a_rng(11, "test.floor"), b_rng(11, "test.floor");
  const Vec3 start(5.0, -2.0, 0.0);
  const double turn = 0.7;
  const FloorSurface plain(2e-3, 1.5, 8.0, a_rng, start, 0.0), turned(2e-3, 1.5, 8.0, b_rng, start, turn);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(turn, Vec3::UnitZ()).toRotationMatrix();
  for (double t = 0.0; t < 30.0; t += 2.3) {
    const Drive d = drive(t);
    const auto c = plain.under(start + d.p, d.v, d.a, d.yaw);
    const auto k = turned.under(start + R * d.p, R * d.v, R * d.a, d.yaw + Kin{turn, 0.0, 0.0});
    EXPECT_NEAR(c.height_m.p, k.height_m.p, 1e-12) << t;
    EXPECT_NEAR(c.pitch_rad.v, k.pitch_rad.v, 1e-12) << t;
    EXPECT_NEAR(c.roll_rad.a, k.roll_rad.a, 1e-12) << t;
  }
}

TEST(FloorSurface, ALevelFloorIsLevel) {
  const Drive d = drive(3.0);
  const auto c = FloorSurface().under(d.p, d.v, d.a, d.yaw);
  EXPECT_EQ(c.height_m.p, 0.0);
  EXPECT_EQ(c.pitch_rad.p, 0.0);
  EXPECT_EQ(c.roll_rad.a, 0.0);
}

}  // namespace
}  // namespace navbench::sim

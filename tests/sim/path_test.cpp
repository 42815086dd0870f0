#include "sim/path.h"

#include <gtest/gtest.h>

namespace navbench::sim {
namespace {

PathSpec out_and_back() {
  PathSpec spec;
  spec.ramp_s = 1.5;
  spec.legs = {{Vec3(10, 0, 0), 1.0, 16.0}, {Vec3(0, 0, 0), 18.0, 37.0}};
  return spec;
}

TEST(LegPath, ArrivesAtEachWaypointAtRest) {
  const LegPath path(out_and_back());
  for (double t : {0.0, 1.0, 16.0, 17.0, 18.0, 37.0, 38.0}) {
    const PathState s = path.at(t);
    EXPECT_NEAR(s.v_n.norm(), 0.0, 1e-12) << t;
    EXPECT_TRUE(s.stationary || s.v_n.norm() < 1e-12) << t;
  }
  EXPECT_NEAR((path.at(16.0).p_n - Vec3(10, 0, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((path.at(38.0).p_n - Vec3(0, 0, 0)).norm(), 0.0, 1e-12);
}

// Velocity and acceleration are the exact derivatives of position (central differences).
TEST(LegPath, DerivativesAreConsistent) {
  const LegPath path(out_and_back());
  const double h = 1e-5;
  for (double t = 0.3; t < 38; t += 0.37) {
    const Vec3 dp = (path.at(t + h).p_n - path.at(t - h).p_n) / (2 * h);
    const Vec3 dv = (path.at(t + h).v_n - path.at(t - h).v_n) / (2 * h);
    EXPECT_NEAR((dp - path.at(t).v_n).norm(), 0.0, 1e-6) << t;
    EXPECT_NEAR((dv - path.at(t).a_n).norm(), 0.0, 1e-5) << t;
    const Kin g = path.at(t).intensity;
    const double dg = (path.at(t + h).intensity.p - path.at(t - h).intensity.p) / (2 * h);
    EXPECT_NEAR(dg, g.v, 1e-5) << t;
  }
}

TEST(LegPath, AccelerationIsContinuous) {
  const LegPath path(out_and_back());
  double worst = 0;
  for (double t = 0; t < 38; t += 0.001) worst = std::max(worst, (path.at(t + 0.001).a_n - path.at(t).a_n).norm());
  EXPECT_LT(worst, 0.01);  // no jumps: at most 10 mm/s^2 per ms
}

}  // namespace
}  // namespace navbench::sim

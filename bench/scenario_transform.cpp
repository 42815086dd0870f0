#include "bench/scenario_transform.h"

#include <cmath>

#include "common/frames.h"

namespace navbench::bench {

Scenario turned(Scenario scenario, double deg) {
  const Mat3 R = Eigen::AngleAxisd(deg * kRadPerDeg, Vec3::UnitZ()).toRotationMatrix();
  const Vec3 pivot = scenario.path.start;
  auto point = [&](Vec3& p) { p = pivot + R * (p - pivot); };
  auto vector = [&](Vec3& v) { v = R * v; };
  scenario.path.yaw_deg += deg;
  for (auto& leg : scenario.path.legs) {
    point(leg.to);
    if (!std::isnan(leg.yaw_deg)) leg.yaw_deg += deg;
  }
  for (auto& w : scenario.path.route.waypoints) point(w);
  vector(scenario.v0_mps);
  auto& m = scenario.magnetic;
  for (auto& d : m.dipoles) {
    point(d.position_m);
    vector(d.moment_Am2);
  }
  for (auto& s : m.structures) {
    point(s.from_m);
    point(s.to_m);
    vector(s.moment_per_m_Am);
  }
  for (auto& s : m.moving) {
    point(s.from_m);
    point(s.to_m);
    vector(s.moment_Am2);
  }
  return scenario;
}

Scenario moved(Scenario scenario, double lat_deg, double lon_deg) {
  scenario.origin.lat_deg = lat_deg;
  scenario.origin.lon_deg = lon_deg;
  return scenario;
}

}  // namespace navbench::bench

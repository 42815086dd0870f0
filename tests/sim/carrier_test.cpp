#include "sim/carrier.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <tuple>

#include <gtest/gtest.h>

#include "sim/path.h"
#include "bench/scenario.h"
#include "sim/simulate.h"
#include "common/yaml_options.h"

namespace navbench::sim {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

const bench::Scenario& thesis() {
  static const bench::Scenario spec = bench::load_scenario("thesis_out_and_back");
  return spec;
}

double tilt_deg(const Quat& q_nb) { return std::acos(std::clamp((q_nb * Vec3::UnitZ()).z(), -1.0, 1.0)) * kRadToDeg; }

// Physics identity: the truth's specific force, rotated to ENU with the truth attitude and
// with gravity added back, integrated twice (trapezoid); the largest distance from the
// truth position.
double double_integration_error_m(const Truth& truth) {
  Vec3 p = truth.samples.front().p_n, v = truth.samples.front().v_n;
  const Vec3 g_n(0, 0, -truth.gravity_mps2);
  auto accel_n = [&](const TruthSample& s) { return Vec3(s.q_nb * s.f_b + g_n); };
  double worst = 0;
  for (std::size_t i = 1; i < truth.samples.size(); ++i) {
    const auto& a = truth.samples[i - 1];
    const auto& b = truth.samples[i];
    const double dt = to_seconds(b.t_ns - a.t_ns);
    const Vec3 v_next = v + 0.5 * dt * (accel_n(a) + accel_n(b));
    p += 0.5 * dt * (v + v_next);
    v = v_next;
    worst = std::max(worst, (p - b.p_n).norm());
  }
  return worst;
}

// The full strapdown check (issue 15): attitude from the truth's angular rate (not the truth
// attitude), specific force turned by it, gravity added, integrated twice; the largest
// distance from the truth position (m). Rate and force are interpolated between samples by
// Catmull-Rom cubics and integrated by RK4 in two substeps per sample, so the check's own
// error is fourth order and what it finds is the truth's.
using Vec4 = Eigen::Vector4d;
double strapdown_error_m(const Truth& truth) {
  const auto& s = truth.samples;
  const std::size_t n = s.size();
  auto at = [&](std::size_t i, double u, auto get) {  // Catmull-Rom between samples i and i + 1
    const auto p0 = get(s[i == 0 ? 0 : i - 1]), p1 = get(s[i]), p2 = get(s[i + 1]), p3 = get(s[std::min(i + 2, n - 1)]);
    const double u2 = u * u, u3 = u2 * u;
    return Vec3(0.5 * (2.0 * p1 + (p2 - p0) * u + (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * u2 + (3.0 * p1 - p0 - 3.0 * p2 + p3) * u3));
  };
  auto omega = [](const TruthSample& x) { return x.omega_b; };
  auto force = [](const TruthSample& x) { return x.f_b; };
  const Vec3 g_n(0, 0, -truth.gravity_mps2);
  Quat q = s.front().q_nb;
  Vec3 p = s.front().p_n, v = s.front().v_n;
  double worst = 0;
  // state derivative at fraction u of interval i: q' = q (0, omega / 2), v' = q f + g, p' = v
  struct State { Quat q; Vec3 v, p; };
  auto derivative = [&](std::size_t i, double u, const State& x, Vec4& dq, Vec3& dv, Vec3& dp) {
    const Vec3 w = at(i, u, omega);
    const Quat qd = x.q * Quat(0.0, 0.5 * w.x(), 0.5 * w.y(), 0.5 * w.z());
    dq = qd.coeffs();
    dv = x.q.normalized() * at(i, u, force) + g_n;
    dp = x.v;
  };
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double dt = to_seconds(s[i + 1].t_ns - s[i].t_ns);
    for (int half = 0; half < 2; ++half) {
      const double h = 0.5 * dt, u0 = 0.5 * half, du = 0.5;
      Vec4 k1q, k2q, k3q, k4q;
      Vec3 k1v, k2v, k3v, k4v, k1p, k2p, k3p, k4p;
      auto shifted = [&](const Vec4& dq, const Vec3& dv, const Vec3& dp, double f) {
        State y{q, v + f * dv, p + f * dp};
        y.q.coeffs() += f * dq;
        return y;
      };
      derivative(i, u0, {q, v, p}, k1q, k1v, k1p);
      derivative(i, u0 + 0.5 * du, shifted(k1q, k1v, k1p, 0.5 * h), k2q, k2v, k2p);
      derivative(i, u0 + 0.5 * du, shifted(k2q, k2v, k2p, 0.5 * h), k3q, k3v, k3p);
      derivative(i, u0 + du, shifted(k3q, k3v, k3p, h), k4q, k4v, k4p);
      q.coeffs() += h / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q);
      q.normalize();
      v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
      p += h / 6.0 * (k1p + 2.0 * k2p + 2.0 * k3p + k4p);
    }
    worst = std::max(worst, (p - s[i + 1].p_n).norm());
  }
  return worst;
}

// Physics identity: the truth's angular rate, integrated (trapezoid), reproduces the truth
// attitude; the largest angle between them (deg).
double rate_integration_error_deg(const Truth& truth) {
  Quat q = truth.samples.front().q_nb;
  double worst = 0;
  for (std::size_t i = 1; i < truth.samples.size(); ++i) {
    const auto& a = truth.samples[i - 1];
    const auto& b = truth.samples[i];
    const Vec3 rot = 0.5 * to_seconds(b.t_ns - a.t_ns) * (a.omega_b + b.omega_b);
    if (rot.norm() > 0) q = (q * Quat(Eigen::AngleAxisd(rot.norm(), rot.normalized()))).normalized();
    worst = std::max(worst, q.angularDistance(b.q_nb));
  }
  return worst * kRadToDeg;
}

// How a wheeled carrier climbs against where its board's nose points: 1 s means (500 samples
// at the 2 ms physics step) of the climb angle v_up / |v_h| and of the board's x axis's up
// component over the samples faster than min_speed_mps, and the truth's heights (m).
struct ClimbAndNose {
  double rms_climb = 0, rms_difference = 0, correlation = 0, max_abs_height_m = 0, height_range_m = 0;
  std::size_t windows = 0;
};
ClimbAndNose climb_and_nose(const Truth& truth, double min_speed_mps) {
  ClimbAndNose out;
  double sum_climb = 0, sum_nose = 0, cc = 0, nn = 0, cn = 0, dd = 0, lowest = 0, highest = 0;
  int n = 0;
  for (const auto& s : truth.samples) {
    lowest = std::min(lowest, s.p_n.z()), highest = std::max(highest, s.p_n.z());
    if (s.v_n.head<2>().norm() < min_speed_mps) continue;
    sum_climb += s.v_n.z() / s.v_n.head<2>().norm();
    sum_nose += (s.q_nb * Vec3::UnitX()).z();
    if (++n == 500) {
      const double c = sum_climb / n, x = sum_nose / n;
      cc += c * c, nn += x * x, cn += c * x, dd += (c - x) * (c - x), ++out.windows;
      sum_climb = sum_nose = 0, n = 0;
    }
  }
  if (out.windows == 0) return out;
  out.rms_climb = std::sqrt(cc / out.windows);
  out.rms_difference = std::sqrt(dd / out.windows);
  out.correlation = cn / std::sqrt(cc * nn);
  out.max_abs_height_m = std::max(-lowest, highest);
  out.height_range_m = highest - lowest;
  return out;
}

// Physics identity: the truth's specific force, rotated to ENU with the truth attitude and
// with gravity added back, integrated twice (trapezoid) reproduces the truth position.
TEST(Walker, SpecificForceIntegratesToThePositionAtTheTruthRate) {
  const double worst = double_integration_error_m(decimate(simulate(thesis(), 1), thesis().truth_rate()));
  EXPECT_LT(worst, 0.05);  // issue 2: within 5 cm over the 38 s
  RecordProperty("max_position_error_m", std::to_string(worst));
}

// The truth's angular rate, integrated, reproduces the truth attitude.
TEST(Walker, AngularRateIntegratesToTheAttitude) {
  const Truth truth = simulate(thesis(), 1);
  Quat q = truth.samples.front().q_nb;
  double worst = 0;
  for (std::size_t i = 1; i < truth.samples.size(); ++i) {
    const auto& a = truth.samples[i - 1];
    const auto& b = truth.samples[i];
    const double dt = to_seconds(b.t_ns - a.t_ns);
    const Vec3 rot = 0.5 * dt * (a.omega_b + b.omega_b);
    if (rot.norm() > 0) q = (q * Quat(Eigen::AngleAxisd(rot.norm(), rot.normalized()))).normalized();
    worst = std::max(worst, q.angularDistance(b.q_nb));
  }
  EXPECT_LT(worst * kRadToDeg, 0.1);
}

TEST(Walker, FlatHoldTiltsByAFewDegrees) {
  const Truth truth = simulate(thesis(), 1);
  double sum_sq = 0, worst = 0;
  for (const auto& s : truth.samples) {
    const double tilt = tilt_deg(s.q_nb);
    sum_sq += tilt * tilt;
    worst = std::max(worst, tilt);
  }
  const double rms = std::sqrt(sum_sq / static_cast<double>(truth.samples.size()));
  RecordProperty("tilt_rms_deg", std::to_string(rms));
  RecordProperty("tilt_max_deg", std::to_string(worst));
  EXPECT_GT(rms, 0.3);   // a hand is not a fixture
  EXPECT_LT(worst, 6.0);  // but it holds the board roughly level
}

TEST(Walker, PassesTheSeedsPointsAndStandsStillWhenFlaggedStationary) {
  const Truth truth = simulate(thesis(), 1);
  EXPECT_NEAR((interpolate_truth(truth, from_seconds(16.0)).p_n - Vec3(10, 0, 0)).norm(), 0.0, 0.05);
  EXPECT_NEAR(interpolate_truth(truth, from_seconds(38.0)).p_n.norm(), 0.0, 0.05);
  int stationary = 0;
  for (const auto& s : truth.samples)
    if (s.stationary) {
      ++stationary;
      EXPECT_LT(s.v_n.norm(), 0.01) << to_seconds(s.t_ns);
    }
  // 1 s + 2 s + 1 s of standing, whatever the physics step (truth comes at every step)
  EXPECT_GT(stationary * thesis().physics_dt(), 3.5);
}

TEST(Walker, SameSeedSameTruthOtherSeedOtherGaitSamePath) {
  const Truth a = simulate(thesis(), 1), b = simulate(thesis(), 1), c = simulate(thesis(), 2);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  double max_diff_ab = 0, max_diff_ac = 0;
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    max_diff_ab = std::max(max_diff_ab, (a.samples[i].f_b - b.samples[i].f_b).norm());
    max_diff_ac = std::max(max_diff_ac, (a.samples[i].f_b - c.samples[i].f_b).norm());
  }
  EXPECT_EQ(max_diff_ab, 0.0);
  EXPECT_GT(max_diff_ac, 0.1);  // gait phase and hand wander differ
  EXPECT_NEAR((interpolate_truth(c, from_seconds(16.0)).p_n - Vec3(10, 0, 0)).norm(), 0.0, 0.05);
}

}  // namespace
}  // namespace navbench::sim

namespace navbench::sim {
namespace {

TEST(Trolley, BoardStaysParallelWithinTheFloorsSlope) {
  const bench::Scenario spec = bench::load_scenario("trolley_out_and_back");
  const Truth truth = simulate(spec, 1);
  double worst_tilt = 0, worst_yaw = 0;
  for (const auto& s : truth.samples) {
    worst_tilt = std::max(worst_tilt, tilt_deg(s.q_nb));
    const Vec3 x_n = s.q_nb * Vec3::UnitX();
    worst_yaw = std::max(worst_yaw, std::abs(std::atan2(x_n.y(), x_n.x())) * kRadToDeg);
  }
  RecordProperty("tilt_max_deg", std::to_string(worst_tilt));
  // a floor of 2 mrad RMS slope (0.11 deg) and 0.03 deg of wobble: under 0.6 deg; no gait,
  // so no hand tilt
  EXPECT_LT(worst_tilt, 0.6);
  EXPECT_GT(worst_tilt, 0.05);
  EXPECT_LT(worst_yaw, 0.3);
  EXPECT_NEAR((interpolate_truth(truth, from_seconds(16.0)).p_n - Vec3(10, 0, 0)).head<2>().norm(), 0.0, 0.01);
}

// The cart rides on its floor: where the floor rises the board's nose rises with its path,
// so that over each second the board's x axis and its velocity climb at the same angle
// (the wheels' shaking and the board's wobble on its mount average out); and the floor's
// height stays within the tolerance a finished floor is built to.
TEST(Trolley, RidesOnItsFloor) {
  const bench::Scenario spec = bench::load_scenario("trolley_rectangle");
  const ClimbAndNose c = climb_and_nose(simulate(spec, 2), 0.7);
  ASSERT_GT(c.windows, 100u);
  RecordProperty("climb_rms_mrad", std::to_string(c.rms_climb * 1e3));
  RecordProperty("nose_minus_climb_rms_mrad", std::to_string(c.rms_difference * 1e3));
  EXPECT_GT(c.rms_climb, 1e-3);  // the floor is not level: 2 mrad RMS
  EXPECT_LT(c.rms_climb, 4e-3);
  EXPECT_GT(c.correlation, 0.9);  // the nose follows the path
  EXPECT_LT(c.rms_difference, 0.5 * c.rms_climb);
  EXPECT_LT(c.max_abs_height_m, 0.02);  // DIN 18202 group 3: 15 mm from the mean line over 15 m
}

}  // namespace
}  // namespace navbench::sim

namespace navbench::sim {
namespace {

// Stairs with half turns: the physics identities still hold, the landings are at the
// storey heights and the truth's floor index follows them.
TEST(Stairs, ReachesEachFloorAndStaysConsistentThroughTheTurns) {
  const char* file = std::getenv("NAVBENCH_STAIRS_FILE");  // for trying physics steps by hand
  const bench::Scenario spec = file ? bench::load_scenario_file(file) : bench::load_scenario("stairs_3_floors");
  const Truth dense = simulate(spec, 1);
  for (const auto& [t, z, floor] : std::vector<std::tuple<double, double, int>>{{23.0, 3, 1}, {41.0, 6, 2}, {57.5, 9, 3}, {90.0, 3, 1}, {114.0, 0, 0}}) {
    const TruthSample s = interpolate_truth(dense, from_seconds(t));
    EXPECT_NEAR(s.p_n.z(), z, 0.05) << t;
    EXPECT_EQ(s.floor, floor) << t;
  }
  // heading after the first half turn
  const Vec3 x_n = interpolate_truth(dense, from_seconds(33.0)).q_nb * Vec3::UnitX();
  EXPECT_LT(x_n.x(), -0.99);
  // double integration of the truth at its rate reproduces the position within 5 cm per minute
  const Truth truth = decimate(dense, spec.truth_rate());
  for (const double from_s : {0.0, 55.0}) {
    Truth minute = truth;
    std::erase_if(minute.samples, [&](const TruthSample& x) { return x.t_ns < from_seconds(from_s) || x.t_ns > from_seconds(from_s + 60.0); });
    const double worst = double_integration_error_m(minute);
    RecordProperty("max_position_error_m_from_" + std::to_string(static_cast<int>(from_s)), std::to_string(worst));
    EXPECT_LT(worst, 0.05) << "the minute from " << from_s << " s";
  }
}

// Turning while walking: 60 s of the circle (a steady 4.6 deg/s turn) and of the
// rectangle's first corner keep the truth consistent, and the board faces along the route.
TEST(Route, WalkingRoundACircleAndACornerStaysConsistent) {
  for (const char* name : {"walk_circle", "walk_rectangle"}) {
    bench::Scenario spec = bench::load_scenario(name);
    spec.duration_s = std::string(name) == "walk_circle" ? 60.0 : 90.0;  // the rectangle's first corner is at 77 s
    const Truth dense = simulate(spec, 2);
    const double worst = double_integration_error_m(decimate(dense, spec.truth_rate()));
    EXPECT_LT(worst, 0.05) << name;
    const Vec3 x_n = interpolate_truth(dense, from_seconds(spec.duration_s - 1.0)).q_nb * Vec3::UnitX();
    const PathState s = LegPath(spec.path).at(spec.duration_s - 1.0);
    EXPECT_GT(x_n.head<2>().normalized().dot(s.forward_n.head<2>()), std::cos(5.0 / kRadToDeg)) << name;
  }
}

// A waypoint polygon walked without stopping: consistent truth over the first 60 s (two
// corners), and over the whole walk it passes every side and comes back to the start; it
// stands only before departing and after arriving.
TEST(Route, WalkingAWaypointPolygonStaysConsistentAndComesBack) {
  const bench::Scenario spec = bench::load_scenario("walk_waypoints");
  const Truth truth = simulate(spec, 3);
  Truth first_minute = truth;
  std::erase_if(first_minute.samples, [](const TruthSample& s) { return s.t_ns > from_seconds(60.0); });
  EXPECT_LT(double_integration_error_m(decimate(first_minute, spec.truth_rate())), 0.05);
  EXPECT_LT(rate_integration_error_deg(first_minute), 0.1);
  // the board is in the hand, 0.4 m from the walker's centre line, which is on the route
  EXPECT_LT((truth.samples.back().p_n - truth.samples.front().p_n).head<2>().norm(), 0.05);
  const LegPath path(spec.path);
  const Route& route = *path.route();
  double moving_from = 1e9, moving_to = 0;
  for (const auto& s : truth.samples)
    if (!s.stationary) {
      moving_from = std::min(moving_from, to_seconds(s.t_ns));
      moving_to = std::max(moving_to, to_seconds(s.t_ns));
    }
  EXPECT_NEAR(moving_from, spec.path.route.depart_s, 0.01);
  EXPECT_NEAR(moving_to, route.arrive_s(), 0.01);
  EXPECT_NEAR(truth.samples.back().distance_m, route.length_m(), 0.05);
}

// Two integrators, one physics: the scenario's RK4 at 10 ms and MuJoCo's Euler at a
// fortieth of that step give the same board motion.
TEST(Walker, RungeKuttaAtTenMillisecondsAgreesWithFineEuler) {
  bench::Scenario rk4 = thesis(), euler = thesis();
  rk4.integrator = "rk4";
  rk4.physics_dt_s = 0.01;
  euler.integrator = "euler";
  euler.physics_dt_s = 0.00025;
  const Truth a = simulate(rk4, 1), b = simulate(euler, 1);
  double worst_m = 0, worst_deg = 0, worst_f = 0;
  for (const auto& s : a.samples) {
    const TruthSample e = interpolate_truth(b, s.t_ns);
    worst_m = std::max(worst_m, (s.p_n - e.p_n).norm());
    worst_deg = std::max(worst_deg, s.q_nb.angularDistance(e.q_nb) * kRadToDeg);
    worst_f = std::max(worst_f, (s.f_b - e.f_b).norm());
  }
  EXPECT_LT(worst_m, 0.002);
  EXPECT_LT(worst_deg, 0.05);
  EXPECT_LT(worst_f, 0.05);  // m/s^2, against about 1 m/s^2 of gait
  RecordProperty("max_position_difference_m", std::to_string(worst_m));
}

// Step intervals while cruising: upward crossings of the vertical specific force through g,
// interpolated between samples (s).
std::vector<double> step_intervals_s(const Truth& truth, double from_s, double to_s) {
  std::vector<double> crossings, intervals;
  for (std::size_t i = 1; i < truth.samples.size(); ++i) {
    const double t0 = to_seconds(truth.samples[i - 1].t_ns), t1 = to_seconds(truth.samples[i].t_ns);
    if (t0 < from_s || t1 > to_s) continue;
    const double a = (truth.samples[i - 1].q_nb * truth.samples[i - 1].f_b).z() - truth.gravity_mps2;
    const double b = (truth.samples[i].q_nb * truth.samples[i].f_b).z() - truth.gravity_mps2;
    if (a < 0 && b >= 0) crossings.push_back(t0 + (t1 - t0) * a / (a - b));
  }
  for (std::size_t i = 1; i < crossings.size(); ++i) intervals.push_back(crossings[i] - crossings[i - 1]);
  return intervals;
}

double relative_spread(const std::vector<double>& x) {
  double mean = 0, var = 0;
  for (const double v : x) mean += v / static_cast<double>(x.size());
  for (const double v : x) var += (v - mean) * (v - mean) / static_cast<double>(x.size() - 1);
  return std::sqrt(var) / mean;
}

// Steps are not all alike: along a straight 100 m walk the step interval changes by a few
// percent (cadence_variation, 3 % RMS); switched off, every step takes the same time.
TEST(Walker, CadenceVariesFromStepToStepByAFewPercent) {
  bench::Scenario spec = bench::load_scenario("walk_straight_100m");
  const std::vector<double> varied = step_intervals_s(simulate(spec, 4), 15.0, 70.0);
  spec.walker.cadence_variation = 0.0;
  const std::vector<double> constant = step_intervals_s(simulate(spec, 4), 15.0, 70.0);
  ASSERT_GT(varied.size(), 60u);
  EXPECT_GT(relative_spread(varied), 0.01);
  EXPECT_LT(relative_spread(varied), 0.06);
  EXPECT_LT(relative_spread(constant), 0.003);
  RecordProperty("step_interval_spread", std::to_string(relative_spread(varied)));
}

double max_tilt_deg(const Truth& truth, double from_s = 0.0) {
  double worst = 0;
  for (const auto& s : truth.samples)
    if (to_seconds(s.t_ns) >= from_s) worst = std::max(worst, tilt_deg(s.q_nb));
  return worst;
}

// Issue 3's platforms, each over 60 s: consistent truth (strapdown of the 100 Hz truth
// within 5 cm), and what makes each one what it is.
TEST(Platforms, FreeHoldTiltsTheBoardByTensOfDegreesAndStaysConsistent) {
  bench::Scenario spec = bench::load_scenario("walk_figure_eight");
  spec.duration_s = 60.0;
  const Truth truth = simulate(spec, 3);
  EXPECT_GT(max_tilt_deg(truth), 20.0);
  EXPECT_LT(double_integration_error_m(decimate(truth, spec.truth_rate())), 0.05);
}

TEST(Platforms, SwingHoldPitchesTheBoardWithTheStride) {
  bench::Scenario spec = thesis();
  spec.walker.hold = Hold::kSwing;
  spec.duration_s = 14.0;
  const Truth truth = simulate(spec, 1);
  EXPECT_GT(max_tilt_deg(truth, 5.0), 20.0);
  EXPECT_LT(double_integration_error_m(decimate(truth, spec.truth_rate())), 0.05);
}

TEST(Platforms, RunnerStepsAtRunningCadenceAndStaysConsistent) {
  bench::Scenario spec = bench::load_scenario("run_rectangle");
  spec.duration_s = 60.0;
  const Truth truth = simulate(spec, 1);
  // running's harmonics need the scenario's 500 Hz truth to integrate back within 5 cm
  EXPECT_LT(double_integration_error_m(decimate(truth, spec.truth_rate())), 0.05);
  // cadence: count the upward crossings of the vertical specific force through g while cruising
  int crossings = 0;
  for (std::size_t i = 1; i < truth.samples.size(); ++i) {
    const double t = to_seconds(truth.samples[i].t_ns);
    if (t < 20.0 || t > 30.0) continue;
    const double a = (truth.samples[i - 1].q_nb * truth.samples[i - 1].f_b).z() - truth.gravity_mps2;
    const double b = (truth.samples[i].q_nb * truth.samples[i].f_b).z() - truth.gravity_mps2;
    crossings += a < 0 && b >= 0;
  }
  EXPECT_GE(crossings, 26) << "steps per 10 s";
  EXPECT_LE(crossings, 32) << "steps per 10 s";
}

TEST(Platforms, CarRollsInTheCornersAndStaysConsistent) {
  bench::Scenario spec = bench::load_scenario("car_tunnel");
  spec.duration_s = 80.0;  // the first corner is at about 55-65 s
  spec.car.road_tilt_deg = 0.0;
  const Truth truth = simulate(spec, 1);
  EXPECT_LT(double_integration_error_m(decimate(truth, spec.truth_rate())), 0.05);
  // 4 deg per g at 15^2 / 60 = 3.75 m/s^2: about 1.5 deg of roll
  EXPECT_NEAR(max_tilt_deg(truth, 40.0), 4.0 * 3.75 / 9.807, 0.4);
}

// A car on a hilly road (car.road_slope_rms_mrad): it climbs at its nose's pitch over each
// second, the body's squat and dive aside, and its truth still integrates back to itself.
TEST(Platforms, CarClimbsItsHillsAndStaysConsistent) {
  bench::Scenario spec = bench::load_scenario("car_tunnel");
  spec.duration_s = 50.0;  // the first straight
  spec.car.road_slope_rms_mrad = 20.0;
  spec.car.road_tilt_deg = 0.0;  // the road's wobble of the body, which its path does not follow
  const Truth truth = simulate(spec, 1);
  EXPECT_LT(double_integration_error_m(decimate(truth, spec.truth_rate())), 0.05);
  const ClimbAndNose c = climb_and_nose(truth, 14.0);  // cruising: no squat or dive
  ASSERT_GT(c.windows, 20u);
  RecordProperty("climb_rms_mrad", std::to_string(c.rms_climb * 1e3));
  EXPECT_GT(c.rms_climb, 5e-3);      // a grade of percents on the way
  EXPECT_GT(c.correlation, 0.9);     // the nose follows it
  EXPECT_LT(c.rms_difference / c.rms_climb, 0.3);
  EXPECT_GT(c.height_range_m, 1.0);  // hills, not ripples
}

// Issue 3: over 60 s of every new platform, hold and route the dense truth's angular rate
// integrates back to its attitude within 0.1 deg.
TEST(Platforms, AngularRateIntegratesToTheAttitudeOnEveryPlatform) {
  for (const char* name : {"walk_circle", "walk_figure_eight", "run_rectangle", "car_tunnel", "trolley_rectangle"}) {
    bench::Scenario spec = bench::load_scenario(name);
    spec.duration_s = std::min(spec.duration_s, 60.0);
    EXPECT_LT(rate_integration_error_deg(simulate(spec, 1)), 0.1) << name;
  }
}

// Issue 15: a full strapdown of the truth (its rate integrated, not its attitude) stays
// within 5 cm over 60 s on every hold and platform, at the shipped physics steps.
TEST(Platforms, FullStrapdownOfTheTruthStaysWithin5cmPerMinuteOnEveryHold) {
  struct Case { const char* scenario; Hold hold; };
  // (the swing hold at 2.5 ms: 34 cm over its first minute; its step is 1.25 ms by default)
  for (const auto& [name, hold] : std::vector<Case>{{"walk_rectangle", Hold::kFlat}, {"walk_figure_eight", Hold::kFree},
                                                    {"walk_rectangle", Hold::kSwing},
                                                    {"run_rectangle", Hold::kFlat},
                                                    {"stairs_3_floors", Hold::kFlat}, {"trolley_rectangle", Hold::kFlat},
                                                    {"car_tunnel", Hold::kFlat}}) {
    bench::Scenario spec = bench::load_scenario(name);
    spec.duration_s = std::min(spec.duration_s, 60.0);
    if (spec.platform == Platform::kWalker) spec.walker.hold = hold;
    const double worst = strapdown_error_m(simulate(spec, 2));
    EXPECT_LT(worst, 0.05) << name << " hold " << navbench::enum_name(hold);
    RecordProperty(std::string(name) + "_" + navbench::enum_name(hold) + "_m", std::to_string(worst));
  }
}

TEST(Platforms, TrolleyTurnsWithTheCartRoundTheRoom) {
  const bench::Scenario spec = bench::load_scenario("trolley_rectangle");
  const Truth truth = simulate(spec, 1);
  EXPECT_LT(max_tilt_deg(truth), 0.6);  // the floor's slope (2 mrad RMS) and the cart's wobble on it
  // after the first corner (16 m at 0.8 m/s from 3 s, 3 s standing before it, then round it)
  // the board faces north
  const Vec3 x_n = interpolate_truth(truth, from_seconds(36.0)).q_nb * Vec3::UnitX();
  EXPECT_GT(x_n.y(), 0.99);
  const TruthSample end = truth.samples.back();
  EXPECT_LT((end.p_n - truth.samples.front().p_n).head<2>().norm(), 0.05);
}

// The truth's distance travelled: the seed's 10 m out and back is 20 m, and it does not grow
// while the walker stands.
TEST(Truth, DistanceTravelledIsThePathLength) {
  const Truth truth = simulate(thesis(), 1);
  EXPECT_NEAR(truth.samples.back().distance_m, 20.0, 0.02);
  const double at_turn = interpolate_truth(truth, from_seconds(16.5)).distance_m;
  EXPECT_NEAR(at_turn, 10.0, 0.02);
  EXPECT_NEAR(interpolate_truth(truth, from_seconds(17.5)).distance_m, at_turn, 1e-9);  // standing at the reference point
}

// Thermal lag, closed form: ambient steps from 25 to 5 degC at 10 s; with a 60 s time
// constant the board is at 5 + 20 / e one time constant later.
TEST(Truth, BoardTemperatureLagsTheAmbientByItsTimeConstant) {
  bench::Scenario spec = thesis();
  spec.temperature_degC = 25.0;
  spec.thermal_time_constant_s = 60.0;
  spec.ambient = {{0.0, 25.0}, {10.0, 25.0}, {10.001, 5.0}};
  spec.duration_s = 38.0;
  const Truth truth = simulate(spec, 1);
  EXPECT_NEAR(interpolate_truth(truth, from_seconds(5.0)).temperature_degC, 25.0, 1e-9);
  EXPECT_NEAR(interpolate_truth(truth, from_seconds(38.0)).temperature_degC, 5.0 + 20.0 * std::exp(-28.0 / 60.0), 0.01);
}

TEST(Stairs, TurningNeedsAPause) {
  const auto path = std::filesystem::temp_directory_path() / "navbench_turn_no_pause.yaml";
  std::ofstream(path) << "duration_s: 30\npath:\n  ramp_s: 1\n  legs:\n    - {to: [5, 0, 0], depart_s: 1, arrive_s: 8}\n"
                         "    - {to: [0, 0, 0], yaw_deg: 180, depart_s: 8.2, arrive_s: 15}\n";
  try {
    bench::load_scenario_file(path);
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find(":6: field 'path.legs': a leg that turns"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace navbench::sim

#pragma once
// A scenario's physics, owned by the simulator: how long, which platform carries the board
// along which path, where on Earth, the board's temperature. The scenario loader
// (bench/scenario.h) reads it from the same file as the sensor settings and the user's facts;
// every key is declared once in a visit() with its unit.
#include <array>
#include <limits>
#include <utility>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "common/frames.h"
#include "common/geodetic_origin.h"
#include "sim/route.h"

namespace navbench::sim {

// One leg of a path: stand until depart_s, then move along a straight line to `to`,
// arriving (at rest) at arrive_s, with smooth speed ramps (continuous acceleration).
// The board's heading may change only while standing: a leg with yaw_deg turns the walker
// in place during the 2 s (or the whole pause, if shorter) before it departs.
struct Leg {
  Vec3 to = Vec3::Zero();  // end point of the leg, ENU (m)
  double depart_s = 0.0;   // start of motion (s)
  double arrive_s = 0.0;   // end of motion (s)
  double yaw_deg = std::numeric_limits<double>::quiet_NaN();  // heading on this leg (deg); absent: keep
  // walk the leg as a level circular arc to `to` whose direction of travel turns by this much
  // (deg, positive to the left; 0: straight), the board facing along it: a turn walked round a
  // landing rather than on the spot. The arc starts along the chord turned by half of it.
  double turn_deg = 0.0;
  template <class V> void visit(V& v) {
    v("to", to, "end point of the leg, ENU (m)");
    v("depart_s", depart_s, "time the leg starts moving (s)", 0.0, 1e7);
    v("arrive_s", arrive_s, "time the leg arrives at rest (s)", 0.0, 1e7);
    v("yaw_deg", yaw_deg, "board heading on this leg, yaw from east (deg); turned to while standing before it", -720.0, 720.0);
    v("turn_deg", turn_deg, "walk the leg as a level arc turning the direction of travel by this (deg, + left; 0: straight); the board faces along it", -359.0, 359.0);
  }
};

struct PathSpec {
  Vec3 start = Vec3::Zero();  // board position at t = 0, ENU (m)
  double yaw_deg = 0.0;       // board heading, ENU yaw from east, counter-clockwise (deg)
  double ramp_s = 1.5;        // duration of each speed ramp (s)
  std::vector<Leg> legs;      // in time order
  RouteSpec route;            // instead of legs: a closed route walked without stopping
  template <class V> void visit(V& v) {
    v("start", start, "board position at t = 0, ENU (m)");
    v("yaw_deg", yaw_deg, "board heading: yaw from east, counter-clockwise (deg); kept on every leg; a route's initial direction", -360.0, 360.0);
    v("ramp_s", ramp_s, "duration of each speed ramp (s)", 0.05, 60.0);
    v("legs", legs, "legs in time order");
    v("route", route, "a closed route (rectangle, circle, figure-eight) instead of legs; the board faces along it");
  }
};

// How a hand holds the board.
enum class Hold {
  kFlat,   // level, with a slow wander of tilt_wander_deg
  kFree,   // turned and tilted by tens of degrees (free_tilt_deg, free_yaw_deg), as a person looking at a phone
  kSwing,  // the arm swings it forward and back once per stride (swing_deg, swing_m)
};
constexpr std::array<std::pair<const char*, Hold>, 3> enum_names(Hold) {
  return {{{"flat", Hold::kFlat}, {"free", Hold::kFree}, {"swing", Hold::kSwing}}};
}

// What carries the board (one file each: sim/pedestrian.h for the walker and the runner,
// sim/trolley.h, sim/car.h).
enum class Platform { kWalker, kRunner, kTrolley, kCar };
constexpr std::array<std::pair<const char*, Platform>, 4> enum_names(Platform) {
  return {{{"walker", Platform::kWalker}, {"runner", Platform::kRunner}, {"trolley", Platform::kTrolley}, {"car", Platform::kCar}}};
}

// The walker: a torso tracking the path with gait oscillations, the board in the hand on a
// compliant wrist (torso accelerations tilt it; a hand holds it level on average).
struct WalkerSpec {
  double leg_length_m = 0.9;          // scales the cadence: f = 2.2 Hz (v / 1.6 m/s)^0.46 sqrt(0.9 m / leg) (m)
  double cadence_jitter = 0.03;       // per-run relative spread of the cadence (1 sigma)
  double cadence_variation = 0.03;    // RMS relative change of the cadence along the walk, 0.1-1 Hz (1)
  double bob_m = 0.016;               // vertical bob amplitude at 1.3 m/s, once per step (m): 0.23 g at 1.9 Hz
  double sway_m = 0.02;               // lateral sway amplitude, once per stride (m)
  double surge_m = 0.015;             // forward surge amplitude, once per step (m)
  double harmonic2_rel = 0.06;        // vertical displacement at twice the step frequency, relative to the bob (1)
  double harmonic3_rel = 0.02;        // vertical displacement at three times the step frequency, relative to the bob (1)
  double heel_strike_g = 0.2;         // peak upward acceleration of the heel-strike transient at the torso, at 1.3 m/s (g)
  double heel_strike_s = 0.03;        // time constant of the heel-strike transient (s)
  double stance_fraction = 0.6;       // runner: fraction of each step with a foot on the ground; the rest is flight (1)
  double tilt_wander_deg = 1.0;       // slow roll/pitch wander of the hand, RMS per axis (deg)
  double yaw_wander_deg = 0.5;        // slow yaw wander of the hand, RMS (deg)
  double wrist_natural_hz = 6.0;      // natural frequency of the compliant wrist (Hz)
  double wrist_damping_ratio = 0.7;   // damping ratio of the wrist (1)
  double board_mass_kg = 0.15;        // board mass (kg)
  double board_lever_m = 0.04;        // wrist-to-board-centre distance (m)
  double vibration_rms_mps2 = 0.0;    // vertical vibration of the carrier while moving, 8-20 Hz (m/s^2 RMS)
  double still_until_s = 0.0;         // the board rests until then; the hand's wander fades in over 2 s (s)
  Hold hold = Hold::kFlat;            // how the hand holds the board
  double free_tilt_deg = 20.0;        // free hold: roll/pitch wander, RMS per axis (deg)
  double free_yaw_deg = 25.0;         // free hold: yaw wander, RMS (deg)
  double swing_deg = 30.0;            // swing hold: pitch amplitude of the arm swing, once per stride (deg)
  double swing_m = 0.25;              // swing hold: forward-backward amplitude of the hand (m)
  template <class V> void visit(V& v) {
    v("hold", hold, "how the board is held: level, turned and tilted freely, or swung with the arm");
    v("free_tilt_deg", free_tilt_deg, "free hold: roll/pitch wander, RMS per axis (deg)", 0.0, 80.0);
    v("free_yaw_deg", free_yaw_deg, "free hold: yaw wander, RMS (deg)", 0.0, 90.0);
    v("swing_deg", swing_deg, "swing hold: pitch amplitude of the arm swing (deg)", 0.0, 90.0);
    v("swing_m", swing_m, "swing hold: forward-backward amplitude of the hand (m)", 0.0, 0.6);
    v("leg_length_m", leg_length_m, "leg length; walking cadence f = 2.2 Hz (v / 1.6 m/s)^0.46 sqrt(0.9 m / leg) (m)", 0.3, 1.5);
    v("cadence_jitter", cadence_jitter, "per-run relative spread of the cadence (1 sigma)", 0.0, 0.3);
    v("cadence_variation", cadence_variation, "RMS relative change of the cadence along the walk, 0.1-1 Hz (1)", 0.0, 0.2);
    v("bob_m", bob_m, "vertical bob amplitude at 1.3 m/s, once per step (m)", 0.0, 0.2);
    v("sway_m", sway_m, "lateral sway amplitude, once per stride (m)", 0.0, 0.2);
    v("surge_m", surge_m, "forward surge amplitude, once per step (m)", 0.0, 0.2);
    v("harmonic2_rel", harmonic2_rel, "vertical displacement at twice the step frequency, relative to the bob (1)", 0.0, 1.0);
    v("harmonic3_rel", harmonic3_rel, "vertical displacement at three times the step frequency, relative to the bob (1)", 0.0, 1.0);
    v("heel_strike_g", heel_strike_g, "peak upward acceleration of the heel-strike transient at the torso, at 1.3 m/s (g)", 0.0, 5.0);
    v("heel_strike_s", heel_strike_s, "time constant of the heel-strike transient (s)", 0.002, 0.1);
    v("stance_fraction", stance_fraction, "runner: fraction of each step with a foot on the ground, the rest flight (1)", 0.3, 1.0);
    v("tilt_wander_deg", tilt_wander_deg, "slow roll/pitch wander of the hand, RMS per axis (deg)", 0.0, 45.0);
    v("yaw_wander_deg", yaw_wander_deg, "slow yaw wander of the hand, RMS (deg)", 0.0, 45.0);
    v("wrist_natural_hz", wrist_natural_hz, "natural frequency of the compliant wrist (Hz)", 0.5, 50.0);
    v("wrist_damping_ratio", wrist_damping_ratio, "damping ratio of the wrist (1)", 0.05, 5.0);
    v("board_mass_kg", board_mass_kg, "board mass (kg)", 0.01, 5.0);
    v("board_lever_m", board_lever_m, "wrist-to-board-centre distance (m)", 0.0, 0.3);
    v("vibration_rms_mps2", vibration_rms_mps2, "vertical vibration while moving, 8-20 Hz (m/s^2 RMS)", 0.0, 20.0);
    v("still_until_s", still_until_s, "board at rest until then (a static start); the hand's wander fades in over 2 s (s)", 0.0, 1e6);
  }
};

// A car: the board in a holder on the dashboard (the trolley's stiff mount), the body rolling
// and pitching on its suspension with the lateral and longitudinal acceleration, and the
// road shaking it.
struct CarSpec {
  double body_tilt_deg_per_g = 4.0;   // roll per g lateral, pitch per g longitudinal (deg/g)
  double road_tilt_deg = 0.3;         // slow pitch/roll of the road surface, RMS per axis (deg)
  // hills: the road's grade, RMS along any horizontal axis, over undulations of these
  // wavelengths (sim/floor_surface.h; the car rises and pitches with it). 0: a level road
  double road_slope_rms_mrad = 0.0;       // (mrad; 10 is a 1 % grade)
  double road_wavelength_min_m = 200.0;   // (m)
  double road_wavelength_max_m = 1000.0;  // (m)
  double vibration_rms_mps2 = 0.8;    // vertical road vibration while moving, 8-20 Hz (m/s^2 RMS)
  double mount_natural_hz = 15.0;     // natural frequency of the holder (Hz)
  template <class V> void visit(V& v) {
    v("body_tilt_deg_per_g", body_tilt_deg_per_g, "body roll/pitch per g of lateral/longitudinal acceleration (deg/g)", 0.0, 20.0);
    v("road_tilt_deg", road_tilt_deg, "slow roll/pitch of the road, RMS per axis (deg)", 0.0, 10.0);
    v("road_slope_rms_mrad", road_slope_rms_mrad, "the road's grade, RMS along any horizontal axis (mrad); 0: level", 0.0, 200.0);
    v("road_wavelength_min_m", road_wavelength_min_m, "shortest undulation of the road's grade (m)", 1.0, 1e5);
    v("road_wavelength_max_m", road_wavelength_max_m, "longest undulation of the road's grade (m)", 1.0, 1e5);
    v("vibration_rms_mps2", vibration_rms_mps2, "vertical road vibration while moving, 8-20 Hz (m/s^2 RMS)", 0.0, 20.0);
    v("mount_natural_hz", mount_natural_hz, "natural frequency of the holder (Hz)", 1.0, 100.0);
  }
};

// The serving trolley: the board fixed flat on a cart pushed along the path. The cart rides
// on a floor built to tolerance, not level (sim/floor_surface.h: it pitches and rolls with the
// slope and rises and falls with it), wobbles a little on it, and the wheels shake it while it
// rolls. Simulated with the walker's model: no gait, a stiff mount instead of a wrist.
struct TrolleySpec {
  double floor_tilt_deg = 0.03;       // low-frequency roll/pitch wobble of the cart on the floor, RMS per axis (deg)
  // the floor's slope, RMS along any horizontal axis: DIN 18202 group 3 (finished floors)
  // allows 4 mm under a 1 m straightedge and 10 mm under a 4 m one; 2 mrad over 1.5-8 m uses
  // about half of that (docs/realism.md, "The trolley's floor")
  double floor_slope_rms_mrad = 2.0;  // (mrad); 0: a level floor
  double floor_wavelength_min_m = 1.5;  // shortest undulation of the floor (m)
  double floor_wavelength_max_m = 8.0;  // longest undulation of the floor (m)
  double heading_wander_deg = 0.05;   // slow heading wander of the pushed cart, RMS (deg)
  double vibration_rms_mps2 = 0.3;    // vertical wheel vibration while rolling, 8-20 Hz (m/s^2 RMS)
  double mount_natural_hz = 25.0;     // natural frequency of the board's mount (Hz)
  template <class V> void visit(V& v) {
    v("floor_tilt_deg", floor_tilt_deg, "low-frequency roll/pitch wobble of the cart on the floor, RMS per axis (deg)", 0.0, 10.0);
    v("floor_slope_rms_mrad", floor_slope_rms_mrad, "RMS slope of the floor along any horizontal axis (mrad); 0: level", 0.0, 100.0);
    v("floor_wavelength_min_m", floor_wavelength_min_m, "shortest undulation of the floor (m)", 0.1, 1000.0);
    v("floor_wavelength_max_m", floor_wavelength_max_m, "longest undulation of the floor (m)", 0.1, 1000.0);
    v("heading_wander_deg", heading_wander_deg, "slow heading wander, RMS (deg)", 0.0, 10.0);
    v("vibration_rms_mps2", vibration_rms_mps2, "vertical wheel vibration while rolling, 8-20 Hz (m/s^2 RMS)", 0.0, 20.0);
    v("mount_natural_hz", mount_natural_hz, "natural frequency of the board mount (Hz)", 1.0, 50.0);
  }
};

// One point of the ambient temperature profile (linear in between, held at the ends).
struct AmbientPoint {
  double t_s = 0.0;      // (s)
  double degC = 20.0;    // ambient temperature (degC)
  template <class V> void visit(V& v) {
    v("t_s", t_s, "time (s)", 0.0, 1e7);
    v("degC", degC, "ambient temperature (degC)", -60.0, 100.0);
  }
};

struct PhysicsSpec {
  std::string file;               // where it was loaded from (for messages)
  double duration_s = 60.0;       // length of the recording (s)
  double physics_dt_s = 0.0;      // physics step (s); 0: physics_dt() chooses by hold
  std::string integrator = "rk4"; // rk4 (own loop, controller at every stage) | euler (MuJoCo's mj_step)
  double truth_rate_hz = 0.0;     // rate of truth.csv (Hz); 0: truth_rate() chooses by platform
  // The rate truth.csv is written at (Hz): as set, or by platform. Heel strikes have content a
  // 100 Hz truth would not integrate back within 5 cm a minute (9-50 cm), running's harmonics
  // need 500 Hz (11 cm over 60 s at 100 Hz); trolleys and cars are smooth at 100 Hz.
  double truth_rate() const {
    if (truth_rate_hz > 0) return truth_rate_hz;
    return platform == Platform::kWalker ? 200.0 : platform == Platform::kRunner ? 500.0 : 100.0;
  }
  // The physics step (s): as set, or by hold. RK4 at 2.5 ms keeps a full strapdown of the
  // truth within 5 cm per minute with heel strikes; the swing hold's arm (a 30 deg pitch once a
  // stride, a quarter metre fore and aft) leaves 34 cm a minute there and 2 cm at 1.25 ms.
  double physics_dt() const {
    if (physics_dt_s > 0) return physics_dt_s;
    const bool on_foot = platform == Platform::kWalker || platform == Platform::kRunner;
    return on_foot && walker.hold == Hold::kSwing ? 0.00125 : 0.0025;
  }
  Platform platform = Platform::kWalker;  // what carries the board
  double temperature_degC = 25.88;  // board temperature at the start (degC)
  std::vector<AmbientPoint> ambient;  // ambient profile the board follows with a first-order lag; empty: constant
  double thermal_time_constant_s = 300.0;  // the board's thermal time constant (s)
  GeodeticOrigin origin;
  PathSpec path;
  WalkerSpec walker;
  TrolleySpec trolley;
  CarSpec car;
  double floor_height_m = 3.0;    // storey height: truth's floor index is round((z - z0) / this) (m)

  template <class V> void visit(V& v) {
    v("duration_s", duration_s, "length of the recording (s)", 0.1, 1e6);
    v("physics_dt_s", physics_dt_s, "physics step (s); 0 (default): 2.5 ms, 1.25 ms for the swing hold", 0.0, 0.01);
    v("integrator", integrator, "rk4 (fourth order, controller at every stage) | euler (MuJoCo's mj_step)");
    v("truth_rate_hz", truth_rate_hz, "rate of truth.csv (Hz); 0 (default): 200 for walkers, 500 for runners, 100 for trolleys and cars", 0.0, 10000.0);
    v("platform", platform, "what carries the board (sim/pedestrian.h, sim/trolley.h, sim/car.h)");
    v("temperature_degC", temperature_degC, "board temperature at the start (degC)", -40.0, 85.0);
    v("ambient", ambient, "ambient temperature profile [{t_s, degC}]: the board follows it with a first-order lag");
    v("thermal_time_constant_s", thermal_time_constant_s, "the board's thermal time constant (s)", 1.0, 1e6);
    v("origin", origin, "geodetic origin of the ENU frame");
    v("path", path, "where the board goes");
    v("walker", walker, "walker platform parameters");
    v("trolley", trolley, "trolley platform parameters");
    v("car", car, "car platform parameters");
    v("floor_height_m", floor_height_m, "storey height for the truth's floor index (m)", 1.0, 20.0);
  }
};

// Checks what the declaration's ranges cannot (platform and hold names, leg and route
// timing, ambient times); errors name the file, line and key. root: the scenario file's YAML.
// The most truth a simulation may hold in memory at its physics step (GB): 8 GB, a third of
// the 24 GB machines the bench runs on, is 10.5 hours at the 5 ms step with room to spare.
inline constexpr double kMaxTruthMemoryGb = 8.0;

void validate_physics(const PhysicsSpec& physics, const YAML::Node& root);

}  // namespace navbench::sim

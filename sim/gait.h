#pragma once
// Gait of a walking or running person: the torso's vertical motion, forward surge once per
// step and lateral sway once per stride, scaled by the walking intensity (speed / cruise
// speed) so they fade in and out with the speed ramps.
//
// Walking: the vertical displacement is the bob at the step frequency with its second and
// third harmonics (in phase at the low point, so the acceleration peaks sharply at loading
// and is flat in mid-stance, the shape measured at the trunk), plus a heel-strike transient
// at each foot contact: x(tau) = A (tau / T0)^4 exp(-tau / T0) after contact, whose
// acceleration rises smoothly from zero to heel_strike_g at 0.93 T0 and rings out in a few
// T0 (T0 = 30 ms: a transient of about 80 ms, content to about 10 Hz: the sharp strike at the
// foot, 10-20 ms, reaches the hand smoothed by the body and the arm).
// Running: each step is a stance, where the leg pushes the body up with a half-sine force,
// and a flight, where the body falls freely (specific force zero): a(tau) = A sin(pi tau /
// Tc) - g in stance (A = pi g T / (2 Tc), so the mean is zero), -g in flight, integrated in
// closed form to a periodic height with zero mean; the fore-aft surge is braking then
// propulsion within each stance (-sin over the stance) and nothing in flight, so that in
// flight the specific force is zero, as a ballistic body's is; a foot-strike transient as
// walking's.
//
// Stairs: a leg that climbs (or descends) more than 0.15 m per metre is a flight of steps of
// rise 0.15-0.19 m (the count that makes the rise nearest 0.17 m): the height goes up in
// discrete steps, each rising over the first three quarters of a gait step (a quintic, so
// the acceleration is continuous), and the gait's step phase follows the steps taken, so
// that every foot contact lands on a tread.
//
// Cadence follows speed as people walk: f = 2.2 Hz (v / 1.6 m/s)^0.46, 1.6 Hz at 0.8 m/s
// and 2.2 Hz at 1.6 m/s (the range normal walkers cover), scaled by sqrt(0.9 m / leg
// length); a per-run jitter, and a change along the walk of a few percent (a slow random
// wander, 0.1-1 Hz), so that steps are not all alike and a step-length model has something
// to learn.
#include <cstddef>
#include <vector>

#include "common/frames.h"
#include "common/random_stream.h"
#include "sim/kinematics.h"
#include "sim/path.h"
#include "sim/physics_spec.h"
#include "sim/wander.h"

namespace navbench::sim {

struct GaitOffset {
  Kin forward, lateral, up;  // offsets in the walking frame (m)
};

class Gait {
 public:
  // running: running cadence (2.6-3.2 Hz) instead of walking
  Gait(const WalkerSpec& spec, bool running, const LegPath& path, RandomStream& rng);
  GaitOffset at(double t_s, const PathState& state) const;
  // sin of the stride phase (once per two steps), faded with the speed: the arm swing (1)
  Kin stride(double t_s, const PathState& state) const;
  double cadence_hz(int leg) const { return cadence_hz_[static_cast<std::size_t>(leg)]; }

 private:
  // the step phase (rad) with its rates: the leg's cadence, varied by the wander
  Kin phase(double t_s, const PathState& state) const;
  bool on_stairs(const PathState& state) const;
  Kin stair_height(const PathState& state) const;
  Kin stair_progress(const PathState& state) const;  // steps taken on the flight, with rates
  Kin walking_height(const Kin& theta, double scale) const;
  Kin running_height(const Kin& theta, std::size_t leg) const;
  Kin running_surge(const Kin& theta, std::size_t leg) const;  // per unit braking peak (m per m/s^2)
  Kin foot_strike(const Kin& theta, std::size_t leg, double scale) const;

 public:
  // a runner's vertical profile over one step of one leg's cadence (header)
  struct RunStep {
    double period_s = 0, stance_s = 0, push_mps2 = 0, v0_mps = 0, z0_m = 0;
    double x0_m = 0, surge_v0_mps = 0;  // the fore-aft profile's constants (zero mean, periodic)
    void at(double tau, double& z, double& v, double& a) const;
    // fore-aft, per unit braking peak: -sin(2 pi tau / Tc) in stance, nothing in flight
    void surge_at(double tau, double& x, double& v, double& a) const;
  };

 private:
  WalkerSpec spec_;
  bool running_ = false;
  std::vector<RunStep> run_steps_;
  std::vector<double> stair_steps_;  // steps on each leg's flight; 0 when the leg is not one
  Wander variation_;                 // relative change of the cadence (1)
  std::vector<double> cadence_hz_;   // step frequency per leg (Hz)
  std::vector<double> leg_phase_;    // step phase at the start of each leg's interval (rad)
  std::vector<double> leg_start_s_;
  std::vector<double> leg_variation_;  // the variation's integral at each leg's start (s)
};

}  // namespace navbench::sim

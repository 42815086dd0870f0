#pragma once
// Gait of a walking person: vertical bob and forward surge once per step, lateral sway once
// per stride, scaled by the walking intensity (speed / cruise speed) so they fade in and out
// with the speed ramps. Cadence follows speed (step length ~ sqrt(leg length * speed)) with a
// per-run jitter, and changes along the walk by a few percent (a slow random wander, 0.1-1
// Hz), so that steps are not all alike and a step-length model has something to learn.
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
  Kin phase(double t_s, std::size_t leg) const;
  WalkerSpec spec_;
  Wander variation_;                 // relative change of the cadence (1)
  std::vector<double> cadence_hz_;   // step frequency per leg (Hz)
  std::vector<double> leg_phase_;    // step phase at the start of each leg's interval (rad)
  std::vector<double> leg_start_s_;
  std::vector<double> leg_variation_;  // the variation's integral at each leg's start (s)
};

}  // namespace navbench::sim

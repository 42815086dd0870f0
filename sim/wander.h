#pragma once
// A slow random wander (how a hand drifts while holding a board level): a sum of three
// sinusoids with random frequencies and phases, so its derivatives are exact and smooth.
#include <array>

#include "common/random_stream.h"
#include "sim/kinematics.h"

namespace navbench::sim {

class Wander {
 public:
  // rms: RMS of the signal (any unit); frequencies drawn in [f_min_hz, f_max_hz].
  Wander(double rms, double f_min_hz, double f_max_hz, RandomStream& rng);
  Wander() = default;  // zero everywhere
  Kin at(double t_s) const;
  // The integral from 0 to t, with the signal and its rate as derivatives (unit * s, unit, unit/s).
  Kin integral(double t_s) const;

 private:
  struct Term {
    double amplitude, omega, phase;
    double cos_phase;  // cos(phase), for the integral
  };
  std::array<Term, 3> terms_{};
};

}  // namespace navbench::sim

#include "sim/wander.h"

#include <cmath>
#include <numbers>

namespace navbench::sim {

Wander::Wander(double rms, double f_min_hz, double f_max_hz, RandomStream& rng) {
  // three equal sinusoids of amplitude a have RMS a * sqrt(3/2)
  const double amplitude = rms / std::sqrt(1.5);
  for (auto& term : terms_) {
    term.amplitude = amplitude;
    term.omega = 2.0 * std::numbers::pi * rng.uniform(f_min_hz, f_max_hz);
    term.phase = rng.uniform(0.0, 2.0 * std::numbers::pi);
    term.cos_phase = std::cos(term.phase);
  }
}

Kin Wander::at(double t) const {
  Kin sum;
  if (terms_.front().amplitude == 0.0) return sum;  // switched off (a walker has no floor vibration)
  for (const auto& term : terms_) sum = sum + sin_kin(term.omega * t + term.phase, term.omega) * term.amplitude;
  return sum;
}

Kin Wander::integral(double t) const {
  Kin sum;
  if (terms_.front().amplitude == 0.0) return sum;
  for (const auto& term : terms_) {
    // integral of a sin(w t + phi) = a (cos phi - cos(w t + phi)) / w
    const double x = term.omega * t + term.phase, s = std::sin(x), c = std::cos(x);
    sum = sum + Kin{term.amplitude * (term.cos_phase - c) / term.omega, term.amplitude * s, term.amplitude * term.omega * c};
  }
  return sum;
}

}  // namespace navbench::sim

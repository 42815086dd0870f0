#pragma once
// Overlapping Allan deviation of a rate signal and the IEEE Std 952 noise terms fitted to it:
//   AVAR(tau) = N^2 / tau + (2 ln 2 / pi) B^2 + K^2 tau / 3
// with N the white noise density (angle/velocity random walk, unit/sqrt(Hz)), B the bias
// instability (flicker; the ADEV floor is 0.664 B) and K the rate random walk (unit/sqrt(s)).
// The model is linear in (N^2, B^2, K^2): weighted least squares over every tau, each point
// weighted by the inverse of its relative uncertainty (about 1 / sqrt(clusters)), with any
// negative term dropped and the rest refitted.
#include <vector>

namespace navbench::bench {

struct AllanPoint {
  double tau_s = 0.0;     // averaging time (s)
  double adev = 0.0;      // Allan deviation (unit of the signal)
  double clusters = 0.0;  // independent clusters behind it (N / m)
};

// Taus from dt to a third of the record, about ten per decade.
std::vector<AllanPoint> overlapping_allan(const std::vector<double>& rate, double dt_s);

struct AllanFit {
  double white = 0.0;              // N (unit/sqrt(Hz))
  double bias_instability = 0.0;   // B (unit)
  double random_walk = 0.0;        // K (unit/sqrt(s))
  double model_adev(double tau_s) const;
};
AllanFit fit_allan(const std::vector<AllanPoint>& points);

}  // namespace navbench::bench

#pragma once
// A scalar signal with its first two time derivatives, so that references built from
// products and sums keep exact, continuous accelerations (the physics needs them).
#include <cmath>

namespace navbench::sim {

struct Kin {
  double p = 0.0;  // value
  double v = 0.0;  // first derivative (per s)
  double a = 0.0;  // second derivative (per s^2)

  Kin operator+(const Kin& o) const { return {p + o.p, v + o.v, a + o.a}; }
  Kin operator-(const Kin& o) const { return {p - o.p, v - o.v, a - o.a}; }
  Kin operator*(double s) const { return {p * s, v * s, a * s}; }
};

// Product rule up to the second derivative.
inline Kin operator*(const Kin& f, const Kin& g) {
  return {f.p * g.p, f.v * g.p + f.p * g.v, f.a * g.p + 2.0 * f.v * g.v + f.p * g.a};
}

// sin/cos of a phase that advances at a constant rate omega (rad/s).
inline Kin sin_kin(double phase, double omega) {
  return {std::sin(phase), omega * std::cos(phase), -omega * omega * std::sin(phase)};
}
inline Kin cos_kin(double phase, double omega) {
  return {std::cos(phase), -omega * std::sin(phase), -omega * omega * std::cos(phase)};
}

}  // namespace navbench::sim

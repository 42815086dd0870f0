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

// The quintic smoothstep S(u) = 10u^3 - 15u^4 + 6u^5 on [0, 1], its derivatives and its
// integral: speed ramps with continuous acceleration.
inline double smooth(double u) { return u * u * u * (10 + u * (-15 + 6 * u)); }
inline double smooth_d1(double u) { return 30 * u * u * (1 - u) * (1 - u); }
inline double smooth_d2(double u) { return 60 * u * (1 - u) * (1 - 2 * u); }
inline double smooth_int(double u) { return u * u * u * u * (2.5 + u * (-3 + u)); }

// Distance along a run that departs at rest at t0, ramps to cruise speed vc in ramp_s,
// cruises, and ramps down to rest at t1, covering length_m (t1 - t0 = length / vc + ramp).
// intensity: speed / vc with its derivatives.
inline Kin ramped_distance(double t, double t0, double t1, double ramp_s, double vc, double length_m, Kin* intensity = nullptr) {
  Kin d, g;
  if (t <= t0) {
    d = {0.0, 0.0, 0.0};
  } else if (t >= t1) {
    d = {length_m, 0.0, 0.0};
  } else if (t < t0 + ramp_s) {
    const double u = (t - t0) / ramp_s;
    d = {vc * ramp_s * smooth_int(u), vc * smooth(u), vc * smooth_d1(u) / ramp_s};
    g = {smooth(u), smooth_d1(u) / ramp_s, smooth_d2(u) / (ramp_s * ramp_s)};
  } else if (t > t1 - ramp_s) {
    const double u = (t1 - t) / ramp_s;
    d = {length_m - vc * ramp_s * smooth_int(u), vc * smooth(u), -vc * smooth_d1(u) / ramp_s};
    g = {smooth(u), -smooth_d1(u) / ramp_s, smooth_d2(u) / (ramp_s * ramp_s)};
  } else {
    d = {vc * ramp_s * 0.5 + vc * (t - t0 - ramp_s), vc, 0.0};
    g = {1.0, 0.0, 0.0};
  }
  if (intensity) *intensity = g;
  return d;
}

// sin/cos of a phase that advances at a constant rate omega (rad/s).
inline Kin sin_kin(double phase, double omega) {
  return {std::sin(phase), omega * std::cos(phase), -omega * omega * std::sin(phase)};
}
inline Kin cos_kin(double phase, double omega) {
  return {std::cos(phase), -omega * std::sin(phase), -omega * omega * std::cos(phase)};
}
// sin and cos of a phase theta(t) with its rates: (sin theta)'' = theta'' cos - theta'^2 sin.
inline void sin_cos_kin(const Kin& theta, Kin& sine, Kin& cosine) {
  const double s = std::sin(theta.p), c = std::cos(theta.p), w2 = theta.v * theta.v;
  sine = {s, theta.v * c, theta.a * c - w2 * s};
  cosine = {c, -theta.v * s, -theta.a * s - w2 * c};
}

}  // namespace navbench::sim

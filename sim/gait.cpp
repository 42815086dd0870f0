#include "sim/gait.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace navbench::sim {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kReferenceSpeed_mps = 1.3;  // speed the amplitudes refer to
constexpr double kGravity_mps2 = 9.80665;
constexpr double kStrikeBeforeLow_rad = 0.4;  // the foot lands this much step phase before the body's low point
constexpr double kStairRise_m = 0.17;        // the rise a flight's step count aims at (building codes: 0.15-0.19 m)
constexpr double kMinStairSlope = 0.15;      // a leg steeper than this (rise per horizontal metre) is a flight
constexpr double kMinFlightRise_m = 0.3;     // and climbs at least this much
constexpr double kStepRiseFraction = 0.75;   // a stair step rises over this part of a gait step

double walking_cadence_hz(double speed_mps, double leg_length_m) {
  const double v = std::max(speed_mps, 0.3);
  return std::clamp(2.2 * std::pow(v / 1.6, 0.46) * std::sqrt(0.9 / leg_length_m), 1.0, 2.6);
}

// Running: 2.6-3.2 Hz at 2.5-5 m/s (DESIGN.md); the step length follows the walking law
// (1.1 m at 3 m/s for a 0.9 m leg: 2.7 Hz, 163 steps per minute).
double running_cadence_hz(double speed_mps, double leg_length_m) {
  if (speed_mps <= 0.5) return 2.8;
  const double step_length_m = 0.666 * std::sqrt(leg_length_m * speed_mps);
  return std::clamp(speed_mps / step_length_m, 2.5, 3.4);
}

// f(theta(t)) from f and its derivatives in theta: the chain rule to the second derivative.
Kin of_phase(double f, double df, double d2f, const Kin& theta) { return {f, df * theta.v, d2f * theta.v * theta.v + df * theta.a}; }

// theta wrapped to [0, 2 pi) after the origin `at`
double phase_after(double theta, double at) {
  const double u = std::fmod(theta - at, kTwoPi);
  return u < 0 ? u + kTwoPi : u;
}

}  // namespace

void Gait::RunStep::at(double tau, double& z, double& v, double& a) const {
  const double wc = std::numbers::pi / stance_s, b = push_mps2 / wc, g = kGravity_mps2;
  if (tau <= stance_s) {
    a = push_mps2 * std::sin(wc * tau) - g;
    v = v0_mps + b * (1.0 - std::cos(wc * tau)) - g * tau;
    z = z0_m + v0_mps * tau + b * (tau - std::sin(wc * tau) / wc) - 0.5 * g * tau * tau;
    return;
  }
  const double vc = v0_mps + 2.0 * b - g * stance_s;
  const double zc = z0_m + v0_mps * stance_s + b * stance_s - 0.5 * g * stance_s * stance_s;
  const double s = tau - stance_s;
  a = -g;
  v = vc - g * s;
  z = zc + vc * s - 0.5 * g * s * s;
}

void Gait::RunStep::surge_at(double tau, double& x, double& v, double& a) const {
  const double w = kTwoPi / stance_s, c = 1.0 / w;  // -sin(w tau): velocity c (cos - 1), position c (sin / w - tau)
  if (tau <= stance_s) {
    a = -std::sin(w * tau);
    v = surge_v0_mps + c * (std::cos(w * tau) - 1.0);
    x = x0_m + surge_v0_mps * tau + c * (std::sin(w * tau) / w - tau);
    return;
  }
  a = 0.0;
  v = surge_v0_mps;
  x = x0_m + surge_v0_mps * tau - c * stance_s;
}

Gait::Gait(const WalkerSpec& spec, bool running, const LegPath& path, RandomStream& rng)
    : spec_(spec), running_(running) {
  double phase = rng.uniform(0.0, kTwoPi);
  for (int leg = 0; leg < path.leg_count(); ++leg) {
    double f = (running ? running_cadence_hz(path.cruise_speed(leg), spec.leg_length_m)
                             : walking_cadence_hz(path.cruise_speed(leg), spec.leg_length_m)) *
               (1.0 + spec.cadence_jitter * rng.normal());
    const double rise = std::abs(path.rise(leg));
    const bool flight = rise >= kMinFlightRise_m && rise > kMinStairSlope * path.run(leg);
    stair_steps_.push_back(flight ? std::max(1.0, std::round(rise / kStairRise_m)) : 0.0);
    // on a flight the steps set the cadence: their count over the time it takes
    if (flight) f = stair_steps_.back() / std::max(path.arrive(leg) - path.depart(leg), 1e-3);
    cadence_hz_.push_back(f);
    leg_phase_.push_back(phase);
    leg_start_s_.push_back(path.interval_start(leg));
    if (leg + 1 < path.leg_count()) phase += kTwoPi * f * (path.interval_start(leg + 1) - path.interval_start(leg));
  }
  // drawn after the legs' draws, so that those stay what they were
  variation_ = Wander(spec.cadence_variation, 0.1, 1.0, rng);
  if (running)
    for (const double f : cadence_hz_) {
      // periodic with zero mean velocity (v0) and zero mean height (z0)
      RunStep r;
      r.period_s = 1.0 / f;
      r.stance_s = spec.stance_fraction * r.period_s;
      r.push_mps2 = std::numbers::pi * kGravity_mps2 * r.period_s / (2.0 * r.stance_s);
      const double b = r.push_mps2 * r.stance_s / std::numbers::pi, flight = r.period_s - r.stance_s;
      r.v0_mps = (0.5 * kGravity_mps2 * r.period_s * r.period_s - b * (r.stance_s + 2.0 * flight)) / r.period_s;
      constexpr int kN = 2000;
      double mean = 0.0, z = 0, v = 0, a = 0;
      for (int k = 0; k < kN; ++k) {
        r.at((k + 0.5) * r.period_s / kN, z, v, a);
        mean += z / kN;
      }
      r.z0_m = -mean;
      // fore-aft: the mean velocity over a step zero (c Tc = v0 T), then the mean position
      r.surge_v0_mps = r.stance_s / kTwoPi * r.stance_s / r.period_s;
      mean = 0.0;
      for (int k = 0; k < kN; ++k) {
        r.surge_at((k + 0.5) * r.period_s / kN, z, v, a);
        mean += z / kN;
      }
      r.x0_m = -mean;
      run_steps_.push_back(r);
    }
  for (const double start : leg_start_s_) leg_variation_.push_back(variation_.integral(start).p);
}

bool Gait::on_stairs(const PathState& state) const {
  return state.leg >= 0 && stair_steps_[static_cast<std::size_t>(state.leg)] > 0 && state.leg_length_m > 0;
}

Kin Gait::stair_progress(const PathState& state) const {
  const double per_m = stair_steps_[static_cast<std::size_t>(state.leg)] / state.leg_length_m;
  return state.leg_distance * per_m;
}

Kin Gait::phase(double t, const PathState& state) const {
  const auto leg = static_cast<std::size_t>(state.leg);
  // on a flight the phase is the steps taken: one gait step per stair step
  if (on_stairs(state)) return Kin{leg_phase_[leg], 0.0, 0.0} + stair_progress(state) * kTwoPi;
  // theta = theta_0 + omega (t - t_leg) + omega (W(t) - W(t_leg)), W the variation's integral:
  // the cadence is f (1 + w(t))
  const double omega = kTwoPi * cadence_hz_[leg];
  const Kin w = variation_.integral(t);
  return {leg_phase_[leg] + omega * (t - leg_start_s_[leg]) + omega * (w.p - leg_variation_[leg]), omega * (1.0 + w.v), omega * w.a};
}

// The steps' height minus the path's straight slope: rise (S(psi) - psi), S the staircase
// floor(psi) + q(frac(psi)), q a quintic over the first kStepRiseFraction of each step.
Kin Gait::stair_height(const PathState& state) const {
  const double rise_per_step = state.leg_rise_m / stair_steps_[static_cast<std::size_t>(state.leg)];
  const Kin psi = stair_progress(state);
  const double u = (psi.p - std::floor(psi.p)) / kStepRiseFraction;
  double q = 1.0, dq = 0.0, d2q = 0.0;
  if (u < 1.0) {
    q = smooth(u);
    dq = smooth_d1(u) / kStepRiseFraction;
    d2q = smooth_d2(u) / (kStepRiseFraction * kStepRiseFraction);
  }
  const double f = std::floor(psi.p) + q - psi.p;
  return of_phase(f, dq - 1.0, d2q, psi) * rise_per_step;
}

Kin Gait::stride(double t, const PathState& state) const {
  if (state.leg < 0 || state.stationary) return {};
  const Kin theta = phase(t, state);
  Kin sine, cosine;
  sin_cos_kin(theta * 0.5, sine, cosine);
  return state.intensity * sine;
}

Kin Gait::walking_height(const Kin& theta, double scale) const {
  // -cos t - h2 cos 2t - h3 cos 3t: the low point sharpened, mid-stance flattened
  const double t = theta.p, h2 = spec_.harmonic2_rel, h3 = spec_.harmonic3_rel;
  const double f = -std::cos(t) - h2 * std::cos(2 * t) - h3 * std::cos(3 * t);
  const double df = std::sin(t) + 2 * h2 * std::sin(2 * t) + 3 * h3 * std::sin(3 * t);
  const double d2f = std::cos(t) + 4 * h2 * std::cos(2 * t) + 9 * h3 * std::cos(3 * t);
  return of_phase(f, df, d2f, theta) * (spec_.bob_m * scale);
}

// A runner's profile over one step (height or surge, a RunStep member) as a function of the
// step phase, with the chain rule's rates.
template <class Profile>
Kin run_profile(const Gait::RunStep& r, const Kin& theta, Profile profile) {
  const double omega = kTwoPi / r.period_s;
  double x = 0, v = 0, a = 0;
  (r.*profile)(phase_after(theta.p, 0.0) / omega, x, v, a);
  return of_phase(x, v / omega, a / (omega * omega), theta);
}

Kin Gait::running_height(const Kin& theta, std::size_t leg) const { return run_profile(run_steps_[leg], theta, &RunStep::at); }

Kin Gait::running_surge(const Kin& theta, std::size_t leg) const { return run_profile(run_steps_[leg], theta, &RunStep::surge_at); }

Kin Gait::foot_strike(const Kin& theta, std::size_t leg, double scale) const {
  // x(tau) = A u^4 exp(-u), u = tau / T0, tau the time since contact at this leg's cadence:
  // the acceleration A / T0^2 (12u^2 - 8u^3 + u^4) exp(-u) starts from zero with zero jerk,
  // peaks at u = 0.93 at 1.852 A / T0^2, and rings out within a few T0; its spectrum falls
  // as f^-3, so samples at 100 Hz integrate it without aliasing
  constexpr double kPeak = 1.852;
  const double omega = kTwoPi * cadence_hz_[leg], t0 = spec_.heel_strike_s;
  const double amplitude = spec_.heel_strike_g * kGravity_mps2 * scale * t0 * t0 / kPeak;
  const double contact = running_ ? 0.0 : -kStrikeBeforeLow_rad;
  const double u = phase_after(theta.p, contact) / omega / t0;
  if (u > 50.0) return {};
  const double e = std::exp(-u), u2 = u * u, u3 = u2 * u, u4 = u3 * u;
  const double x = amplitude * u4 * e, dx_dtau = amplitude / t0 * (4 * u3 - u4) * e,
               d2x_dtau2 = amplitude / (t0 * t0) * (12 * u2 - 8 * u3 + u4) * e;
  return of_phase(x, dx_dtau / omega, d2x_dtau2 / (omega * omega), theta);
}

GaitOffset Gait::at(double t, const PathState& state) const {
  if (state.leg < 0 || state.stationary) return {};
  const auto leg = static_cast<std::size_t>(state.leg);
  const Kin theta = phase(t, state);
  const double scale = std::min(state.cruise_speed_mps / kReferenceSpeed_mps, 1.5);
  const Kin& g = state.intensity;
  GaitOffset out;
  Kin sine, cosine, half_sine, half_cosine;
  sin_cos_kin(theta, sine, cosine);
  sin_cos_kin(theta * 0.5, half_sine, half_cosine);
  const Kin strike = foot_strike(theta, leg, scale);
  out.up = g * ((running_ ? running_height(theta, leg) : walking_height(theta, scale)) + strike);
  if (on_stairs(state)) out.up = out.up + stair_height(state);  // exact at both ends: no fade needed
  // the landing foot brakes the body: half the transient, backwards
  // a runner's surge peaks at surge_m omega^2 (the walker's amplitude as an acceleration)
  const double omega = kTwoPi * cadence_hz_[leg];
  out.forward = running_ ? g * (running_surge(theta, leg) * (spec_.surge_m * scale * omega * omega) - strike * 0.5)
                         : g * (sine * (spec_.surge_m * scale) - strike * 0.5);
  out.lateral = g * half_sine * spec_.sway_m;
  return out;
}

}  // namespace navbench::sim

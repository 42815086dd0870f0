#include "sim/gait.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace navbench::sim {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kReferenceSpeed_mps = 1.3;  // speed the amplitudes refer to

double walking_cadence_hz(double speed_mps, double leg_length_m) {
  if (speed_mps <= 0.05) return 1.8;
  const double step_length_m = 0.666 * std::sqrt(leg_length_m * speed_mps);
  return std::clamp(speed_mps / step_length_m, 1.2, 2.4);
}

// Running: 2.6-3.2 Hz at 2.5-5 m/s (DESIGN.md); the step length follows the walking law
// (1.1 m at 3 m/s for a 0.9 m leg: 2.7 Hz, 163 steps per minute).
double running_cadence_hz(double speed_mps, double leg_length_m) {
  if (speed_mps <= 0.5) return 2.8;
  const double step_length_m = 0.666 * std::sqrt(leg_length_m * speed_mps);
  return std::clamp(speed_mps / step_length_m, 2.5, 3.4);
}

}  // namespace

Gait::Gait(const WalkerSpec& spec, bool running, const LegPath& path, RandomStream& rng)
    : spec_(spec) {
  double phase = rng.uniform(0.0, kTwoPi);
  for (int leg = 0; leg < path.leg_count(); ++leg) {
    const double f = (running ? running_cadence_hz(path.cruise_speed(leg), spec.leg_length_m)
                                   : walking_cadence_hz(path.cruise_speed(leg), spec.leg_length_m)) *
                     (1.0 + spec.cadence_jitter * rng.normal());
    cadence_hz_.push_back(f);
    leg_phase_.push_back(phase);
    leg_start_s_.push_back(path.interval_start(leg));
    if (leg + 1 < path.leg_count()) phase += kTwoPi * f * (path.interval_start(leg + 1) - path.interval_start(leg));
  }
  // drawn after the legs' draws, so that those stay what they were
  variation_ = Wander(spec.cadence_variation, 0.1, 1.0, rng);
  for (const double start : leg_start_s_) leg_variation_.push_back(variation_.integral(start).p);
}

Kin Gait::phase(double t, std::size_t leg) const {
  // theta = theta_0 + omega (t - t_leg) + omega (W(t) - W(t_leg)), W the variation's integral:
  // the cadence is f (1 + w(t))
  const double omega = kTwoPi * cadence_hz_[leg];
  const Kin w = variation_.integral(t);
  return {leg_phase_[leg] + omega * (t - leg_start_s_[leg]) + omega * (w.p - leg_variation_[leg]), omega * (1.0 + w.v), omega * w.a};
}

Kin Gait::stride(double t, const PathState& state) const {
  if (state.leg < 0 || state.stationary) return {};
  const Kin theta = phase(t, static_cast<std::size_t>(state.leg));
  Kin sine, cosine;
  sin_cos_kin(theta * 0.5, sine, cosine);
  return state.intensity * sine;
}

GaitOffset Gait::at(double t, const PathState& state) const {
  if (state.leg < 0 || state.stationary) return {};
  const Kin theta = phase(t, static_cast<std::size_t>(state.leg));
  const double scale = std::min(state.cruise_speed_mps / kReferenceSpeed_mps, 1.5);
  const Kin& g = state.intensity;
  GaitOffset out;
  Kin sine, cosine, half_sine, half_cosine;
  sin_cos_kin(theta, sine, cosine);
  sin_cos_kin(theta * 0.5, half_sine, half_cosine);
  out.up = g * cosine * (-spec_.bob_m * scale);
  out.forward = g * sine * (spec_.surge_m * scale);
  out.lateral = g * half_sine * spec_.sway_m;
  return out;
}

}  // namespace navbench::sim

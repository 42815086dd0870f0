#include "sim/pedestrian.h"

#include <algorithm>

#include "common/frames.h"

namespace navbench::sim {
namespace {

// a free hold turns and tilts the board by tens of degrees, as a person looking at a phone
// does; the same wander, larger amplitudes
double tilt_rms_deg(const WalkerSpec& w) { return w.hold == Hold::kFree ? w.free_tilt_deg : w.tilt_wander_deg; }
double yaw_rms_deg(const WalkerSpec& w) { return w.hold == Hold::kFree ? w.free_yaw_deg : w.yaw_wander_deg; }

}  // namespace

WalkerSpec Pedestrian::gait_of(const WalkerSpec& walker, bool running) {
  WalkerSpec w = walker;
  // a runner's height comes from stance and flight (sim/gait.h); the fore-aft surge of
  // running, braking then propulsion in each stance, about 0.4 g at 2.8 Hz
  if (running) w.surge_m = std::min(w.surge_m, 0.009);
  return w;
}

Pedestrian::Pedestrian(const PhysicsSpec& spec, bool running, std::uint64_t seed)
    : walker_(gait_of(spec.walker, running)),
      carrier_(spec.path, walker_.board_lever_m, walker_.vibration_rms_mps2, tilt_rms_deg(walker_), yaw_rms_deg(walker_),
               walker_.still_until_s, seed),
      gait_rng_(seed, "walker.gait"),
      gait_(walker_, running, carrier_.path(), gait_rng_) {}

CarrierReference Pedestrian::at(double t_s) const {
  const PlatformPath::Frame f = carrier_.frame(t_s);
  Kin swing_pitch;
  Kin stride;
  if (walker_.hold == Hold::kSwing) {
    // the arm swings the board forward and back once per stride, pitching it
    stride = gait_.stride(t_s, f.state);
    swing_pitch = stride * (walker_.swing_deg * kRadPerDeg);
  }
  CarrierReference r = carrier_.reference(t_s, f, gait_.at(t_s, f.state), swing_pitch);
  if (walker_.hold == Hold::kSwing)
    for (int i = 0; i < 2; ++i) r.torso[i] = r.torso[i] + stride * (walker_.swing_m * f.forward[i]);
  return r;
}

Mount Pedestrian::mount() const {
  return {walker_.wrist_natural_hz, walker_.wrist_damping_ratio, walker_.board_mass_kg, walker_.board_lever_m};
}

}  // namespace navbench::sim

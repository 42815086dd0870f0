#include "sim/trolley.h"

#include "common/frames.h"

namespace navbench::sim {
namespace {

FloorSurface floor_of(const TrolleySpec& t, const PathSpec& path, std::uint64_t seed) {
  if (t.floor_slope_rms_mrad <= 0.0) return {};
  RandomStream rng(seed, "trolley.floor");
  return FloorSurface(t.floor_slope_rms_mrad * 1e-3, t.floor_wavelength_min_m, t.floor_wavelength_max_m, rng, path.start,
                      path.yaw_deg * kRadPerDeg);
}

}  // namespace

Trolley::Trolley(const PhysicsSpec& spec, std::uint64_t seed)
    : carrier_(spec.path, spec.walker.board_lever_m, spec.trolley.vibration_rms_mps2, spec.trolley.floor_tilt_deg,
               spec.trolley.heading_wander_deg, spec.walker.still_until_s, seed, floor_of(spec.trolley, spec.path, seed)),
      mount_{spec.trolley.mount_natural_hz, spec.walker.wrist_damping_ratio, spec.walker.board_mass_kg, spec.walker.board_lever_m} {}

CarrierReference Trolley::at(double t_s) const {
  const PlatformPath::Frame f = carrier_.frame(t_s);
  return carrier_.reference(t_s, f, GaitOffset{}, Kin{});  // no gait: the cart rolls
}

}  // namespace navbench::sim

#include "sim/trolley.h"

namespace navbench::sim {

Trolley::Trolley(const PhysicsSpec& spec, std::uint64_t seed)
    : carrier_(spec.path, spec.walker.board_lever_m, spec.trolley.vibration_rms_mps2, spec.trolley.floor_tilt_deg,
               spec.trolley.heading_wander_deg, spec.walker.still_until_s, seed,
               ground_under(spec.path, spec.trolley.floor_slope_rms_mrad, spec.trolley.floor_wavelength_min_m,
                            spec.trolley.floor_wavelength_max_m, seed, "trolley.floor")),
      mount_{spec.trolley.mount_natural_hz, spec.walker.wrist_damping_ratio, spec.walker.board_mass_kg, spec.walker.board_lever_m} {}

CarrierReference Trolley::at(double t_s) const {
  const PlatformPath::Frame f = carrier_.frame(t_s);
  return carrier_.reference(t_s, f, GaitOffset{}, Kin{});  // no gait: the cart rolls
}

}  // namespace navbench::sim

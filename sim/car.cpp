#include "sim/car.h"

#include "common/board_datasheet.h"
#include "common/frames.h"

namespace navbench::sim {

Car::Car(const PhysicsSpec& spec, std::uint64_t seed)
    : carrier_(spec.path, spec.walker.board_lever_m, spec.car.vibration_rms_mps2, spec.car.road_tilt_deg, 0.0,
               spec.walker.still_until_s, seed,
               ground_under(spec.path, spec.car.road_slope_rms_mrad, spec.car.road_wavelength_min_m, spec.car.road_wavelength_max_m, seed,
                            "car.road")),
      body_tilt_rad_per_mps2_(spec.car.body_tilt_deg_per_g * kRadPerDeg / kStandardGravity_mps2),
      mount_{spec.car.mount_natural_hz, spec.walker.wrist_damping_ratio, spec.walker.board_mass_kg, spec.walker.board_lever_m} {}

CarrierReference Car::at(double t_s) const {
  const PlatformPath::Frame f = carrier_.frame(t_s);
  CarrierReference r = carrier_.reference(t_s, f, GaitOffset{}, Kin{});
  if (body_tilt_rad_per_mps2_ > 0) {
    // a vehicle body on its springs: the nose dives braking and squats accelerating (pitch
    // about +y, y to the left, is nose-down), the body rolls out of the turn (roll about +x
    // lifts the left side); the holder's spring follows the quasi-static angle
    const double a_long = f.state.a_n.dot(f.forward), a_lat = f.state.a_n.dot(f.lateral);
    r.mount[1] = r.mount[1] + Kin{-body_tilt_rad_per_mps2_ * a_long, 0.0, 0.0};
    r.mount[2] = r.mount[2] + Kin{body_tilt_rad_per_mps2_ * a_lat, 0.0, 0.0};
  }
  return r;
}

}  // namespace navbench::sim

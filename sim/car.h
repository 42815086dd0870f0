#pragma once
// A car: the board in a holder on the dashboard (a stiff mount, car.mount_natural_hz), the
// body rolling and pitching on its suspension with the lateral and longitudinal acceleration
// (car.body_tilt_deg_per_g), the road surface tilting it slowly and shaking it.
#include <cstdint>

#include "sim/platform.h"
#include "sim/platform_path.h"

namespace navbench::sim {

class Car final : public PlatformMotion {
 public:
  Car(const PhysicsSpec& spec, std::uint64_t seed);
  CarrierReference at(double t_s) const override;
  Mount mount() const override { return mount_; }

 private:
  PlatformPath carrier_;
  double body_tilt_rad_per_mps2_;
  Mount mount_;
};

}  // namespace navbench::sim

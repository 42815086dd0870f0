#pragma once
// The serving trolley: the board fixed flat on a cart pushed along the path. The cart rides
// on a floor that is not level (sim/floor_surface.h) and wobbles a little on it, the pushed
// cart's heading wanders a little, and the wheels shake it while it rolls; the board's mount
// is stiff (trolley.mount_natural_hz).
#include <cstdint>

#include "sim/platform.h"
#include "sim/platform_path.h"

namespace navbench::sim {

class Trolley final : public PlatformMotion {
 public:
  Trolley(const PhysicsSpec& spec, std::uint64_t seed);
  CarrierReference at(double t_s) const override;
  Mount mount() const override { return mount_; }

 private:
  PlatformPath carrier_;
  Mount mount_;
};

}  // namespace navbench::sim

#include "sim/platform.h"

#include "sim/car.h"
#include "sim/pedestrian.h"
#include "sim/trolley.h"

namespace navbench::sim {

std::unique_ptr<PlatformMotion> make_platform(const PhysicsSpec& spec, std::uint64_t seed) {
  switch (spec.platform) {
    case Platform::kWalker: return std::make_unique<Pedestrian>(spec, false, seed);
    case Platform::kRunner: return std::make_unique<Pedestrian>(spec, true, seed);
    case Platform::kTrolley: return std::make_unique<Trolley>(spec, seed);
    case Platform::kCar: return std::make_unique<Car>(spec, seed);
  }
  return std::make_unique<Pedestrian>(spec, false, seed);  // unreachable: the loader knows only these
}

}  // namespace navbench::sim

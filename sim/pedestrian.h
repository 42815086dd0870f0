#pragma once
// The pedestrian platforms: a person walking (or running) along the path with the board in
// the hand. The torso bobs, surges and sways with the gait (sim/gait.h); the hand holds the
// board on a compliant wrist (walker.wrist_*), level with a slow wander, turned and tilted
// freely, or swinging with the arm (walker.hold). The runner is the walker at running
// cadence, its height made of stance and flight (sim/gait.h), its fore-aft surge only in
// stance and smaller.
#include <cstdint>

#include "common/random_stream.h"
#include "sim/gait.h"
#include "sim/platform.h"
#include "sim/platform_path.h"

namespace navbench::sim {

class Pedestrian final : public PlatformMotion {
 public:
  Pedestrian(const PhysicsSpec& spec, bool running, std::uint64_t seed);
  CarrierReference at(double t_s) const override;
  Mount mount() const override;

 private:
  static WalkerSpec gait_of(const WalkerSpec& walker, bool running);
  WalkerSpec walker_;
  PlatformPath carrier_;
  RandomStream gait_rng_;
  Gait gait_;
};

}  // namespace navbench::sim

#pragma once
// The walker platform in MuJoCo: a torso on three slides and a yaw hinge, tracking the path
// plus gait with computed torque; the board in the hand on three wrist hinges (yaw, pitch,
// roll) held by a spring-damper toward a slowly wandering reference, so that the torso's
// accelerations tilt it as a real wrist lets them.
#include <cstdint>
#include <string>

#include "common/truth.h"
#include "sim/physics_spec.h"

namespace navbench::sim {

// The MJCF document of the walker (exposed for tests and for looking at it).
std::string walker_mjcf(const WalkerSpec& spec, double physics_dt_s, double gravity_mps2);

// Runs the physics over [0, duration] and returns truth at every physics step.
Truth simulate_walker(const PhysicsSpec& spec, std::uint64_t seed, double gravity_mps2);

}  // namespace navbench::sim

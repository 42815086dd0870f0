#pragma once
// The carrier in MuJoCo, which every platform drives (sim/platform.h): a torso on three
// slides and a yaw hinge tracking the platform's reference with computed torque, and the
// board on three mount hinges (yaw, pitch, roll) held by a spring-damper toward the
// platform's reference, so that the torso's accelerations tilt it as a real wrist or holder
// lets them.
#include <string>

#include "common/truth.h"
#include "sim/physics_spec.h"
#include "sim/platform.h"

namespace navbench::sim {

// The carrier's MJCF document (sim/models/walker.xml filled in; exposed for tests and for
// looking at it).
std::string carrier_mjcf(const Mount& mount, double physics_dt_s, double gravity_mps2);

// Runs the physics over [0, duration] with the platform's references and returns truth at
// every physics step.
Truth simulate_carrier(const PhysicsSpec& spec, const PlatformMotion& platform, double gravity_mps2);

}  // namespace navbench::sim

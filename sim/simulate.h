#pragma once
// Truth for a scenario: picks the platform, the local gravity, and runs the physics.
#include <cstdint>

#include "common/truth.h"
#include "sim/physics_spec.h"

namespace navbench::sim {

// Normal gravity (GeographicLib, WGS84) at the scenario's origin (m/s^2).
double local_gravity_mps2(const GeodeticOrigin& origin);

// Truth at every physics step over [0, duration].
Truth simulate(const PhysicsSpec& spec, std::uint64_t seed);

// Every `1 / rate_hz` seconds from 0 to the end (for truth.csv).
Truth decimate(const Truth& truth, double rate_hz);
// The same, handing the samples on without a copy when they are already on that grid
// (the physics step is the truth period).
Truth decimate(Truth&& truth, double rate_hz);

}  // namespace navbench::sim

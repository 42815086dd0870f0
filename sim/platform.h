#pragma once
// A platform carries the board. Every platform drives the one MuJoCo carrier model
// (sim/carrier.h: a torso on three slides and a yaw hinge, the board on a three-hinge
// mount) by giving references for its joints, and says how stiff the board's mount is.
// One file per platform behind this interface: sim/pedestrian.h (walker and runner, sharing
// the gait), sim/trolley.h, sim/car.h; sim/platform_path.h is what they share (the path, the
// heading, the board's offset from the torso, vibration and the mount's slow wander).
#include <cstdint>
#include <memory>

#include "common/frames.h"
#include "sim/kinematics.h"
#include "sim/physics_spec.h"

namespace navbench::sim {

constexpr int kTorsoDofs = 4;  // slide x, y, z, hinge yaw
constexpr int kMountDofs = 3;  // hinge yaw, pitch, roll

// Where the board's mount sits relative to the torso centre, torso frame (m): the hand, or
// the holder. The carrier model places its hinges there and the platforms offset the torso
// by it (plus the lever), so the board goes where the path says.
inline const Vec3& mount_offset_m() {
  static const Vec3 offset(0.35, -0.15, -0.25);
  return offset;
}

// Reference for every joint: position, velocity, acceleration.
struct CarrierReference {
  Kin torso[kTorsoDofs];
  Kin mount[kMountDofs];
  bool stationary = true;        // the carrier stands (reference speed zero)
  double path_speed_mps = 0.0;   // speed of the carrier along its path (m/s)
};

// The board's mount: a spring-damper on the three hinges.
struct Mount {
  double natural_hz = 6.0;       // natural frequency (Hz)
  double damping_ratio = 0.7;    // (1)
  double board_mass_kg = 0.15;   // (kg)
  double board_lever_m = 0.04;   // hinge-to-board-centre distance (m)
};

class PlatformMotion {
 public:
  virtual ~PlatformMotion() = default;
  virtual CarrierReference at(double t_s) const = 0;
  virtual Mount mount() const = 0;
};

// The scenario's platform; its random draws come from streams named by source and seeded by `seed`.
std::unique_ptr<PlatformMotion> make_platform(const PhysicsSpec& spec, std::uint64_t seed);

}  // namespace navbench::sim

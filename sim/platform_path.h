#pragma once
// What every platform shares: the carrier follows the path (legs or a route) facing its
// heading, the board sits at an offset from the torso that swings round when the carrier
// turns, the carrier shakes with a band-limited vertical vibration while it moves, and the
// board's mount wanders slowly in roll, pitch and yaw, faded in after a static start; a carrier
// on wheels follows its floor's height and slope.
#include <cstdint>

#include "common/random_stream.h"
#include "sim/floor_surface.h"
#include "sim/gait.h"
#include "sim/path.h"
#include "sim/platform.h"
#include "sim/wander.h"

namespace navbench::sim {

class PlatformPath {
 public:
  // board_lever_m: the mount-to-board distance (m); vibration_rms_mps2: vertical vibration
  // while moving, 8-20 Hz (m/s^2 RMS); tilt_rms_deg, yaw_rms_deg: the mount's slow wander,
  // RMS per axis (deg), from the stream "walker.hand_wander"; still_until_s: the board rests
  // until then and the wander fades in over 2 s (s); floor: what a carrier on wheels rolls
  // on (level for a walker, whose feet and hand take up the floor's slope).
  PlatformPath(const PathSpec& path, double board_lever_m, double vibration_rms_mps2, double tilt_rms_deg,
               double yaw_rms_deg, double still_until_s, std::uint64_t seed, FloorSurface floor = {});

  struct Frame {
    PathState state;
    Kin yaw;                 // carrier heading (rad)
    Vec3 forward, lateral;   // walking frame axes in ENU
  };
  Frame frame(double t_s) const;
  const LegPath& path() const { return path_; }

  // The torso's reference for the carrier at `frame` moved by the gait's offsets (walking
  // frame, m; zero for a vehicle), with the vibration and the heading; the mount's wander,
  // its pitch plus `extra_pitch` (rad: an arm's swing), and whether the carrier stands.
  CarrierReference reference(double t_s, const Frame& frame, const GaitOffset& gait, const Kin& extra_pitch) const;

 private:
  void rotated_offset(const Kin& yaw, Kin& x, Kin& y) const;
  Kin wander_gate(double t_s) const;

  LegPath path_;
  HeadingProfile heading_;
  RandomStream wander_rng_;
  Wander roll_, pitch_, yaw_;
  RandomStream vibration_rng_;
  Wander vibration_;
  double still_until_s_;
  Vec3 board_offset_b_;
  FloorSurface floor_;
};

}  // namespace navbench::sim

#pragma once
// A floor that is not quite level, for a carrier on wheels: its height is a smooth random
// surface h(x, y) = X(x) + Y(y), each part the integral of a slope made of three sinusoids in
// distance (sim/wander.h), so that a cart standing or rolling on it pitches and rolls with
// the local slope and rises and falls with the height, and comes back to the same floor where
// it passes again. Indoor floors are built to tolerances, not level: DIN 18202, table 3,
// group 3 (finished floors) allows 4 mm under a 1 m straightedge and 10 mm under a 4 m one
// (docs/realism.md, "The trolley's floor").
#include <cstdint>
#include <string_view>

#include "common/frames.h"
#include "common/random_stream.h"
#include "sim/kinematics.h"
#include "sim/physics_spec.h"
#include "sim/wander.h"

namespace navbench::sim {

class FloorSurface {
 public:
  FloorSurface() = default;  // level everywhere
  // slope_rms_rad: RMS of the slope along any horizontal axis (rad); its undulations'
  // wavelengths are drawn in [wavelength_min_m, wavelength_max_m] (m). The surface's axes are
  // the path's: from origin_n (ENU, m) along the heading yaw_rad (from east), so that a
  // scenario turned about its start (bench/scenario_transform.h) rides the same floor.
  FloorSurface(double slope_rms_rad, double wavelength_min_m, double wavelength_max_m, RandomStream& rng,
               const Vec3& origin_n = Vec3::Zero(), double yaw_rad = 0.0);

  // What a carrier standing at p_n (ENU, m; with its velocity v_n and acceleration a_n) and
  // heading yaw (rad, ENU, from east) gets from the floor: its height (m) and the carrier's
  // pitch and roll on it (rad; small angles: the slopes themselves), each with its rates.
  // Pitch is positive nose down and roll positive left side up, the board's mount hinges'
  // senses (a rotation about the carrier's y, then x).
  struct Contact {
    Kin height_m, pitch_rad, roll_rad;
  };
  Contact under(const Vec3& p_n, const Vec3& v_n, const Vec3& a_n, const Kin& yaw) const;

 private:
  bool level_ = true;
  Wander slope_x_, slope_y_;  // dh/dx as a function of x, dh/dy of y (rad; "frequency" in cycles per metre)
  Vec3 origin_n_ = Vec3::Zero();
  double yaw_rad_ = 0.0;
  Mat3 R_fn_ = Mat3::Identity();  // ENU into the floor's axes
};

// The ground a platform's path is laid on: slope_rms_mrad (mrad; 0 or less: level) over
// undulations of wavelength_min_m to wavelength_max_m (m), drawn from the stream `stream` of
// the scenario's seed, in the path's axes.
FloorSurface ground_under(const PathSpec& path, double slope_rms_mrad, double wavelength_min_m, double wavelength_max_m,
                          std::uint64_t seed, std::string_view stream);

}  // namespace navbench::sim

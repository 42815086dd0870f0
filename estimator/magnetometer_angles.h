#pragma once
// The seed's attitude from the magnetometer (sec 4.4.3, eq 4.14-4.17; rotation matrix
// eq 2.3/2.4) and, beside it, TRIAD from accelerometer and magnetometer for comparison.
//
// The seed's angle of a component pair (a, b), offset-corrected counts:
//   90 - atan(a / b) deg for b > 0, 270 - atan(a / b) deg for b < 0, 180 for b = 0, a < 0,
//   0 for b = 0, a >= 0 -- which is atan2(b, a) in [0, 360). alpha uses (x, z), beta (y, z),
//   gamma (x, y); only changes from the start are used (no declination).
// Note: Listing B.3 subtracts the y offset of Table 4.3 from the z column and the z offset
// from the y column (magoffsety = 1424 is z's, magoffsetz = 1493.125 is y's); navbench uses
// the offsets per axis as Table 4.3 gives them.
#include "common/frames.h"

namespace navbench::estimator {

double seed_field_angle_deg(double a, double b);

struct SeedAngles {
  double alpha_deg = 0.0;  // from (x, z)
  double beta_deg = 0.0;   // from (y, z)
  double gamma_deg = 0.0;  // from (x, y): the heading-like angle
};
SeedAngles seed_magnetometer_angles(const Vec3& field_b);

// T = X(alpha) Y(beta) Z(gamma), eq 2.3, written out as eq 2.4 (angles in rad).
Mat3 seed_rotation(double alpha_rad, double beta_rad, double gamma_rad);

// TRIAD: the rotation R_nb that maps the measured "up" (specific force at rest) and field in
// the board frame onto up_n and field_n, gravity trusted first.
Mat3 triad(const Vec3& f_b, const Vec3& field_b, const Vec3& up_n, const Vec3& field_n);

}  // namespace navbench::estimator

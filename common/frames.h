#pragma once
// Conventions used everywhere in navbench, stated once.
//
// Navigation frame n: local East-North-Up (ENU), origin at the scenario's geodetic origin
//   (GeographicLib::LocalCartesian). MuJoCo's world frame is this frame (z up).
// Board frame b: x forward, y left, z up when the board lies flat with its x axis ahead.
//   These are the axes the board log's "accel x/y/z", "gyro x/y/z", "mag x/y/z" refer to.
// Attitude: q_nb / R_nb rotates board-frame vectors into the navigation frame
//   (v_n = R_nb * v_b). Eigen quaternions store (x, y, z, w); files write w first
//   (truth.csv: qw,qx,qy,qz) except TUM, which is "t x y z qx qy qz qw" by definition.
// Specific force f_b = R_nb^T * (a_n - g_n), g_n = (0, 0, -g): a board at rest reads +g on z.
// Time: integer nanoseconds (int64) inside loops; seconds only at file and CLI edges.
// Units: SI in names (_m, _mps, _mps2, _rads, _uT, _degC, _s); ADC values are "counts".
//   Options and reports give angles in degrees (_deg); kRadPerDeg and kDegPerRad convert.
#include <numbers>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace navbench {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;
inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;

}  // namespace navbench

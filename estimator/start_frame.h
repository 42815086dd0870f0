#pragma once
// The frame the seed's methods solve in, and how it sits in ENU.
//
// The seed navigated in the board's own frame at the start. navbench's known positions,
// GNSS fixes and scores are ENU, so the interpolation methods solve in the board's start
// frame (level, x along the board's heading at the start; the attitude filter's frame too)
// and turn the known positions and v0 into it and the path and attitude back out of it.
// The turn is the board's heading at the start, measured by the magnetometer over the
// static start: the mean field, levelled with the mean specific force, against the World
// Magnetic Model's field at the session's origin and date, so that declination is
// accounted for. (The geometry of the known positions cannot tell the heading: with a
// scale and an offset free per axis, the seed's walk with one reference point fits any
// heading.) Without an origin in recording.json, magnetic north is taken for true north
// and the path is off by the declination.
#include "common/frames.h"
#include "common/recording.h"

namespace navbench::estimator {

class StartFrame {
 public:
  StartFrame() = default;
  // origin_n: the start position (ENU, m), the turn is about the vertical through it;
  // heading_rad: the start frame's x axis, counter-clockwise from east (rad).
  StartFrame(const Vec3& origin_n, double heading_rad);

  Vec3 position_to_start(const Vec3& p_n) const { return origin_n_ + R_ns_.transpose() * (p_n - origin_n_); }
  Vec3 position_to_enu(const Vec3& p_s) const { return origin_n_ + R_ns_ * (p_s - origin_n_); }
  Vec3 vector_to_start(const Vec3& v_n) const { return R_ns_.transpose() * v_n; }
  Quat attitude_to_enu(const Quat& q_sb) const { return (q_ns_ * q_sb).normalized(); }
  double heading_rad() const { return heading_rad_; }

 private:
  Vec3 origin_n_ = Vec3::Zero();
  double heading_rad_ = 0.0;
  Quat q_ns_ = Quat::Identity();
  Mat3 R_ns_ = Mat3::Identity();
};

// The board's heading at the start (rad, counter-clockwise from east) from the static
// start's mean specific force f_b (m/s^2) and mean field b_b (uT), in board axes: the field
// is levelled by the rotation that takes f_b to the vertical (the attitude filter's start),
// and its horizontal direction there compared with the magnetic model's at the origin.
// A parallel board is level by the method's own assumption (its solvers fold gravity into
// the offsets): there `level` is false and the board's x-y plane is taken as horizontal,
// since levelling with an accelerometer whose zero is off by its turn-on bias (3 counts of
// 140 per g on the seed's board: 1.2 deg) turns the heading by tan(dip) times as much.
double start_heading_rad(const Vec3& mean_f_b, const Vec3& mean_b_b, const SessionInfo& session, bool level = true);

// The direction of the Earth's horizontal field, counter-clockwise from east (rad), at the
// session's origin and date; pi/2 (magnetic north taken for north) without an origin.
double field_direction_enu_rad(const SessionInfo& session);

}  // namespace navbench::estimator

#include "sim/platform_path.h"

#include <cmath>
#include <numbers>

#include "common/frames.h"

namespace navbench::sim {

PlatformPath::PlatformPath(const PathSpec& path, double board_lever_m, double vibration_rms_mps2, double tilt_rms_deg,
                           double yaw_rms_deg, double still_until_s, std::uint64_t seed, FloorSurface floor)
    : path_(path),
      heading_(path),
      wander_rng_(seed, "walker.hand_wander"),
      roll_(tilt_rms_deg * kRadPerDeg, 0.03, 0.3, wander_rng_),
      pitch_(tilt_rms_deg * kRadPerDeg, 0.03, 0.3, wander_rng_),
      yaw_(yaw_rms_deg * kRadPerDeg, 0.02, 0.2, wander_rng_),
      vibration_rng_(seed, "platform.vibration"),
      // position RMS of a vibration whose acceleration RMS is given, at the band's centre
      vibration_(vibration_rms_mps2 / std::pow(2.0 * std::numbers::pi * 14.0, 2), 8.0, 20.0, vibration_rng_),
      still_until_s_(still_until_s),
      board_offset_b_(mount_offset_m() + Vec3(board_lever_m, 0, 0)),
      floor_(floor) {}

PlatformPath::Frame PlatformPath::frame(double t_s) const {
  Frame f;
  f.state = path_.at(t_s);
  f.yaw = f.state.route_yaw ? *f.state.route_yaw : heading_.at(t_s);
  f.forward = f.state.forward_n;
  f.lateral = Vec3::UnitZ().cross(f.forward);
  return f;
}

CarrierReference PlatformPath::reference(double t_s, const Frame& f, const GaitOffset& g, const Kin& extra_pitch) const {
  const PathState& s = f.state;
  const Vec3 up = Vec3::UnitZ();
  CarrierReference r;
  Kin board[3];
  rotated_offset(f.yaw, board[0], board[1]);
  board[2] = {board_offset_b_.z(), 0.0, 0.0};
  for (int i = 0; i < 3; ++i) {
    const Kin along = Kin{s.p_n[i], s.v_n[i], s.a_n[i]} - board[i];
    r.torso[i] = along + g.forward * f.forward[i] + g.lateral * f.lateral[i] + g.up * up[i];
  }
  // the floor is there from the start: a cart stands on its slope before it moves
  const FloorSurface::Contact floor = floor_.under(s.p_n, s.v_n, s.a_n, f.yaw);
  r.torso[2] = r.torso[2] + s.intensity * vibration_.at(t_s) + floor.height_m;
  r.torso[3] = f.yaw;
  const Kin gate = wander_gate(t_s);
  r.mount[0] = gate * yaw_.at(t_s);
  r.mount[1] = gate * pitch_.at(t_s) + extra_pitch + floor.pitch_rad;
  r.mount[2] = gate * roll_.at(t_s) + floor.roll_rad;
  // a person turning on the spot steps round: standing only when neither moving nor turning
  r.stationary = s.stationary && f.yaw.v == 0.0;
  r.path_speed_mps = s.v_n.norm();
  return r;
}

// the x and y components of Rz(yaw) * board_offset_b with their derivatives: the board
// swings round the torso when the carrier turns
void PlatformPath::rotated_offset(const Kin& yaw, Kin& x, Kin& y) const {
  const double c = std::cos(yaw.p), s = std::sin(yaw.p), ox = board_offset_b_.x(), oy = board_offset_b_.y();
  const double px = c * ox - s * oy, py = s * ox + c * oy;
  const double dx = -py, dy = px;  // d/dyaw
  x = {px, yaw.v * dx, yaw.a * dx - yaw.v * yaw.v * px};
  y = {py, yaw.v * dy, yaw.a * dy - yaw.v * yaw.v * py};
}

// 0 while the board rests, then a quintic smoothstep to 1 over 2 s (continuous acceleration)
Kin PlatformPath::wander_gate(double t_s) const {
  if (still_until_s_ <= 0.0) return {1.0, 0.0, 0.0};
  constexpr double kFade_s = 2.0;
  const double u = (t_s - still_until_s_) / kFade_s;
  if (u <= 0.0) return {};
  if (u >= 1.0) return {1.0, 0.0, 0.0};
  return {u * u * u * (10 + u * (-15 + 6 * u)), 30 * u * u * (1 - u) * (1 - u) / kFade_s,
          60 * u * (1 - u) * (1 - 2 * u) / (kFade_s * kFade_s)};
}

}  // namespace navbench::sim

#include "sensormodel/magnetic_disturbance.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/frames.h"

namespace navbench::sensormodel {

Vec3 dipole_field_uT(const DipoleSpec& dipole, const Vec3& p_n, double min_distance_m) {
  const Vec3 r = p_n - dipole.position_m;
  const double distance = std::max(r.norm(), min_distance_m);
  const Vec3 u = r.norm() > 0 ? Vec3(r / r.norm()) : Vec3(Vec3::UnitZ());
  const Vec3& m = dipole.moment_Am2;
  return 0.1 * (3.0 * m.dot(u) * u - m) / (distance * distance * distance);
}

Vec3 moving_dipole_position(const MovingDipoleSpec& source, double t_s) {
  const double travel = std::max(source.end_s - source.start_s, 1e-9);
  double u = 0.0;
  if (source.repeat_s > 0 && t_s > source.start_s) {
    // back and forth: out in `travel`, wait, back in `travel`, wait; period repeat_s
    const double phase = std::fmod(t_s - source.start_s, source.repeat_s) / source.repeat_s;
    const double leg = std::min(travel / source.repeat_s, 0.5);
    u = phase < leg ? phase / leg : phase < 0.5 ? 1.0 : phase < 0.5 + leg ? 1.0 - (phase - 0.5) / leg : 0.0;
  } else {
    u = std::clamp((t_s - source.start_s) / travel, 0.0, 1.0);
  }
  // smoothstep: the source accelerates and brakes rather than jumping to speed
  u = u * u * (3.0 - 2.0 * u);
  return source.from_m + u * (source.to_m - source.from_m);
}

Vec3 disturbance_field_uT(const MagneticSpec& spec, const Vec3& p_n, double t_s, const Quat& q_nb) {
  Vec3 sum = Vec3::Zero();
  for (const auto& d : spec.dipoles) sum += dipole_field_uT(d, p_n);
  for (const auto& line : spec.structures) {
    const Vec3 span = line.to_m - line.from_m;
    const int pieces = std::max(1, static_cast<int>(std::ceil(span.norm() / line.spacing_m)));
    const double length = span.norm() / pieces;
    for (int i = 0; i < pieces; ++i)
      sum += dipole_field_uT({line.from_m + (i + 0.5) / pieces * span, line.moment_per_m_Am * length}, p_n);
  }
  for (const auto& source : spec.moving) sum += dipole_field_uT({moving_dipole_position(source, t_s), source.moment_Am2}, p_n);
  for (const auto& magnet : spec.board_magnets)
    if (t_s >= magnet.start_s && t_s < magnet.end_s)
      sum += q_nb * dipole_field_uT({magnet.offset_b_m, magnet.moment_b_Am2}, Vec3::Zero(), 0.005);  // a small magnet, mm away
  return sum;
}

double heading_error_deg(const Vec3& earth, const Vec3& disturbance) {
  const Vec3 total = earth + disturbance;
  const double a = std::atan2(total.x(), total.y()) - std::atan2(earth.x(), earth.y());
  return std::remainder(a, 2.0 * std::numbers::pi) * kDegPerRad;
}

}  // namespace navbench::sensormodel

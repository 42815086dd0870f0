#include "sensormodel/magnetic_disturbance.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace navbench::sensormodel {

Vec3 dipole_field_uT(const sim::DipoleSpec& dipole, const Vec3& p_n) {
  const Vec3 r = p_n - dipole.position_m;
  const double distance = std::max(r.norm(), 0.05);
  const Vec3 u = r.norm() > 0 ? Vec3(r / r.norm()) : Vec3(Vec3::UnitZ());
  const Vec3& m = dipole.moment_Am2;
  return 0.1 * (3.0 * m.dot(u) * u - m) / (distance * distance * distance);
}

Vec3 disturbance_field_uT(const sim::MagneticSpec& spec, const Vec3& p_n) {
  Vec3 sum = Vec3::Zero();
  for (const auto& d : spec.dipoles) sum += dipole_field_uT(d, p_n);
  return sum;
}

double heading_error_deg(const Vec3& earth, const Vec3& disturbance) {
  const Vec3 total = earth + disturbance;
  const double a = std::atan2(total.x(), total.y()) - std::atan2(earth.x(), earth.y());
  return std::remainder(a, 2.0 * std::numbers::pi) * 180.0 / std::numbers::pi;
}

}  // namespace navbench::sensormodel

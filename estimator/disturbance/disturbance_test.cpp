#include "estimator/disturbance/disturbance_test.h"

#include <algorithm>
#include <cmath>

namespace navbench::estimator {

Quat rotation_over_step(const Vec3& omega_b_rads, double dt_s) {
  const double angle = omega_b_rads.norm() * dt_s;
  if (angle <= 0) return Quat::Identity();
  return Quat(Eigen::AngleAxisd(angle, omega_b_rads.normalized()));
}

double angle_between(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

// the field points down by the dip: its component along up is -|B| sin(dip)
double sin_dip(const Vec3& up, const Vec3& field) { return std::clamp(-field.dot(up) / (field.norm() * up.norm()), -1.0, 1.0); }

void StartField::add(const MagSample& s) {
  sum_f_ += s.f_b_mps2 * s.dt_s;
  sum_b_uT_ += (s.b_b_uT + s.hard_iron_b_uT) * s.dt_s;
  length_s_ += s.dt_s;
}

std::optional<double> StartField::sin_dip(const Vec3& hard_iron_b_uT) const {
  if (length_s_ <= 0 || sum_f_.squaredNorm() == 0) return std::nullopt;
  const Vec3 field = sum_b_uT_ / length_s_ - hard_iron_b_uT;
  if (field.squaredNorm() == 0) return std::nullopt;
  return estimator::sin_dip(sum_f_, field);
}

}  // namespace navbench::estimator

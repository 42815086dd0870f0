#include "estimator/disturbance/disturbance_test.h"

#include <cmath>

namespace navbench::estimator {

Quat rotation_over_step(const Vec3& omega_b_rads, double dt_s) {
  const double angle = omega_b_rads.norm() * dt_s;
  if (angle <= 0) return Quat::Identity();
  return Quat(Eigen::AngleAxisd(angle, omega_b_rads.normalized()));
}

double angle_between(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

}  // namespace navbench::estimator

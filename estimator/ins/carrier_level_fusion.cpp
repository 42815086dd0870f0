#include "estimator/ins/carrier_level_fusion.h"

#include <cmath>

#include "estimator/ins/nonholonomic_fusion.h"

namespace navbench::estimator::ins {

Measurement carrier_level_measurement(const NominalState& x, double grade_sigma) {
  Measurement m("carrier_level", 1);
  const Vec3 forward_n = carrier_forward_n(x);
  m.residual[0] = -forward_n.z();
  // Exp(dtheta) turns the forward axis by dtheta x forward: its z changes by
  // dtheta_x forward_y - dtheta_y forward_x
  m.H(0, kTh) = forward_n.y();
  m.H(0, kTh + 1) = -forward_n.x();
  // d/dm of R_y(m) e_x is (-sin m, 0, -cos m)
  m.H(0, kMount) = (x.q_nb * Vec3(-std::sin(x.mount_pitch_rad), 0.0, -std::cos(x.mount_pitch_rad))).z();
  m.R(0, 0) = grade_sigma * grade_sigma;
  return m;
}

double level_mount_pitch_rad(const Quat& q_nb) {
  // (cos m R e_x - sin m R e_z)_z = 0
  const Mat3 R = q_nb.toRotationMatrix();
  return std::atan2(R(2, 0), R(2, 2));
}

}  // namespace navbench::estimator::ins

#include "estimator/ins/zero_motion_fusion.h"

#include <cmath>

namespace navbench::estimator::ins {

Measurement zero_velocity_measurement(const NominalState& x, double sigma_mps) {
  Measurement m("zero_velocity", 3);
  m.residual = -x.v_n;
  m.H.block<3, 3>(0, kV) = Mat3::Identity();
  m.R.diagonal().setConstant(sigma_mps * sigma_mps);
  return m;
}

Measurement level_motion_measurement(const NominalState& x, double sigma_mps) {
  Measurement m("level_motion", 1);
  m.residual[0] = -x.v_n.z();
  m.H(0, kV + 2) = 1.0;
  m.R(0, 0) = sigma_mps * sigma_mps;
  return m;
}

double speed_scaled_sigma_mps(const NominalState& x, double angle_sigma, double floor_sigma_mps) {
  return std::hypot(floor_sigma_mps, angle_sigma * x.v_n.head<2>().norm());
}

double along_track_acceleration_mps2(const NominalState& x, const Vec3& f_meas_b, const Vec3& g_n) {
  const Eigen::Vector2d v_h = x.v_n.head<2>();
  if (v_h.norm() < 0.1) return 0.0;
  const Vec3 a_n = x.q_nb * true_force_b(x, f_meas_b) + g_n;
  return a_n.head<2>().dot(v_h) / v_h.norm();
}

Measurement zero_rate_measurement(const NominalState& x, const Vec3& omega_meas_b, double sigma_rads) {
  // at rest omega_meas = (1 + kg) * 0 + bg: the prediction is the bias, whatever the scale
  Measurement m("zero_rate", 3);
  m.residual = omega_meas_b - x.bg_b;
  m.H.block<3, 3>(0, kBg) = Mat3::Identity();
  m.R.diagonal().setConstant(sigma_rads * sigma_rads);
  return m;
}

}  // namespace navbench::estimator::ins

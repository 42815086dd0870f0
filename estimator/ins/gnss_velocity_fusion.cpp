#include "estimator/ins/gnss_velocity_fusion.h"

#include <cmath>

#include "common/frames.h"

namespace navbench::estimator::ins {

Eigen::Vector2d velocity_over_ground_en(double speed_mps, double course_deg) {
  const double course_rad = course_deg * kRadPerDeg;
  return {speed_mps * std::sin(course_rad), speed_mps * std::cos(course_rad)};
}

Measurement gnss_velocity_measurement(const NominalState& x, const Eigen::Vector2d& v_meas_en_mps, double sigma_mps) {
  Measurement m("gnss_velocity", 2);
  m.residual = v_meas_en_mps - x.v_n.head<2>();
  m.H.block<2, 2>(0, kV) = Eigen::Matrix2d::Identity();
  m.R.diagonal().setConstant(sigma_mps * sigma_mps);
  return m;
}

}  // namespace navbench::estimator::ins

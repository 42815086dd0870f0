#include "estimator/ins/mag_heading_fusion.h"

#include <cmath>
#include <numbers>

#include "common/frames.h"

namespace navbench::estimator::ins {

Measurement mag_heading_measurement(const NominalState& x, const Vec3& b_meas_b, double field_heading_rad, double sigma_rad) {
  Measurement m("mag_heading", 1);
  const Vec3 b_n = x.q_nb * b_meas_b;
  const double horizontal_sq = b_n.x() * b_n.x() + b_n.y() * b_n.y();
  m.residual[0] = std::remainder(field_heading_rad - std::atan2(b_n.y(), b_n.x()), 2.0 * std::numbers::pi);
  // m = Exp(dtheta) m^ ~ m^ - [m^]x dtheta; d(atan2(y, x))/dm = (-y, x, 0) / (x^2 + y^2)
  const Eigen::RowVector3d dpsi_dm(-b_n.y() / horizontal_sq, b_n.x() / horizontal_sq, 0.0);
  m.H.block<1, 3>(0, kTh) = -dpsi_dm * skew(b_n);
  m.R(0, 0) = sigma_rad * sigma_rad;
  return m;
}

FieldTest test_field(const NominalState& x, const Vec3& b_meas_b, const Vec3& model_field_n_uT) {
  const Vec3 b_n = x.q_nb * b_meas_b;
  const auto dip_deg = [](const Vec3& b) { return std::atan2(-b.z(), b.head<2>().norm()) * kDegPerRad; };
  return {b_n.norm() / model_field_n_uT.norm(), dip_deg(b_n) - dip_deg(model_field_n_uT)};
}

}  // namespace navbench::estimator::ins

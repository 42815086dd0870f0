#include "estimator/ins/mag_field_fusion.h"

namespace navbench::estimator::ins {

Measurement mag_field_measurement(const NominalState& x, const Vec3& b_meas_b, const Vec3& model_field_n_uT, double sigma_uT) {
  Measurement m("mag_field", 3);
  const Mat3 Rt = x.q_nb.toRotationMatrix().transpose();
  const Vec3 field_b = Rt * model_field_n_uT;
  const Vec3 gain = Vec3::Ones() + x.mag_scale_b;
  m.residual = b_meas_b - (gain.cwiseProduct(field_b) + x.hard_iron_b_uT);
  m.H.block<3, 3>(0, kTh) = gain.asDiagonal() * Rt * skew(model_field_n_uT);  // R^T = R^^T Exp(-dtheta)
  m.H.block<3, 3>(0, kMag) = Mat3::Identity();
  m.H.block<3, 3>(0, kMagScale) = field_b.asDiagonal();
  m.R.diagonal().setConstant(sigma_uT * sigma_uT);
  return m;
}

}  // namespace navbench::estimator::ins

#include "estimator/ins/tilt_fusion.h"

namespace navbench::estimator::ins {

Measurement tilt_measurement(const NominalState& x, const Vec3& f_meas_b, double gravity_mps2, double sigma_mps2) {
  Measurement m("tilt", 3);
  const Mat3 Rt = x.q_nb.toRotationMatrix().transpose();
  const Vec3 up_n(0, 0, gravity_mps2);
  const Vec3 f_true_b = Rt * up_n;
  const Vec3 scale = Vec3::Ones() + x.ka_b;
  m.residual = f_meas_b - (scale.cwiseProduct(f_true_b) + x.ba_b);
  // R^T = R^^T Exp(-dtheta): d(R^T u)/d(dtheta) = R^^T [u]x
  m.H.block<3, 3>(0, kTh) = scale.asDiagonal() * Rt * skew(up_n);
  m.H.block<3, 3>(0, kBa) = Mat3::Identity();
  m.H.block<3, 3>(0, kKa) = f_true_b.asDiagonal();
  m.R.diagonal().setConstant(sigma_mps2 * sigma_mps2);
  return m;
}

}  // namespace navbench::estimator::ins

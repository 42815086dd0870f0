#include "estimator/ins/position_fusion.h"

namespace navbench::estimator::ins {

Measurement position_measurement(const NominalState& x, const Vec3& p_meas_n, double sigma_h_m, double sigma_v_m, bool receiver) {
  Measurement m(receiver ? "gnss_position" : "reference_point", 3);
  m.residual = p_meas_n - x.p_n - (receiver ? x.gnss_error_n : Vec3::Zero());
  m.H.block<3, 3>(0, kP) = Mat3::Identity();
  if (receiver) m.H.block<3, 3>(0, kGnss) = Mat3::Identity();
  m.R.diagonal() << sigma_h_m * sigma_h_m, sigma_h_m * sigma_h_m, sigma_v_m * sigma_v_m;
  return m;
}

}  // namespace navbench::estimator::ins

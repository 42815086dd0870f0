#include "estimator/ins/nonholonomic_fusion.h"

namespace navbench::estimator::ins {

Measurement nonholonomic_measurement(const NominalState& x, bool vertical, double sideways_sigma_mps, double vertical_sigma_mps) {
  const int rows = vertical ? 2 : 1;
  Measurement m("nonholonomic", rows);
  const Mat3 Rt = x.q_nb.toRotationMatrix().transpose();
  const Vec3 v_b = Rt * x.v_n;
  const Mat3 H_v = Rt, H_th = Rt * skew(x.v_n);  // v_b = R^^T Exp(-dtheta) (v^ + dv)
  for (int r = 0; r < rows; ++r) {
    const int axis = 1 + r;  // y, then z
    m.residual[r] = -v_b[axis];
    m.H.block<1, 3>(r, kV) = H_v.row(axis);
    m.H.block<1, 3>(r, kTh) = H_th.row(axis);
    const double sigma_mps = r == 0 ? sideways_sigma_mps : vertical_sigma_mps;
    m.R(r, r) = sigma_mps * sigma_mps;
  }
  return m;
}

}  // namespace navbench::estimator::ins

#include "estimator/ins/nonholonomic_fusion.h"

#include <cmath>

namespace navbench::estimator::ins {

Measurement nonholonomic_measurement(const NominalState& x, bool vertical, double sideways_sigma_mps, double vertical_sigma_mps) {
  const int rows = vertical ? 2 : 1;
  Measurement m("nonholonomic", rows);
  const Mat3 Rt = x.q_nb.toRotationMatrix().transpose();
  const Vec3 v_b = Rt * x.v_n;
  const Mat3 H_v = Rt, H_th = Rt * skew(x.v_n);  // v_b = R^^T Exp(-dtheta) (v^ + dv)
  // sideways: the mount's pitch about the board's y leaves the y axis as it is
  m.residual[0] = -v_b.y();
  m.H.block<1, 3>(0, kV) = H_v.row(1);
  m.H.block<1, 3>(0, kTh) = H_th.row(1);
  m.R(0, 0) = sideways_sigma_mps * sideways_sigma_mps;
  if (vertical) {
    // the carrier's z: row z of R_y(m)^T is (sin m, 0, cos m)
    const double s = std::sin(x.mount_pitch_rad), c = std::cos(x.mount_pitch_rad);
    const Eigen::RowVector3d z_c(s, 0.0, c);
    m.residual[1] = -z_c.dot(v_b);
    m.H.block<1, 3>(1, kV) = z_c * H_v;
    m.H.block<1, 3>(1, kTh) = z_c * H_th;
    m.H(1, kMount) = c * v_b.x() - s * v_b.z();
    m.R(1, 1) = vertical_sigma_mps * vertical_sigma_mps;
  }
  return m;
}

Vec3 carrier_forward_n(const NominalState& x) {
  // R_y(m) e_x = (cos m, 0, -sin m) in the board's axes
  return x.q_nb * Vec3(std::cos(x.mount_pitch_rad), 0.0, -std::sin(x.mount_pitch_rad));
}

}  // namespace navbench::estimator::ins

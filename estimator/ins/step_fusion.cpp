#include "estimator/ins/step_fusion.h"

#include <algorithm>

namespace navbench::estimator::ins {

Measurement step_speed_measurement(const NominalState& x, double cadence_hz, double sigma_mps) {
  Measurement m("step_speed", 1);
  const double speed = std::max(x.v_n.head<2>().norm(), 1e-3);  // direction undefined at rest: any will do
  m.residual[0] = -(speed - x.step_length_m * cadence_hz);
  m.H(0, kV) = x.v_n.x() / speed;
  m.H(0, kV + 1) = x.v_n.y() / speed;
  m.H(0, kStep) = -cadence_hz;
  m.R(0, 0) = sigma_mps * sigma_mps;
  return m;
}

Measurement step_mean_speed_measurement(const RecentMotion& motion, std::size_t n, double step_length_m, double cadence_hz,
                                        double sigma_mps) {
  Measurement m("step_mean_speed", 1);
  const Vec3 v_mean = motion.mean_of_newest(n);
  const double speed = std::max(v_mean.head<2>().norm(), 1e-3);
  m.residual[0] = -(speed - step_length_m * cadence_hz);
  m.H(0, kV) = v_mean.x() / speed;
  m.H(0, kV + 1) = v_mean.y() / speed;
  m.H(0, kStep) = -cadence_hz;
  m.R(0, 0) = sigma_mps * sigma_mps;
  return m;
}

}  // namespace navbench::estimator::ins

#include "estimator/disturbance/gyro_consistency_test.h"

#include <algorithm>
#include <cmath>

#include "common/frames.h"

namespace navbench::estimator {

double GyroConsistencyTest::update(const MagSample& s) {
  if (s.b_b_uT.squaredNorm() == 0) return 0.0;
  const Vec3 measured = s.b_b_uT.normalized();
  if (reference_b_.squaredNorm() == 0) {
    reference_b_ = measured;
    return 0.0;
  }
  // a world-fixed direction seen from a board that turned by q: q^-1 applied to it
  reference_b_ = (rotation_over_step(s.omega_b_rads, s.dt_s).conjugate() * reference_b_).normalized();
  const double k = std::min(1.0, s.dt_s / options_.follow_s);
  recent_rotation_rad_ = (1.0 - k) * recent_rotation_rad_ + s.omega_b_rads.norm() * s.dt_s;
  const double gate_rad = options_.gate_deg * kRadPerDeg + options_.gyro_scale_sigma * recent_rotation_rad_;
  const double score = angle_between(measured, reference_b_) / gate_rad;
  if (score <= 1.0) {
    flagged_s_ = 0.0;
    reference_b_ = (reference_b_ + k * (measured - reference_b_)).normalized();
  } else if ((flagged_s_ += s.dt_s) > options_.reanchor_after_s) {
    reference_b_ = measured;
    flagged_s_ = 0.0;
  }
  return score;
}

}  // namespace navbench::estimator

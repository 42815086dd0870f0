#include "estimator/disturbance/quasi_static_test.h"

#include <cmath>

namespace navbench::estimator {

double QuasiStaticTest::update(const MagSample& s) {
  q_strapdown_ = (q_strapdown_ * rotation_over_step(s.omega_b_rads, s.dt_s)).normalized();
  window_.push_back({q_strapdown_ * s.b_b_uT, q_strapdown_, s.dt_s});
  window_length_s_ += s.dt_s;
  while (window_.size() > 2 && window_length_s_ - window_.front().dt_s >= options_.window_s) {
    window_length_s_ -= window_.front().dt_s;
    window_.pop_front();
  }
  if (window_.size() < 3) return 0.0;
  Vec3 mean = Vec3::Zero();
  for (const Entry& e : window_) mean += e.field_s_uT;
  mean /= static_cast<double>(window_.size());
  double sum_sq = 0.0;
  for (const Entry& e : window_) sum_sq += (e.field_s_uT - mean).squaredNorm();
  const double spread_uT = std::sqrt(sum_sq / static_cast<double>(window_.size()));
  const double rotation_rad = window_.front().q_sb.angularDistance(window_.back().q_sb);
  const double gate_uT = options_.tolerance_uT + options_.gyro_scale_sigma * rotation_rad * mean.norm();
  return spread_uT / gate_uT;
}

}  // namespace navbench::estimator

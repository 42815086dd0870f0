#include "estimator/ins/stride_fusion.h"

#include <algorithm>

namespace navbench::estimator::ins {

// Samples are held less the corrections made before them, and the corrections made since
// are one running sum: a correction costs nothing however many samples are held.
void RecentMotion::push(const Vec3& v_n) {
  ring_[head_] = v_n - corrections_;
  head_ = (head_ + 1) % ring_.size();
  size_ = std::min(size_ + 1, ring_.size());
}

void RecentMotion::correct(const Vec3& dv_n) { corrections_ += dv_n; }

Vec3 RecentMotion::mean_of_newest(std::size_t n) const {
  const std::size_t count = std::min(n, size_);
  if (count == 0) return Vec3::Zero();
  Vec3 sum = Vec3::Zero();
  for (std::size_t i = 0; i < count; ++i) sum += ring_[(head_ + ring_.size() - 1 - i) % ring_.size()];
  return sum / static_cast<double>(count) + corrections_;
}

Measurement stride_vertical_measurement(const RecentMotion& motion, std::size_t n, double sigma_mps) {
  Measurement m("stride_vertical", 1);
  m.residual[0] = -motion.mean_of_newest(n).z();
  m.H(0, kV + 2) = 1.0;
  m.R(0, 0) = sigma_mps * sigma_mps;
  return m;
}

}  // namespace navbench::estimator::ins

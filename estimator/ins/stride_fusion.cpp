#include "estimator/ins/stride_fusion.h"

#include <algorithm>

namespace navbench::estimator::ins {

void RecentMotion::push(const Vec3& v_n) {
  ring_[head_] = v_n;
  head_ = (head_ + 1) % ring_.size();
  size_ = std::min(size_ + 1, ring_.size());
}

void RecentMotion::correct(const Vec3& dv_n) {
  for (std::size_t i = 0; i < size_; ++i) ring_[(head_ + ring_.size() - 1 - i) % ring_.size()] += dv_n;
}

Vec3 RecentMotion::mean_of_newest(std::size_t n) const {
  const std::size_t count = std::max<std::size_t>(1, std::min(n, size_));
  Vec3 sum = Vec3::Zero();
  for (std::size_t i = 0; i < count && i < size_; ++i) sum += ring_[(head_ + ring_.size() - 1 - i) % ring_.size()];
  return sum / static_cast<double>(count);
}

Measurement stride_vertical_measurement(const RecentMotion& motion, std::size_t n, double sigma_mps) {
  Measurement m("stride_vertical", 1);
  m.residual[0] = -motion.mean_of_newest(n).z();
  m.H(0, kV + 2) = 1.0;
  m.R(0, 0) = sigma_mps * sigma_mps;
  return m;
}

}  // namespace navbench::estimator::ins

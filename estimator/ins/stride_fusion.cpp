#include "estimator/ins/stride_fusion.h"

#include <algorithm>

namespace navbench::estimator::ins {

// Samples are held less the corrections made before them, and the corrections made since
// are one running sum: a correction costs nothing however many samples are held.
void RecentMotion::push(const Vec3& v_n, const Vec3& y_n) {
  ring_[head_] = v_n - corrections_;
  side_[head_] = y_n;
  turn_at_push_[head_] = turns_;
  head_ = (head_ + 1) % ring_.size();
  size_ = std::min(size_ + 1, ring_.size());
}

void RecentMotion::correct(const Vec3& dv_n, const Vec3& dtheta_n) {
  corrections_ += dv_n;
  turns_ += dtheta_n;
}

Vec3 RecentMotion::mean_of_newest(std::size_t n) const {
  const std::size_t count = std::min(n, size_);
  if (count == 0) return Vec3::Zero();
  Vec3 sum = Vec3::Zero();
  for (std::size_t i = 0; i < count; ++i) sum += ring_[index_of_newest(i)];
  return sum / static_cast<double>(count) + corrections_;
}

void RecentMotion::add_sideways(std::size_t age, SidewaysMean& sum) const {
  const std::size_t j = index_of_newest(age);
  const Vec3 v_n = ring_[j] + corrections_;
  const Vec3 y_n = side_[j] + (turns_ - turn_at_push_[j]).cross(side_[j]);
  sum.speed_mps += y_n.dot(v_n);
  sum.axis_n += y_n;
  sum.turn_n += y_n.cross(v_n);
}

SidewaysMean RecentMotion::sideways_of_pair(std::size_t age) const {
  SidewaysMean sum;
  if (size_ == 0) return sum;
  add_sideways(0, sum);
  add_sideways(std::min(age, size_ - 1), sum);
  sum.speed_mps *= 0.5;
  sum.axis_n *= 0.5;
  sum.turn_n *= 0.5;
  return sum;
}

Measurement stride_vertical_measurement(const RecentMotion& motion, std::size_t n, double sigma_mps) {
  Measurement m("stride_vertical", 1);
  m.residual[0] = -motion.mean_of_newest(n).z();
  m.H(0, kV + 2) = 1.0;
  m.R(0, 0) = sigma_mps * sigma_mps;
  return m;
}

Measurement step_pair_sideways_measurement(const RecentMotion& motion, std::size_t step_age, double sigma_mps) {
  Measurement m("step_pair_sideways", 1);
  const SidewaysMean mean = motion.sideways_of_pair(step_age);
  m.residual[0] = -mean.speed_mps;
  m.H.block<1, 3>(0, kV) = mean.axis_n.transpose();
  m.H.block<1, 3>(0, kTh) = mean.turn_n.transpose();
  m.R(0, 0) = sigma_mps * sigma_mps;
  return m;
}

}  // namespace navbench::estimator::ins

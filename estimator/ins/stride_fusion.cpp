#include "estimator/ins/stride_fusion.h"

#include <algorithm>
#include <cmath>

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

Vec3 RecentMotion::velocity(std::size_t age) const { return ring_[index_of_newest(std::min(age, size_ - 1))] + corrections_; }

Vec3 RecentMotion::side_axis(std::size_t age) const {
  const std::size_t j = index_of_newest(std::min(age, size_ - 1));
  return side_[j] + (turns_ - turn_at_push_[j]).cross(side_[j]);
}

std::size_t samples_spanning(double duration_s, double dt_s, std::size_t capacity) {
  return std::min(static_cast<std::size_t>(std::max(1.0, std::round(duration_s / dt_s))), std::max<std::size_t>(capacity, 1));
}

std::size_t stride_window(double cadence_hz, double default_stride_s, double dt_s, std::size_t capacity) {
  return samples_spanning(cadence_hz > 0 ? 2.0 / cadence_hz : default_stride_s, dt_s, capacity);
}

Measurement stride_vertical_measurement(const RecentMotion& motion, std::size_t n, double sigma_mps) {
  Measurement m("stride_vertical", 1);
  m.residual[0] = -motion.mean_of_newest(n).z();
  m.H(0, kV + 2) = 1.0;
  m.R(0, 0) = sigma_mps * sigma_mps;
  return m;
}

Measurement step_pair_sideways_measurement(const RecentMotion& motion, std::size_t step_age, const NominalState& x, double dt_s,
                                           const Vec3& g_n, double sigma_mps) {
  Measurement m("step_pair_sideways", 1);
  const Vec3 v0 = motion.velocity(0), y0 = motion.side_axis(0);
  const Vec3 va = motion.velocity(step_age), ya = motion.side_axis(step_age);
  const double tau_s = static_cast<double>(std::min(step_age, motion.size() - 1)) * dt_s;
  const Vec3 W = (v0 - va) - g_n * tau_s;  // the specific force in ENU over tau (m/s)
  m.residual[0] = -0.5 * (y0.dot(v0) + ya.dot(va));
  m.H.block<1, 3>(0, kV) = 0.5 * (y0 + ya).transpose();
  m.H.block<1, 3>(0, kTh) = 0.5 * (y0.cross(v0) + ya.cross(va) + ya.cross(W)).transpose();
  m.H.block<1, 3>(0, kBa) = 0.5 * tau_s * (x.q_nb.conjugate() * ya).transpose();
  m.R(0, 0) = sigma_mps * sigma_mps;
  return m;
}

}  // namespace navbench::estimator::ins

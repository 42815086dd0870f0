#include "estimator/disturbance/hard_iron_tracker.h"

#include <algorithm>
#include <cmath>

#include "common/frames.h"
#include "estimator/disturbance/disturbance_test.h"

namespace navbench::estimator {

namespace {
constexpr double kPairNoise_uT = 0.5;  // 1-sigma of b_k - Delta b_j for the boards' noise (uT): weighs the prior
}

const Vec3& HardIronTracker::update(const Vec3& omega_b_rads, const Vec3& b_b_uT, double dt_s, bool trusted) {
  if (!options_.enabled) return h_b_uT_;
  q_sb_ = (q_sb_ * rotation_over_step(omega_b_rads, dt_s)).normalized();
  t_s_ += dt_s;
  history_.push_back({q_sb_, b_b_uT, t_s_});
  while (history_.size() > 2 && t_s_ - history_[1].t_s >= options_.pair_s) history_.pop_front();
  const double forget = std::exp(-dt_s / options_.memory_s);
  normal_ *= forget;
  rhs_ *= forget;
  const Entry& j = history_.front();
  if (trusted && t_s_ - j.t_s >= options_.pair_s) {
    // a world-fixed vector in board axes at k from the same at j
    const Mat3 delta = (q_sb_.conjugate() * j.q_sb).toRotationMatrix();
    const double angle = std::acos(std::clamp((delta.trace() - 1.0) / 2.0, -1.0, 1.0));
    if (angle >= options_.min_rotation_deg * kRadPerDeg) {
      const Mat3 a = Mat3::Identity() - delta;
      normal_ += a.transpose() * a;
      rhs_ += a.transpose() * (b_b_uT - delta * j.b_b_uT);
    }
  }
  const double prior = (kPairNoise_uT / options_.prior_sigma_uT) * (kPairNoise_uT / options_.prior_sigma_uT);
  h_b_uT_ = (normal_ + prior * Mat3::Identity()).ldlt().solve(rhs_);
  return h_b_uT_;
}

}  // namespace navbench::estimator

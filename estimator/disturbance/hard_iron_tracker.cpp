#include "estimator/disturbance/hard_iron_tracker.h"

#include <algorithm>
#include <cmath>

#include "common/frames.h"
#include "estimator/disturbance/disturbance_test.h"

namespace navbench::estimator {

namespace {
constexpr double kPairNoise_uT = 0.5;  // 1-sigma of b_k - Delta b_j for the boards' noise (uT): weighs the prior
constexpr double kUnstatedPrior_uT = 10.0;  // the prior where neither the options nor the datasheet state one (uT)

double prior_sigma(const HardIronOptions& o, double datasheet_sigma_uT) {
  if (o.prior_sigma_uT > 0) return o.prior_sigma_uT;
  return datasheet_sigma_uT > 0 ? datasheet_sigma_uT : kUnstatedPrior_uT;
}
}  // namespace

HardIronTracker::HardIronTracker(const HardIronOptions& options, double datasheet_sigma_uT)
    : options_(options), prior_sigma_uT_(prior_sigma(options, datasheet_sigma_uT)) {}

const Vec3& HardIronTracker::update(const Vec3& omega_b_rads, const Vec3& b_b_uT, double dt_s, bool trusted) {
  if (!options_.enabled) return h_b_uT_;
  q_sb_ = (q_sb_ * rotation_over_step(omega_b_rads, dt_s)).normalized();
  t_s_ += dt_s;
  path_rad_ += omega_b_rads.norm() * dt_s;
  history_.push_back({q_sb_, b_b_uT, t_s_, path_rad_});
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
      // the pair's error: the field's noise, and the gyro's scale error turning the carried
      // field by its share of all the turning between the two samples. A hand swinging to and
      // fro turns a long way for a small net rotation: such a pair teaches little
      const double turn_error_uT = options_.gyro_scale_sigma * (path_rad_ - j.path_rad) * j.b_b_uT.norm();
      const double weight = kPairNoise_uT * kPairNoise_uT / (kPairNoise_uT * kPairNoise_uT + turn_error_uT * turn_error_uT);
      const Mat3 a = Mat3::Identity() - delta;
      normal_ += weight * a.transpose() * a;
      rhs_ += weight * a.transpose() * (b_b_uT - delta * j.b_b_uT);
    }
  }
  const double prior = (kPairNoise_uT / prior_sigma_uT_) * (kPairNoise_uT / prior_sigma_uT_);
  h_b_uT_ = (normal_ + prior * Mat3::Identity()).ldlt().solve(rhs_);
  return h_b_uT_;
}

}  // namespace navbench::estimator

#include "estimator/attitude/gyro_bias_estimator.h"

#include <algorithm>

#include "common/frames.h"

namespace navbench::estimator {
namespace {

// Measurement weight that makes the variance settle at p when every step adds `process`.
double steady_weight(double p, double process) { return p * p / process + p; }

}  // namespace

GyroBiasEstimator::GyroBiasEstimator(const GyroBiasOptions& options, double dt_s, double accel_tau_s)
    : options_(options), R_lp_(accel_tau_s, dt_s), Rb_lp_(accel_tau_s, dt_s) {
  p0_ = options.sigma_init_dps * options.sigma_init_dps;
  process_ = 0.1 * 0.1 * dt_s / options.forgetting_time_s;
  w_motion_ = steady_weight(options.sigma_motion_dps * options.sigma_motion_dps, process_);
  w_vertical_ = w_motion_ / std::max(options.vertical_forgetting, 1e-10);
  w_rest_ = steady_weight(options.sigma_rest_dps * options.sigma_rest_dps, process_);
  P_ = p0_ * Mat3::Identity();
}

void GyroBiasEstimator::update(const Mat3& R_nb, const Vec3& correction_rate_n_rads, bool at_rest, const Vec3& omega_lowpass_b_rads) {
  const Vec3 bias_dps = bias_b_rads_ * kDegPerRad;
  Eigen::Matrix<double, 9, 1> r;
  r << R_nb(0, 0), R_nb(0, 1), R_nb(0, 2), R_nb(1, 0), R_nb(1, 1), R_nb(1, 2), R_nb(2, 0), R_nb(2, 1), R_nb(2, 2);
  const Eigen::Matrix<double, 9, 1> r_lp = R_lp_.step(r);
  const Eigen::Vector2d Rb_lp = Rb_lp_.step((R_nb * bias_dps).head<2>());
  for (int i = 0; i < 3; ++i)
    if (P_(i, i) < p0_) P_(i, i) += process_;

  Mat3 H;
  Vec3 innovation, weight;
  if (at_rest && options_.at_rest) {
    H = Mat3::Identity();
    innovation = omega_lowpass_b_rads * kDegPerRad - bias_dps;
    weight = Vec3::Constant(w_rest_);
  } else if (options_.in_motion) {
    H << r_lp(0), r_lp(1), r_lp(2), r_lp(3), r_lp(4), r_lp(5), r_lp(6), r_lp(7), r_lp(8);
    // the attitude drifts at R (bias - estimate) and the correction undoes that drift, so
    // R_lp bias = LP(R estimate) - correction rate (horizontal rows; vertical weakly held at 0)
    const Vec3 corr_dps = correction_rate_n_rads * kDegPerRad;
    innovation = Vec3(Rb_lp.x() - corr_dps.x(), Rb_lp.y() - corr_dps.y(), 0.0) - H * bias_dps;
    weight = Vec3(w_motion_, w_motion_, w_vertical_);
  } else {
    return;
  }
  innovation = innovation.cwiseMax(-options_.limit_dps).cwiseMin(options_.limit_dps);
  const Mat3 S = H * P_ * H.transpose() + Mat3(weight.asDiagonal());
  const Mat3 K = P_ * H.transpose() * S.inverse();
  const Vec3 new_bias_dps = (bias_dps + K * innovation).cwiseMax(-options_.limit_dps).cwiseMin(options_.limit_dps);
  P_ -= K * H * P_;
  bias_b_rads_ = new_bias_dps / kDegPerRad;
}

double GyroBiasEstimator::sigma_dps() const {
  // largest absolute row sum bounds the largest eigenvalue (Gershgorin)
  const double bound = P_.cwiseAbs().rowwise().sum().maxCoeff();
  return std::sqrt(std::min(bound, p0_));
}

}  // namespace navbench::estimator

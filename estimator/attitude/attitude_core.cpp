#include "estimator/attitude/attitude_core.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace navbench::estimator {
namespace {

double wrap(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

Quat about_up(double angle_rad) { return Quat(Eigen::AngleAxisd(angle_rad, Vec3::UnitZ())); }

}  // namespace

AttitudeCore::AttitudeCore(const AttitudeCoreOptions& options, double dt_s, double mag_zero_sigma_uT)
    : options_(options),
      rest_(options.rest, dt_s),
      bias_(options.bias, dt_s, options.accel_tau_s),
      field_(options.field, dt_s),
      accel_lp_(options.accel_tau_s, dt_s),
      k_mag_(first_order_gain(options.mag_tau_s, dt_s)) {
  if (options_.gate == "none") options_.reject_disturbances = false;
  else if (options_.gate != "builtin")
    gate_ = std::make_unique<DisturbanceMonitor>(options_.gate, options_.gate_tests, PlaceField{}, mag_zero_sigma_uT);
}

Quat AttitudeCore::q_nb_6d() const { return (q_level_ * q_strapdown_).normalized(); }

Quat AttitudeCore::q_nb() const { return (about_up(heading_offset_rad_) * q_nb_6d()).normalized(); }

void AttitudeCore::update(const Vec3& omega_b_rads, const Vec3& f_b_mps2, const Vec3* b_b, double dt_s) {
  rest_.update(omega_b_rads, f_b_mps2);
  const Vec3 omega = omega_b_rads - bias_.bias_b_rads();
  if (const double angle = omega.norm() * dt_s; angle > 0)
    q_strapdown_ = (q_strapdown_ * Quat(Eigen::AngleAxisd(angle, omega.normalized()))).normalized();
  if (f_b_mps2.squaredNorm() > 0) level(f_b_mps2, dt_s);
  if (b_b && b_b->squaredNorm() > 0) {
    if (!gate_) {
      correct_heading(*b_b, dt_s);
    } else {
      // the test's hard-iron estimate serves the test only: a wrong one (a source it learnt as
      // the board's own, BROAD trials 30 and 31) would turn every heading after it
      gate_score_ = gate_->update(omega, f_b_mps2, *b_b, dt_s).score;
      correct_heading(*b_b, dt_s);
    }
  }
}

void AttitudeCore::level(const Vec3& f_b_mps2, double dt_s) {
  const Vec3 f_strapdown = accel_lp_.step(q_strapdown_ * f_b_mps2);
  const Vec3 up = (q_level_ * f_strapdown).normalized();
  // the rotation taking the filtered specific force onto up, about a horizontal axis
  const Quat correction = Quat::FromTwoVectors(up, Vec3::UnitZ());
  q_level_ = (correction * q_level_).normalized();
  const Eigen::AngleAxisd aa(correction);
  const Vec3 correction_rate_n = dt_s > 0 ? Vec3(aa.axis() * aa.angle() / dt_s) : Vec3(Vec3::Zero());
  bias_.update(q_nb_6d().toRotationMatrix(), correction_rate_n, rest_.at_rest(), rest_.omega_lowpass_b_rads());
}

void AttitudeCore::correct_heading(const Vec3& b_b, double dt_s) {
  const Vec3 field_level = q_nb_6d() * b_b;
  field_.update(field_level, rest_.omega_lowpass_b_rads().norm());
  // heading offset that puts the field's horizontal part on north (+y)
  const double measured = std::atan2(field_level.x(), field_level.y());
  if (!heading_started_) {
    heading_started_ = true;
    heading_offset_rad_ = measured;  // start from the first sample, as the data sets expect
    field_.accept(field_level);
    heading_samples_ = 1;
    return;
  }
  if (!options_.use_magnetometer) return;
  double k = k_mag_;
  if (options_.reject_disturbances) {
    const bool disturbed = gate_ ? gate_score_ > 1.0 : field_.disturbed();
    const double deviation = gate_ ? gate_score_ : field_.deviation();
    if (disturbed) {
      if (rejected_s_ <= options_.max_rejection_s) {
        rejected_s_ += dt_s;
        // a field just over the edge keeps some of the gain, one twice as far off none
        k *= options_.disturbed_gain * std::clamp(2.0 - deviation, 0.0, 1.0);
      } else {
        k /= options_.rejection_factor;
      }
    } else {
      rejected_s_ = std::max(rejected_s_ - options_.rejection_factor * dt_s, 0.0);
    }
  }
  // fast start: the running mean of the first tau seconds of disagreement
  ++heading_samples_;
  const double start_gain = 1.0 / static_cast<double>(heading_samples_);
  if (start_gain * options_.mag_tau_s >= dt_s && k > 0) k = std::max(k, start_gain);
  heading_offset_rad_ = wrap(heading_offset_rad_ + k * wrap(measured - heading_offset_rad_));
}

}  // namespace navbench::estimator

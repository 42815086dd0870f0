#include "estimator/attitude_filter.h"

#include <cmath>
#include <numbers>

namespace navbench::estimator {
namespace {

double wrap(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

}  // namespace

AttitudeFilter::AttitudeFilter(const Vec3& gravity_b, const Vec3& field_b, const Vec3& omega0_b, AttitudeFilterGains gains)
    : q_nb_(Quat::FromTwoVectors(gravity_b.normalized(), Vec3::UnitZ())),
      field_reference_uT_(field_b.norm()),
      // proportional 1 / tau, integral (gyro bias) 1 / (4 tau^2): critically damped
      kp_tilt_(1.0 / gains.tilt_time_s),
      ki_tilt_(kp_tilt_ * kp_tilt_ / 4.0),
      kp_heading_(1.0 / gains.heading_time_s),
      ki_heading_(kp_heading_ * kp_heading_ / 4.0),
      kp_field_(gains.field_vector_time_s > 0 ? 1.0 / gains.field_vector_time_s : 0.0),
      ki_field_(kp_field_ * kp_field_ / 4.0),
      previous_omega_b_(omega0_b) {
  reference_angle_ = field_angle(field_b);
  field_direction_n_ = (q_nb_ * field_b).normalized();
}

double AttitudeFilter::field_angle(const Vec3& b_b) const {
  const Vec3 b_n = q_nb_ * b_b;
  return std::atan2(b_n.y(), b_n.x());
}

double AttitudeFilter::heading_innovation(const Vec3& b_b) const { return wrap(field_angle(b_b) - reference_angle_); }

void AttitudeFilter::update(const Vec3& omega_b, const Vec3& f_b, std::optional<double> heading_innovation, double dt_s,
                            const Vec3* field_b) {
  // errors as body-frame rotations: tilt from the accelerometer, heading from the magnetometer
  const Vec3 up_b = q_nb_.conjugate() * Vec3::UnitZ();
  const Vec3 tilt_error = f_b.norm() > 1.0 ? Vec3(f_b.normalized().cross(up_b)) : Vec3(Vec3::Zero());
  const Vec3 heading_error = heading_innovation ? Vec3(-*heading_innovation * up_b) : Vec3(Vec3::Zero());
  const Vec3 field_error = field_b && kp_field_ > 0 && field_b->norm() > 0
                               ? Vec3(field_b->normalized().cross(q_nb_.conjugate() * field_direction_n_))
                               : Vec3(Vec3::Zero());
  bias_correction_b_ += (ki_tilt_ * tilt_error + ki_heading_ * heading_error + ki_field_ * field_error) * dt_s;
  const Vec3 increment = 0.5 * (previous_omega_b_ + omega_b) * dt_s;
  const Vec3 coning = previous_increment_.cross(increment) / 12.0;
  previous_omega_b_ = omega_b;
  previous_increment_ = increment;
  const Vec3 rotation = increment + coning + (kp_tilt_ * tilt_error + kp_heading_ * heading_error + kp_field_ * field_error + bias_correction_b_) * dt_s;
  if (rotation.norm() > 0) q_nb_ = (q_nb_ * Quat(Eigen::AngleAxisd(rotation.norm(), rotation.normalized()))).normalized();
}

void AttitudeFilter::reanchor_heading(double heading_innovation) {
  q_nb_ = (Quat(Eigen::AngleAxisd(-heading_innovation, Vec3::UnitZ())) * q_nb_).normalized();
}

}  // namespace navbench::estimator

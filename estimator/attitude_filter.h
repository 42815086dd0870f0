#pragma once
// A complementary attitude filter (Mahony's form) on the board's gyro, accelerometer and
// magnetometer: the gyro propagates (trapezoidal increments with the two-sample coning
// correction), the accelerometer slowly levels (a levelled accelerometer alone tilts by
// degrees while walking, and at a 63.5 deg dip each degree of tilt is two of heading), and
// the magnetometer slowly corrects the heading when the caller trusts it. Integral terms
// estimate the residual gyro bias. The navigation frame is level with an arbitrary heading:
// the board's heading at the start (only changes of heading are known without declination).
#include <optional>

#include "common/frames.h"

namespace navbench::estimator {

struct AttitudeFilterGains {
  double tilt_time_s = 5.0;     // time constant of the accelerometer's tilt correction (s)
  double heading_time_s = 2.0;  // time constant of the magnetometer's heading correction (s)
  // time constant of the magnetometer's full-vector correction (s); 0 = off. The field dips
  // 64 deg at Zurich and the magnetometer does not see acceleration, so its direction is
  // the better tilt sensor on a moving board; only rotation about the field line is left
  // to the gyro and the (slow) accelerometer.
  double field_vector_time_s = 0.0;
};

class AttitudeFilter {
 public:
  // Starts level from the mean specific force and field of a static start (board frame).
  AttitudeFilter(const Vec3& gravity_b, const Vec3& field_b, const Vec3& omega0_b, AttitudeFilterGains gains);
  // The magnetometer's heading minus the propagated one (rad, wrapped to +-pi).
  double heading_innovation(const Vec3& b_b) const;
  double field_reference_uT() const { return field_reference_uT_; }
  // One sample: the innovation corrects the heading when given (trusted), not when nullopt;
  // field_b (uT), when given, is used as a full vector (field_vector_time_s).
  void update(const Vec3& omega_b, const Vec3& f_b, std::optional<double> heading_innovation, double dt_s,
              const Vec3* field_b = nullptr);
  // Turns the heading by the innovation at once (after the gyro has run alone too long).
  void reanchor_heading(double heading_innovation);
  const Quat& q_nb() const { return q_nb_; }

 private:
  double field_angle(const Vec3& b_b) const;  // field direction counter-clockwise from x (rad)
  Quat q_nb_;
  double reference_angle_ = 0.0, field_reference_uT_ = 0.0;
  double kp_tilt_, ki_tilt_, kp_heading_, ki_heading_, kp_field_, ki_field_;
  Vec3 field_direction_n_;  // the static start's field direction in the navigation frame
  Vec3 bias_correction_b_ = Vec3::Zero();  // integral term: minus the residual gyro bias (rad/s)
  Vec3 previous_omega_b_, previous_increment_ = Vec3::Zero();
};

}  // namespace navbench::estimator

#pragma once
// The aided INS's state, split the error-state way (Sola, "Quaternion kinematics for the
// error-state Kalman filter", 2017): a nominal state integrated by the strapdown
// mechanisation (strapdown.h) and a small error state the Kalman filter estimates and folds
// back in. Frames: n is ENU at the session's origin, b the board's axes.
//
// Sensor model the filter assumes, per axis of the board:
//   f_meas     = (1 + ka) f_true     + ba   (accelerometer, m/s^2)
//   omega_meas = (1 + kg) omega_true + bg   (gyro, rad/s)
// after the datasheet's nominal zero, sensitivity and the seed's temperature correction.
//
// Error convention (true = nominal (+) error): p = p^ + dp, v = v^ + dv,
// q_nb = Exp(dtheta) * q^_nb (dtheta in n: a rotation of the navigation frame's estimate),
// biases, scales, the step length, the GNSS receiver's slowly varying position error and the
// magnetometer's hard iron and sensitivity errors and a wheeled carrier's mount pitch add.
#include <Eigen/Core>

#include "common/frames.h"

namespace navbench::estimator::ins {

constexpr int kP = 0, kV = 3, kTh = 6, kBa = 9, kBg = 12, kKa = 15, kKg = 18, kStep = 21, kGnss = 22, kMag = 25, kMagScale = 28,
              kMount = 31;
constexpr int kStates = 32;
using ErrorVec = Eigen::Matrix<double, kStates, 1>;
using ErrorCov = Eigen::Matrix<double, kStates, kStates>;

struct NominalState {
  Vec3 p_n = Vec3::Zero();      // position (m)
  Vec3 v_n = Vec3::Zero();      // velocity (m/s)
  Quat q_nb = Quat::Identity(); // attitude, board to ENU
  Vec3 ba_b = Vec3::Zero();     // accelerometer bias (m/s^2)
  Vec3 bg_b = Vec3::Zero();     // gyro bias (rad/s)
  Vec3 ka_b = Vec3::Zero();     // accelerometer scale error (1)
  Vec3 kg_b = Vec3::Zero();     // gyro scale error (1)
  double step_length_m = 0.7;   // the walker's step length (m), learned while fixes come
  // the receiver's correlated position error (multipath, atmosphere), ENU (m): a first-order
  // Gauss-Markov process that known reference points and the inertial track expose
  Vec3 gnss_error_n = Vec3::Zero();
  // the magnetometer's hard iron against the datasheet zero: the board's own magnetised steel
  // and currents, a field that turns with the board, board axes (uT)
  Vec3 hard_iron_b_uT = Vec3::Zero();
  // the magnetometer's sensitivity error per axis against the datasheet's (1): a part's
  // tolerance and its temperature coefficient; turning with the board, it reads as a hard iron
  // that changes with the heading (on the seed's board up to 8 %: 1.7 uT of the 21 uT field)
  Vec3 mag_scale_b = Vec3::Zero();
  // how a wheeled carrier's axes sit in the board's (the accelerometer triad's, whose attitude
  // the filter holds): turned about the board's y axis by this pitch (rad, positive turns the
  // carrier's x towards the board's -z). The board's own tilt on its mount and the triad's
  // misalignment (the thesis board: 1 % per axis) make it; the carrier's no-vertical-speed
  // constraint holds in the carrier's axes, not the board's (nonholonomic_fusion.h)
  double mount_pitch_rad = 0.0;
};

// The earth field the magnetometer saw: its reading less the hard iron, over its sensitivity.
inline Vec3 earth_field_b(const NominalState& x, const Vec3& b_meas_b) {
  return (b_meas_b - x.hard_iron_b_uT).cwiseQuotient(Vec3::Ones() + x.mag_scale_b);
}

Mat3 skew(const Vec3& v);
Quat rotation_from_vector(const Vec3& rotation_vector_rad);  // Exp: axis * angle -> quaternion

// x (+) dx: the error folded into the nominal state.
NominalState inject(const NominalState& x, const ErrorVec& dx);
// a (-) b: the error that takes b to a, inject(b, difference(a, b)) == a.
ErrorVec difference(const NominalState& a, const NominalState& b);

// The sensor readings corrected by the state's biases and scales: the true rate and force.
inline Vec3 true_rate_b(const NominalState& x, const Vec3& omega_meas_b) {
  return (omega_meas_b - x.bg_b).cwiseQuotient(Vec3::Ones() + x.kg_b);
}
inline Vec3 true_force_b(const NominalState& x, const Vec3& f_meas_b) {
  return (f_meas_b - x.ba_b).cwiseQuotient(Vec3::Ones() + x.ka_b);
}

}  // namespace navbench::estimator::ins

#pragma once
// The attitude core every navbench orientation estimate is built on: the orientation
// filters, and the aided INS's attitude. Its structure follows the VQF paper (Laidig and
// Seel, Information Fusion 91, 2023), written anew here:
//  - the gyro (bias removed) is integrated alone into a strapdown attitude;
//  - the accelerometer is low-passed in that strapdown frame, where the sensor's rotation is
//    already taken out, so the filter removes accelerations and not turns; the levelling
//    rotation that brings the filtered vector upright is applied in full;
//  - the magnetometer only ever turns the heading (inclination stays the accelerometer's),
//    through a first-order filter on the heading offset, paused while the field's norm or
//    dip say it is disturbed (magnetic_reference.h);
//  - the gyro bias is estimated at rest and, through the levelling corrections, in motion
//    (gyro_bias_estimator.h).
// Frames: n is ENU with north the horizontal direction of the field (magnetic north: no
// declination is known for imported data); b is the sensor frame.
#include <memory>
#include <optional>
#include <string>

#include "common/frames.h"
#include "estimator/attitude/butterworth_lowpass.h"
#include "estimator/attitude/gyro_bias_estimator.h"
#include "estimator/attitude/magnetic_reference.h"
#include "estimator/attitude/rest_detector.h"
#include "estimator/disturbance/disturbance_monitor.h"

namespace navbench::estimator {

struct AttitudeCoreOptions {
  double accel_tau_s = 3.0;         // time constant of the accelerometer low-pass: the inclination correction (s)
  double mag_tau_s = 9.0;           // time constant of the heading correction (s)
  bool use_magnetometer = true;     // 9D (true) or 6D (false: heading from the gyro after the first sample)
  bool reject_disturbances = true;  // pause the heading correction while the field is disturbed
  double max_rejection_s = 60.0;    // after this much paused time, correct again at reduced gain (s)
  double rejection_factor = 2.0;    // the gain divisor then, and how much faster the pause budget refills (1)
  // VQF pauses the heading correction while the field is disturbed; here a field just over the
  // tolerance keeps this fraction of the gain, falling to none at twice the tolerance: a small
  // deviation means a small heading error, smaller than the gyro drifts through a long pause
  // (BROAD trial 36, a magnet at 5 cm: +8-15 % |B| for a minute, the gyro 6 deg off in 30 s).
  // Chosen on the 11 shipped BROAD trials with the 9 s heading time constant (0 = VQF: mean
  // 2.02 deg, 0.25: 2.01, 0.5: 2.04); the SI recordings' filters take 1.0 with 25 s
  // (si_recording_attitude_defaults, imu_registry.cpp).
  double disturbed_gain = 0.25;     // fraction of the gain kept just over the tolerance (1); 0 = paused
  // What says the field is disturbed: "builtin" (the norm-and-dip reference below, as VQF),
  // or one of the disturbance tests (disturbance/disturbance_monitor.h), its score taking the
  // place of the reference's deviation; "none" never pauses (the same as reject_disturbances
  // false).
  std::string gate = "builtin";
  RestDetectorOptions rest;
  GyroBiasOptions bias;
  MagneticReferenceOptions field;
  DisturbanceTestOptions gate_tests;

  template <class V> void visit(V& v) {
    v("accel_tau_s", accel_tau_s, "time constant of the accelerometer low-pass: the inclination correction (s)", 0.01, 1e4);
    v("mag_tau_s", mag_tau_s, "time constant of the heading correction (s)", 0.01, 1e6);
    v("use_magnetometer", use_magnetometer, "9D (true) or 6D (false: heading from the gyro after the first sample)");
    v("reject_disturbances", reject_disturbances, "pause the heading correction while the field is disturbed");
    v("max_rejection_s", max_rejection_s, "after this much paused time, correct again at reduced gain (s)", 0.0, 1e6);
    v("rejection_factor", rejection_factor, "the gain divisor then, and how much faster the pause budget refills (1)", 1.0, 1e3);
    v("disturbed_gain", disturbed_gain, "fraction of the heading gain kept when the field is just over the tolerance, none at twice it (1); 0 = paused as in VQF", 0.0, 1.0);
    v("gate", gate, "what says the field is disturbed: builtin, none, field-norm, dip-angle, quasi-static, gyro-consistency, combined");
    v("rest", rest, "rest detection");
    v("bias", bias, "gyro bias estimation");
    v("field", field, "the builtin magnetic disturbance detection");
    v("gate_tests", gate_tests, "the disturbance tests' parameters when gate names one");
  }
};

class AttitudeCore {
 public:
  // mag_zero_sigma_uT: the board's datasheet zero of the magnetometer (uT; 0: not stated),
  // the prior of the gate's hard-iron estimate when options.gate names a disturbance test
  AttitudeCore(const AttitudeCoreOptions& options, double dt_s, double mag_zero_sigma_uT = 0.0);
  // One sample: rate (rad/s), specific force (m/s^2), field (any unit; nullptr: none), and
  // the time since the previous sample (s).
  void update(const Vec3& omega_b_rads, const Vec3& f_b_mps2, const Vec3* b_b, double dt_s);
  Quat q_nb() const;     // with the heading correction (9D)
  Quat q_nb_6d() const;  // levelled, heading from the gyro alone
  bool at_rest() const { return rest_.at_rest(); }
  bool field_disturbed() const { return gate_ ? gate_score_ > 1.0 : field_.disturbed(); }
  const Vec3& gyro_bias_b_rads() const { return bias_.bias_b_rads(); }
  double gyro_bias_sigma_dps() const { return bias_.sigma_dps(); }

 private:
  void level(const Vec3& f_b_mps2, double dt_s);
  void correct_heading(const Vec3& b_b, double dt_s);

  AttitudeCoreOptions options_;
  RestDetector rest_;
  GyroBiasEstimator bias_;
  MagneticReference field_;
  std::unique_ptr<DisturbanceMonitor> gate_;  // set when options.gate names a disturbance test
  double gate_score_ = 0.0;
  ButterworthLowpass<3> accel_lp_;
  double k_mag_;
  Quat q_strapdown_ = Quat::Identity();  // gyro integration: sensor to strapdown frame
  Quat q_level_ = Quat::Identity();      // strapdown frame to the levelled frame
  double heading_offset_rad_ = 0.0;      // levelled frame to ENU, about up
  double rejected_s_ = 0.0;
  long heading_samples_ = 0;             // magnetometer samples so far (fast start: gain >= 1/N)
  bool heading_started_ = false;
};

}  // namespace navbench::estimator

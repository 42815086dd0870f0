#pragma once
// The gyro bias as a three-state Kalman filter (after the VQF paper, Laidig and Seel 2023).
// At rest the low-passed rate measures the bias directly. In motion the accelerometer's
// inclination correction measures it: the horizontal rate the correction had to apply,
// low-passed like the accelerometer, is the horizontal part of R_nb * bias; the vertical part
// is unobservable without the magnetometer and is only weakly held (vertical forgetting).
// Variances are in (deg/s)^2.
#include "common/frames.h"
#include "estimator/attitude/butterworth_lowpass.h"

namespace navbench::estimator {

struct GyroBiasOptions {
  double sigma_init_dps = 0.5;         // prior 1-sigma of each axis (deg/s)
  double forgetting_time_s = 100.0;    // time in which the variance grows back by (0.1 deg/s)^2 (s)
  double limit_dps = 2.0;              // the estimate and each innovation are clipped to +-this (deg/s)
  double sigma_motion_dps = 0.1;       // steady-state 1-sigma the motion updates reach (deg/s)
  double vertical_forgetting = 1e-4;   // weight of the vertical axis in motion, relative to the horizontal (1)
  double sigma_rest_dps = 0.03;        // steady-state 1-sigma the rest updates reach (deg/s)
  bool in_motion = true;               // estimate during motion
  bool at_rest = true;                 // estimate at rest

  template <class V> void visit(V& v) {
    v("sigma_init_dps", sigma_init_dps, "prior 1-sigma of each axis (deg/s)", 1e-6, 100.0);
    v("forgetting_time_s", forgetting_time_s, "time in which the variance grows back by (0.1 deg/s)^2 (s)", 1e-3, 1e6);
    v("limit_dps", limit_dps, "the estimate and each innovation are clipped to +-this (deg/s)", 0.0, 100.0);
    v("sigma_motion_dps", sigma_motion_dps, "steady-state 1-sigma the motion updates reach (deg/s)", 1e-6, 100.0);
    v("vertical_forgetting", vertical_forgetting, "weight of the vertical axis in motion, relative to the horizontal (1)", 0.0, 1.0);
    v("sigma_rest_dps", sigma_rest_dps, "steady-state 1-sigma the rest updates reach (deg/s)", 1e-6, 100.0);
    v("in_motion", in_motion, "estimate the bias during motion");
    v("at_rest", at_rest, "estimate the bias at rest");
  }
};

class GyroBiasEstimator {
 public:
  GyroBiasEstimator(const GyroBiasOptions& options, double dt_s, double accel_tau_s);
  // One accelerometer step: R_nb of the current 6D attitude, the inclination correction
  // rate the accelerometer just applied (navigation frame, rad/s), the rest state and the
  // low-passed rate at rest.
  void update(const Mat3& R_nb, const Vec3& correction_rate_n_rads, bool at_rest, const Vec3& omega_lowpass_b_rads);
  const Vec3& bias_b_rads() const { return bias_b_rads_; }
  double sigma_dps() const;  // worst-direction 1-sigma (deg/s)

 private:
  GyroBiasOptions options_;
  double p0_, process_, w_motion_, w_vertical_, w_rest_;
  Vec3 bias_b_rads_ = Vec3::Zero();
  Mat3 P_;
  ButterworthLowpass<9> R_lp_;
  ButterworthLowpass<2> Rb_lp_;
};

}  // namespace navbench::estimator

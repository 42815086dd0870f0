#pragma once
// Rest: the gyro and accelerometer each stay within a small band around their own low-pass
// value for a minimum time, and the low-passed rate is small enough to be a bias. At rest
// the low-passed rate is a direct measurement of the gyro bias.
#include "common/frames.h"
#include "estimator/attitude/butterworth_lowpass.h"

namespace navbench::estimator {

struct RestDetectorOptions {
  double filter_tau_s = 0.5;     // time constant of the low-pass the samples are compared with (s)
  double gyro_band_dps = 2.0;    // largest deviation of the rate from its low-pass at rest (deg/s)
  double accel_band_mps2 = 0.5;  // largest deviation of the specific force from its low-pass at rest (m/s^2)
  double min_duration_s = 1.5;   // time within both bands before rest is declared (s)
  double bias_limit_dps = 2.0;   // a low-passed rate above this is motion, not bias (deg/s)

  template <class V> void visit(V& v) {
    v("filter_tau_s", filter_tau_s, "time constant of the low-pass the samples are compared with (s)", 0.01, 100.0);
    v("gyro_band_dps", gyro_band_dps, "largest deviation of the rate from its low-pass at rest (deg/s)", 0.0, 100.0);
    v("accel_band_mps2", accel_band_mps2, "largest deviation of the specific force from its low-pass at rest (m/s^2)", 0.0, 100.0);
    v("min_duration_s", min_duration_s, "time within both bands before rest is declared (s)", 0.0, 100.0);
    v("bias_limit_dps", bias_limit_dps, "a low-passed rate above this is motion, not bias (deg/s)", 0.0, 100.0);
  }
};

class RestDetector {
 public:
  RestDetector(const RestDetectorOptions& options, double dt_s);
  void update(const Vec3& omega_b_rads, const Vec3& f_b_mps2);
  bool at_rest() const { return at_rest_; }
  const Vec3& omega_lowpass_b_rads() const { return gyro_lp_.value(); }

 private:
  RestDetectorOptions options_;
  double dt_s_;
  ButterworthLowpass<3> gyro_lp_, accel_lp_;
  double still_s_ = 0.0;
  bool at_rest_ = false;
};

}  // namespace navbench::estimator

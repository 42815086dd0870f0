#include "estimator/attitude/rest_detector.h"

#include "common/frames.h"

namespace navbench::estimator {

RestDetector::RestDetector(const RestDetectorOptions& options, double dt_s)
    : options_(options), dt_s_(dt_s), gyro_lp_(options.filter_tau_s, dt_s), accel_lp_(options.filter_tau_s, dt_s) {}

void RestDetector::update(const Vec3& omega_b_rads, const Vec3& f_b_mps2) {
  const Vec3 gyro_lp = gyro_lp_.step(omega_b_rads);
  const Vec3 accel_lp = accel_lp_.step(f_b_mps2);
  const bool gyro_still = (omega_b_rads - gyro_lp).norm() < options_.gyro_band_dps * kRadPerDeg &&
                          gyro_lp.cwiseAbs().maxCoeff() <= options_.bias_limit_dps * kRadPerDeg;
  const bool accel_still = (f_b_mps2 - accel_lp).norm() < options_.accel_band_mps2;
  if (gyro_still && accel_still) {
    still_s_ += dt_s_;
  } else {
    still_s_ = 0.0;
  }
  at_rest_ = still_s_ >= options_.min_duration_s;
}

}  // namespace navbench::estimator

#pragma once
// A disturbance test as a detector or a gate uses it: the field's hard iron tracked from the
// gyro and removed (hard_iron_tracker.h, learning only while the test trusts the field), the
// test's score on the corrected sample, and a peak hold, so that a score that flickers about
// its gate while a source passes makes one alarm and not a dozen.
#include <deque>
#include <memory>
#include <string>

#include "estimator/disturbance/disturbance_tests.h"
#include "estimator/disturbance/hard_iron_tracker.h"

namespace navbench::estimator {

class DisturbanceMonitor {
 public:
  // mag_zero_sigma_uT: the board's datasheet zero of the magnetometer, 1-sigma (uT; 0: not
  // stated), the hard-iron estimate's prior unless the options set one
  DisturbanceMonitor(const std::string& test, const DisturbanceTestOptions& options, const PlaceField& place,
                     double mag_zero_sigma_uT = 0.0);
  struct Verdict {
    double score = 0.0;               // the test's score, held over options.hold_s (> 1: disturbed)
    Vec3 b_b_uT = Vec3::Zero();       // the field with the hard-iron estimate removed (uT)
  };
  Verdict update(const Vec3& omega_b_rads, const Vec3& f_b_mps2, const Vec3& b_b_uT, double dt_s);

 private:
  std::unique_ptr<DisturbanceTest> test_;
  HardIronTracker hard_iron_;
  double hold_s_;
  std::deque<std::pair<double, double>> recent_;  // (time, raw score) over the hold
  double t_s_ = 0.0, last_score_ = 0.0;
};

}  // namespace navbench::estimator

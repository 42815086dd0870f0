#pragma once
// What an estimator learned about the board and its user that outlives the recording (the
// seed's "ongoing calibration", sec 7.3): biases, scale errors, the magnetometer's hard iron
// and the walker's step length, each with its 1-sigma, in SI against the datasheet's nominal
// values. `estimate --calibration-out FILE` writes it (calibration.json, docs/formats.md), and
// `--calibration-in FILE` gives it to the next recording's estimator as its prior, which
// forgets part of it on the way (docs/ins.md: a new power-up moves the zeros).
#include <string>

#include "common/frames.h"

namespace navbench::estimator {

struct CarriedValue3 {
  Vec3 value = Vec3::Zero();
  Vec3 sigma = Vec3::Zero();
};

struct CarriedCalibration {
  std::string board;                 // the preset it was learned on; another board's is refused
  CarriedValue3 accel_bias_mps2;     // against the datasheet zero (m/s^2)
  CarriedValue3 accel_scale_error;   // (1)
  CarriedValue3 gyro_bias_rads;      // against the datasheet zero (rad/s)
  CarriedValue3 gyro_scale_error;    // (1)
  CarriedValue3 mag_hard_iron_uT;    // against the datasheet zero (uT)
  // the magnetometer's sensitivity error per axis against the datasheet's (1); files written
  // before it was learned lack it: then it is not carried (sigma 0)
  CarriedValue3 mag_scale_error;
  double step_length_m = 0.0, step_length_sigma_m = 0.0;  // 0: not learned (no walk)
  int recordings = 1;                // how many recordings it has been carried through (1)
};

}  // namespace navbench::estimator

#pragma once
// An estimate's calibration against the answer key, computed once for the scores and the
// report: per triad and axis, the scale error relative to the true sensitivity and the
// bias error in counts. A bias counted at the recording's mean input (a parallel board's
// accelerometer offsets hold the mean gravity projection) is compared with the true zero
// plus the true sensitivity times the mean input over the truth.
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/truth.h"
#include "estimator/estimate.h"

namespace navbench::bench {

struct AxisCalibrationError {
  std::string triad;  // accel | gyro | mag
  char axis = 'x';
  double estimated_scale = 0.0, true_scale = 0.0;  // SI unit per count
  double estimated_bias_counts = 0.0, true_bias_counts = 0.0;
  double scale_sigma = 0.0, bias_sigma_counts = 0.0;  // the estimator's 1-sigma
  double scale_err_pct() const { return 100.0 * (estimated_scale / true_scale - 1.0); }
  // The estimator's own 1-sigma is 5 % of its value or more: the data did not determine the
  // scale (a prior came back, a turning walk's axis); its "error" would be meaningless.
  bool scale_determined() const { return scale_sigma < kUndeterminedScaleFraction * std::abs(estimated_scale); }
  static constexpr double kUndeterminedScaleFraction = 0.05;
  double bias_err_counts() const { return estimated_bias_counts - true_bias_counts; }
};

// The true inputs in board axes, averaged over the truth (SI units).
struct MeanInputs {
  Vec3 f_b_mps2 = Vec3::Zero(), omega_b_rads = Vec3::Zero();
};
MeanInputs mean_inputs(const Truth& truth);

// meta: the answer folder's meta.json (its "answer_key"); empty when it holds no key.
std::vector<AxisCalibrationError> calibration_errors(const estimator::Calibration& calibration, const nlohmann::json& meta,
                                                     const MeanInputs& truth);
inline std::vector<AxisCalibrationError> calibration_errors(const estimator::Calibration& calibration, const nlohmann::json& meta,
                                                            const Truth& truth) {
  return calibration_errors(calibration, meta, mean_inputs(truth));
}

}  // namespace navbench::bench

// calibration_errors against hand-computed cases: an estimate equal to the answer key has no
// error; a bias counted at the mean input is compared with zero + sensitivity * mean input.
#include <gtest/gtest.h>

#include "bench/calibration_errors.h"
#include "common/board_datasheet.h"

namespace navbench::bench {
namespace {

nlohmann::json meta_with_accel(const Vec3& zero, const Vec3& counts_per_g) {
  nlohmann::json key;
  key["accel"] = {{"zero_counts", {zero.x(), zero.y(), zero.z()}}, {"counts_per_unit", {counts_per_g.x(), counts_per_g.y(), counts_per_g.z()}}};
  return {{"answer_key", key}};
}

Truth resting_truth(const Vec3& f_b) {
  Truth truth;
  for (int k = 0; k < 10; ++k) {
    TruthSample s;
    s.t_ns = k * 1000000;
    s.f_b = f_b;
    truth.samples.push_back(s);
  }
  return truth;
}

TEST(CalibrationErrors, TheAnswerKeyItselfHasNoError) {
  const Vec3 zero(2040, 2041, 1979), cpu(140, 141, -139);
  estimator::Calibration cal;
  cal.accel.emplace();
  cal.accel->bias_counts = zero;
  for (int a = 0; a < 3; ++a) cal.accel->scale_si_per_count[a] = kStandardGravity_mps2 / cpu[a];
  const auto errors = calibration_errors(cal, meta_with_accel(zero, cpu), resting_truth(Vec3(0, 0, 9.8)));
  ASSERT_EQ(errors.size(), 3u);
  for (const auto& e : errors) {
    EXPECT_NEAR(e.scale_err_pct(), 0.0, 1e-12) << e.axis;
    EXPECT_NEAR(e.bias_err_counts(), 0.0, 1e-12) << e.axis;
  }
}

TEST(CalibrationErrors, AMeanInputBiasHoldsTheMeanGravityProjection) {
  const Vec3 zero(2040, 2040, 1980), cpu(140, 140, 140);
  estimator::Calibration cal;
  cal.accel.emplace();
  cal.accel->datum = estimator::BiasDatum::kMeanInput;
  cal.accel->bias_counts = Vec3(2040, 2040, 2120);  // flat at rest: z reads one g more
  cal.accel->scale_si_per_count = Vec3::Constant(kStandardGravity_mps2 / 140 * 1.02);
  const auto errors = calibration_errors(cal, meta_with_accel(zero, cpu), resting_truth(Vec3(0, 0, kStandardGravity_mps2)));
  EXPECT_NEAR(errors[2].true_bias_counts, 2120.0, 1e-9);
  EXPECT_NEAR(errors[2].bias_err_counts(), 0.0, 1e-9);
  EXPECT_NEAR(errors[0].scale_err_pct(), 2.0, 1e-9);
  // the same bias counted from zero input is 140 counts off on z
  cal.accel->datum = estimator::BiasDatum::kZeroInput;
  EXPECT_NEAR(calibration_errors(cal, meta_with_accel(zero, cpu), resting_truth(Vec3(0, 0, 9.80665)))[2].bias_err_counts(), 140.0, 1e-9);
}

// A scale the estimator's own sigma says it could not determine (the datasheet prior came
// back, sigma 10 %) is marked as such instead of scored as an error.
TEST(CalibrationErrors, AScaleTheDataDidNotDetermineIsMarked) {
  const Vec3 zero(2040, 2040, 1980), cpu(140, 140, 140);
  estimator::Calibration cal;
  cal.accel.emplace();
  cal.accel->bias_counts = zero;
  cal.accel->scale_si_per_count = Vec3::Constant(kStandardGravity_mps2 / 140);
  cal.accel->scale_sigma_si_per_count = Vec3(0.001, 0.1, 0.001).cwiseProduct(cal.accel->scale_si_per_count);
  const auto errors = calibration_errors(cal, meta_with_accel(zero, cpu), resting_truth(Vec3(0, 0, 9.8)));
  EXPECT_TRUE(errors[0].scale_determined());
  EXPECT_FALSE(errors[1].scale_determined());
  EXPECT_TRUE(errors[2].scale_determined());
}

TEST(CalibrationErrors, NoAnswerKeyNoErrors) {
  estimator::Calibration cal;
  cal.accel.emplace();
  EXPECT_TRUE(calibration_errors(cal, nlohmann::json(), resting_truth(Vec3::Zero())).empty());
}

}  // namespace
}  // namespace navbench::bench

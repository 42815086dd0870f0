// estimate.json: the typed estimate round-trips, and malformed files name the field.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "common/error.h"
#include "estimator/estimate_io.h"

namespace navbench::estimator {
namespace {

Estimate example() {
  Estimate e;
  e.smoothed.emplace();
  e.causal.emplace();
  TriadCalibration accel;
  accel.bias_counts = {2040.5, 2039.25, 1981.0};
  accel.bias_sigma_counts = {0.1, 0.2, 0.3};
  accel.scale_si_per_count = {0.07, 0.0701, -0.0699};
  accel.scale_sigma_si_per_count = {1e-4, 2e-4, 3e-4};
  accel.datum = BiasDatum::kMeanInput;
  accel.misalignment = Mat3::Identity() * 1e-3;
  e.calibration.accel = accel;
  e.calibration.gravity_n_mps2 = Vec3(0.01, -0.02, 9.81);
  e.diagnostics.iterations = 7;
  e.diagnostics.converged = false;
  e.diagnostics.start_heading_deg = 91.5;
  return e;
}

TEST(EstimateIo, TheTypedEstimateRoundTripsThroughJson) {
  const Estimate e = example();
  const EstimateFile back = parse_estimate_json(nlohmann::json::parse(estimate_json(e).dump()), "estimate.json");
  EXPECT_EQ(back.primary, TrackKind::kSmoothed);
  ASSERT_TRUE(back.calibration.accel);
  EXPECT_EQ(back.calibration.accel->bias_counts, e.calibration.accel->bias_counts);
  EXPECT_EQ(back.calibration.accel->scale_sigma_si_per_count, e.calibration.accel->scale_sigma_si_per_count);
  EXPECT_EQ(back.calibration.accel->datum, BiasDatum::kMeanInput);
  EXPECT_EQ(*back.calibration.accel->misalignment, *e.calibration.accel->misalignment);
  EXPECT_FALSE(back.calibration.gyro);
  EXPECT_EQ(*back.calibration.gravity_n_mps2, *e.calibration.gravity_n_mps2);
  EXPECT_EQ(*back.diagnostics.iterations, 7);
  EXPECT_FALSE(*back.diagnostics.converged);
  EXPECT_DOUBLE_EQ(*back.diagnostics.start_heading_deg, 91.5);
  EXPECT_FALSE(back.diagnostics.cost);
}

// An axis that never moved between the known positions leaves its scale unbounded: the
// estimate writes it (null) and reads it back (infinite), as a 10.5 h trolley log showed.
TEST(EstimateIo, AnUnboundedSigmaRoundTripsAsNull) {
  Estimate e = example();
  e.calibration.accel->scale_sigma_si_per_count.z() = std::numeric_limits<double>::infinity();
  const auto j = nlohmann::json::parse(estimate_json(e).dump());
  EXPECT_TRUE(j["calibration"]["accel"]["scale_sigma_si_per_count"][2].is_null());
  const EstimateFile back = parse_estimate_json(j, "estimate.json");
  EXPECT_TRUE(std::isinf(back.calibration.accel->scale_sigma_si_per_count.z()));
  EXPECT_DOUBLE_EQ(back.calibration.accel->scale_sigma_si_per_count.x(), 1e-4);
  auto negative = j;
  negative["calibration"]["accel"]["bias_sigma_counts"][0] = -1.0;
  EXPECT_THROW(parse_estimate_json(negative, "estimate.json"), InputError);
}

TEST(EstimateIo, ACausalOnlyEstimateSaysSo) {
  Estimate e;
  e.causal.emplace();
  EXPECT_EQ(e.primary_kind(), TrackKind::kCausal);
  EXPECT_EQ(parse_estimate_json(nlohmann::json::parse(estimate_json(e).dump()), "f").primary, TrackKind::kCausal);
}

void expect_error(const std::string& text, const std::string& needle) {
  try {
    parse_estimate_json(nlohmann::json::parse(text), "out/estimate.json");
    ADD_FAILURE() << "accepted: " << text;
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find(needle), std::string::npos) << err.what();
  }
}

TEST(EstimateIo, MalformedFilesNameTheFileAndField) {
  expect_error(R"({"track": "offline"})", "out/estimate.json: field 'track'");
  expect_error(R"({"tracks": 1})", "field 'tracks': unknown key");
  expect_error(R"({"calibration": {"accel": {"bias_counts": [1, 2], "scale_si_per_count": [1, 1, 1]}}})", "field 'calibration.accel.bias_counts': expected [x, y, z]");
  expect_error(R"({"calibration": {"accel": {"bias_counts": [1, 2, 3]}}})", "field 'calibration.accel.scale_si_per_count': missing");
  expect_error(R"({"calibration": {"gyro": {"bias_counts": [1, 2, "x"], "scale_si_per_count": [1, 1, 1]}}})",
               "field 'calibration.gyro.bias_counts[2]': expected a number");
  expect_error(R"({"calibration": {"mag": {"bias_counts": [1, 2, 3], "scale_si_per_count": [1, 1, 1], "bias_datum": "g"}}})",
               "field 'calibration.mag.bias_datum'");
  expect_error(R"({"diagnostics": {"iterations": 2.5}})", "field 'diagnostics.iterations': expected a whole number");
  expect_error(R"({"diagnostics": {"converged": 1}})", "field 'diagnostics.converged'");
}

}  // namespace
}  // namespace navbench::estimator

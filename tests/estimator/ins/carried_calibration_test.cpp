// The calibration carried from one recording to the next: its file round-trips, a bad file
// names its field, another board's calibration is refused, and a carried calibration that is
// right (made here from the answer key, as a test may) brings the estimate's calibration
// errors down against starting from the datasheet.
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bench/pipeline.h"
#include "common/board_datasheet.h"
#include "common/error.h"
#include "estimator/carried_calibration_io.h"
#include "tests/bench/test_util.h"

namespace navbench::estimator {
namespace {

TEST(CarriedCalibration, FileRoundTrips) {
  const auto dir = testing::fresh_dir("carried_roundtrip");
  CarriedCalibration c;
  c.board = "thesis2006";
  c.recordings = 3;
  c.accel_bias_mps2 = {{0.1, -0.2, 0.3}, {0.01, 0.02, 0.03}};
  c.gyro_scale_error = {{0.01, 0.02, -0.03}, {0.001, 0.002, 0.003}};
  c.mag_hard_iron_uT = {{1, 2, 3}, {0.5, 0.5, 0.5}};
  c.mag_scale_error = {{0.07, -0.08, 0.01}, {0.01, 0.01, 0.02}};
  c.step_length_m = 0.71;
  c.step_length_sigma_m = 0.02;
  write_carried_calibration(dir / "c.json", c);
  const CarriedCalibration back = read_carried_calibration(dir / "c.json");
  EXPECT_EQ(back.board, c.board);
  EXPECT_EQ(back.recordings, 3);
  EXPECT_EQ(back.accel_bias_mps2.value, c.accel_bias_mps2.value);
  EXPECT_EQ(back.gyro_scale_error.sigma, c.gyro_scale_error.sigma);
  EXPECT_EQ(back.mag_hard_iron_uT.value, c.mag_hard_iron_uT.value);
  EXPECT_EQ(back.mag_scale_error.value, c.mag_scale_error.value);
  EXPECT_EQ(back.mag_scale_error.sigma, c.mag_scale_error.sigma);
  EXPECT_DOUBLE_EQ(back.step_length_m, 0.71);
  // a file from before the magnetometer's sensitivity was learned still reads: it is not carried
  auto j = nlohmann::json::parse(testing::read_file(dir / "c.json"));
  j.erase("mag_scale_error");
  std::ofstream(dir / "old.json") << j.dump();
  EXPECT_EQ(read_carried_calibration(dir / "old.json").mag_scale_error.sigma, Vec3::Zero());
}

TEST(CarriedCalibration, BadFieldIsNamed) {
  const auto dir = testing::fresh_dir("carried_bad");
  CarriedCalibration c;
  c.board = "thesis2006";
  write_carried_calibration(dir / "c.json", c);
  auto j = nlohmann::json::parse(testing::read_file(dir / "c.json"));
  j["gyro_scale_error"]["sigma"][1] = -1.0;
  std::ofstream(dir / "c.json") << j.dump();
  try {
    read_carried_calibration(dir / "c.json");
    FAIL() << "a negative sigma was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gyro_scale_error.sigma[1]"), std::string::npos) << e.what();
  }
}

double cal_error(const bench::Metrics& m, const std::string& name) {
  for (const auto& [n, v] : m)
    if (n == name) return v;
  return std::nan("");
}

// The answer key's scale errors and the datasheet, as a carried calibration with small sigmas.
CarriedCalibration from_answer_key(const std::filesystem::path& meta_file) {
  const auto key = nlohmann::json::parse(testing::read_file(meta_file))["answer_key"];
  const BoardDatasheet sheet = load_board_datasheet_by_name("thesis2006");
  CarriedCalibration c;
  c.board = "thesis2006";
  for (int i = 0; i < 3; ++i) {
    c.accel_scale_error.value[i] = key["accel"]["counts_per_unit"][i].get<double>() / sheet.accel.counts_per_unit - 1.0;
    c.gyro_scale_error.value[i] = key["gyro"]["counts_per_unit"][i].get<double>() / sheet.gyro.counts_per_unit - 1.0;
  }
  c.accel_scale_error.sigma = c.gyro_scale_error.sigma = Vec3::Constant(1e-3);
  c.accel_bias_mps2.sigma = Vec3::Constant(0.5);
  c.mag_hard_iron_uT.sigma = Vec3::Constant(0.3);
  return c;
}

TEST(CarriedCalibration, ARightCalibrationCarriedInBringsTheScaleErrorsDown) {
  const auto dir = testing::fresh_dir("carried_right");
  bench::simulate_to_dir(bench::load_scenario("trolley_rectangle"), 151, dir / "rec");
  write_carried_calibration(dir / "right.json", from_answer_key(dir / "rec" / "answer" / "meta.json"));
  bench::estimate_dir("eskf", dir / "rec" / "recording", dir / "factory", {}, {}, {{}, dir / "out.json"});
  bench::estimate_dir("eskf", dir / "rec" / "recording", dir / "carried", {}, {}, {dir / "right.json", {}});
  const auto factory = bench::score_dirs(dir / "rec" / "answer", dir / "factory");
  const auto carried = bench::score_dirs(dir / "rec" / "answer", dir / "carried");
  for (const char* axis : {"x", "y", "z"}) {
    const std::string name = std::string("cal_gyro_") + axis + "_scale_err_pct";
    EXPECT_LT(std::abs(cal_error(carried, name)), 0.5) << name;
  }
  EXPECT_LT(std::abs(cal_error(carried, "cal_gyro_z_scale_err_pct")), std::abs(cal_error(factory, "cal_gyro_z_scale_err_pct")) + 0.1);
  // the factory run left a calibration for the next recording, counted as its first
  EXPECT_EQ(read_carried_calibration(dir / "out.json").recordings, 1);
}

TEST(CarriedCalibration, AnotherBoardsOrAnEstimatorThatCannotUseItIsRefused) {
  const auto dir = testing::fresh_dir("carried_refused");
  bench::simulate_to_dir(bench::load_scenario("thesis_out_and_back"), 152, dir / "rec");
  CarriedCalibration other;
  other.board = "modern-mems";
  write_carried_calibration(dir / "other.json", other);
  EXPECT_THROW(bench::estimate_dir("eskf", dir / "rec" / "recording", dir / "e", {}, {}, {dir / "other.json", {}}), InputError);
  EXPECT_THROW(bench::estimate_dir("thesis-parallel-double", dir / "rec" / "recording", dir / "t", {}, {}, {dir / "other.json", {}}),
               InputError);
  EXPECT_THROW(bench::estimate_dir("thesis-parallel-double", dir / "rec" / "recording", dir / "t", {}, {}, {{}, dir / "out.json"}),
               InputError);
}

}  // namespace
}  // namespace navbench::estimator

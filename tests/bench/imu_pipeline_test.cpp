// `navbench estimate` on an imported SI recording: a board turning at a known rate comes back
// with the heading that rate implies; an estimator of board logs is refused by name.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "bench/imu_pipeline.h"
#include "common/frames.h"
#include "common/imu_io.h"
#include "tests/bench/test_util.h"

namespace navbench {
namespace {

constexpr double kRate_rads = 0.5, kDuration_s = 10.0, kHz = 100.0;

// level, turning about up at kRate_rads, in a field with 20 uT north and 40 uT down
std::filesystem::path turning_recording(const std::filesystem::path& dir) {
  ImuRecording r;
  r.session = {"test", "", kHz, true};
  for (int k = 0; k <= static_cast<int>(kDuration_s * kHz); ++k) {
    const double t = k / kHz, yaw = kRate_rads * t;
    ImuSample s;
    s.t_ns = static_cast<TimeNs>(std::llround(t * 1e9));
    s.omega_b_rads = {0, 0, kRate_rads};
    s.f_b_mps2 = {0, 0, 9.81};
    // the field in the board's axes: the ENU field turned by -yaw about up
    s.b_b_uT = Vec3(20.0 * std::sin(yaw), 20.0 * std::cos(yaw), -40.0);
    r.samples.push_back(s);
  }
  std::filesystem::create_directories(dir / "recording");
  write_imu_csv(dir / "recording" / "imu.csv", r, "a board turning at 0.5 rad/s");
  write_imu_session(dir / "recording" / "imu_session.json", r.session);
  return dir;
}

double yaw_deg(const std::string& csv_line) {
  std::vector<double> v;
  std::stringstream in(csv_line);
  for (std::string cell; std::getline(in, cell, ',');) v.push_back(std::stod(cell));
  const double w = v[4], x = v[5], y = v[6], z = v[7];
  return std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z)) * kDegPerRad;
}

TEST(ImuPipeline, AnImportedRecordingTurnsByItsRate) {
  const auto dir = turning_recording(testing::fresh_dir("imu_pipeline_turn"));
  const auto r = testing::run_navbench("estimate --in " + dir.string() + " --estimator attitude-9d --out " + (dir / "est").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(dir / "est" / "estimate.csv");
  std::string header, line, first, last;
  std::getline(in, header);
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    if (rows++ == 0) first = line;
    last = line;
  }
  EXPECT_EQ(rows, static_cast<std::size_t>(kDuration_s * kHz) + 1);
  const double turned = std::remainder(yaw_deg(last) - yaw_deg(first), 360.0);
  const double expected = std::remainder(kRate_rads * kDuration_s * kDegPerRad, 360.0);
  EXPECT_NEAR(std::remainder(turned - expected, 360.0), 0.0, 1.0) << turned << " against " << expected;
}

TEST(ImuPipeline, ABoardLogEstimatorIsRefusedByName) {
  const auto dir = turning_recording(testing::fresh_dir("imu_pipeline_refused"));
  EXPECT_EQ(bench::imu_recording_dir(dir), dir / "recording");
  const auto r = testing::run_navbench("estimate --in " + dir.string() + " --estimator eskf --out " + (dir / "est").string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("'eskf' does not run on an imported SI recording"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("attitude-9d"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "est" / "estimate.csv"));
}

}  // namespace
}  // namespace navbench

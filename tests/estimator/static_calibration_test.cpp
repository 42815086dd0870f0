// The seed's chapter-4 procedures on simulated recordings, checked against the answer key.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/bench/test_util.h"

namespace navbench {
namespace {

using testing::fresh_dir;
using testing::read_file;
using testing::run_navbench;

nlohmann::json simulate(const std::string& scenario, const std::filesystem::path& dir, int seed = 1) {
  const auto r = run_navbench("simulate --scenario " + scenario + " --seed " + std::to_string(seed) + " --out " + dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return nlohmann::json::parse(read_file(dir / "answer" / "meta.json"));
}

// Issue 5: calibrate temperature on the simulated indoor/outdoor pair returns aT within 2 %.
TEST(Calibrate, TemperatureRecoversTheSeedsCoefficients) {
  const auto dir = fresh_dir("calibrate_temperature");
  simulate("study/static_indoor", dir / "in");
  simulate("study/static_outdoor", dir / "out");
  const auto r = run_navbench("calibrate temperature --indoor " + (dir / "in/recording/board.log").string() + " --outdoor " +
                              (dir / "out/recording/board.log").string() + " --out " + (dir / "t.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(read_file(dir / "t.json"));
  // the flat board's z channel carries the signal the seed used (Table 4.2)
  EXPECT_NEAR(j["accel"]["z"]["temp_coeff_per_count"].get<double>() / 1.60424176e-5, 1.0, 0.02);
  for (const char* axis : {"x", "y", "z"})
    EXPECT_NEAR(j["gyro"][axis]["temp_coeff_per_count"].get<double>() / 2.6652104e-5, 1.0, 0.02) << axis;
}

TEST(Calibrate, GyroOffsetsMatchTheAnswerKey) {
  const auto dir = fresh_dir("calibrate_gyro");
  const auto meta = simulate("study/gyro_static_calibration", dir / "rec", 7);
  const auto r = run_navbench("calibrate gyro --log " + (dir / "rec/recording/board.log").string() + " --out " + (dir / "g.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(read_file(dir / "g.json"));
  const char* axes[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    const auto& c = j["gyro_offset_counts"][axes[a]];
    const double truth = meta["answer_key"]["gyro"]["zero_counts"][a].get<double>();
    EXPECT_NEAR(c["value"].get<double>(), truth, std::max(5 * c["sigma"].get<double>(), 0.05)) << axes[a];
  }
}

// Issue 5: the seed's double integration gives hundreds of degrees for a 90 deg turn (its
// Table 4.8: 413 and 600), the single integration of rate 90 deg within 5 deg.
TEST(Study, GyroAngleReproducesTheSeedsFailureAndFixesIt) {
  const auto dir = fresh_dir("study_gyro");
  const auto r = run_navbench("study gyro-angle --seed 3 --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(read_file(dir / "study.json"));
  const auto& r20 = j["recordings"]["gyro_turn_20s"];
  const auto& r40 = j["recordings"]["gyro_turn_40s"];
  EXPECT_NEAR(r20["single_integration_deg"].get<double>(), 90.0, 5.0);
  EXPECT_NEAR(r40["single_integration_deg"].get<double>(), 90.0, 5.0);
  EXPECT_GT(r20["seed_double_integration_deg"].get<double>(), 200.0);
  EXPECT_GT(r40["seed_double_integration_deg"].get<double>(), r20["seed_double_integration_deg"].get<double>());
  EXPECT_TRUE(std::filesystem::exists(dir / "study.svg"));
}

}  // namespace
}  // namespace navbench

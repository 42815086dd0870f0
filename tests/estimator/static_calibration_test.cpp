// The seed's chapter-4 procedures on simulated recordings, checked against the answer key.
#include <cmath>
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

// Issue 5: calibrate temperature on the simulated indoor/outdoor pair returns the board's own
// coefficients (the answer key's, drawn around the datasheet's). The two recordings are two
// power-ups of one board (issue 15), so their turn-on biases differ: the seed's two-point
// method mistakes that difference for temperature, by up to 3 sqrt(2) sigma_turn_on over the
// channel's temperature change (zero x coefficient x temperature counts apart).
TEST(Calibrate, TemperatureRecoversTheBoardsCoefficientsToTheTurnOnBias) {
  const auto dir = fresh_dir("calibrate_temperature");
  const auto in = simulate("study/static_indoor", dir / "in");
  const auto out = simulate("study/static_outdoor", dir / "out");
  const auto r = run_navbench("calibrate temperature --indoor " + (dir / "in/recording/board.log").string() + " --outdoor " +
                              (dir / "out/recording/board.log").string() + " --out " + (dir / "t.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(read_file(dir / "t.json"));
  const double dt_counts = std::abs(in["answer_key"]["temperature_counts"].get<double>() - out["answer_key"]["temperature_counts"].get<double>());
  auto check = [&](const char* triad, int axis, double turn_on_sigma_counts) {
    const char* names[3] = {"x", "y", "z"};
    const auto& key = in["answer_key"][triad];
    const double truth = key["temp_coeff_per_count"][axis].get<double>();
    const double zero = key["zero_counts"][axis].get<double>();
    const double tolerance = 0.02 + 3.0 * std::sqrt(2.0) * turn_on_sigma_counts / (zero * truth * dt_counts);
    EXPECT_NEAR(j[triad][names[axis]]["temp_coeff_per_count"].get<double>() / truth, 1.0, tolerance) << triad << " " << names[axis];
    EXPECT_EQ(key["temp_coeff_per_count"][axis], out["answer_key"][triad]["temp_coeff_per_count"][axis]) << "one board: one coefficient";
  };
  // the flat board's z channel carries the signal the seed used (Table 4.2)
  check("accel", 2, 3.0);
  for (int axis = 0; axis < 3; ++axis) check("gyro", axis, 4.0);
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
    // the zero plus what the flat board's gravity adds through the g-sensitivity, within the
    // white noise's 5 sigma and 3 sigma of the in-run bias (seven flicker terms: 2.27 B)
    const auto& key = meta["answer_key"]["gyro"];
    const double counts_per_dps = std::abs(key["counts_per_unit"][a].get<double>());
    const double truth = key["zero_counts"][a].get<double>() + key["g_sensitivity"][a][2].get<double>() * key["counts_per_unit"][a].get<double>();
    const double in_run = 3.0 * 2.27 * key["bias_instability"].get<double>() * counts_per_dps;
    EXPECT_NEAR(c["value"].get<double>(), truth, std::max(5 * c["sigma"].get<double>(), 0.05) + in_run) << axes[a];
  }
}

// Issue 5: the seed's double integration gives hundreds of degrees for a 90 deg turn (its
// Table 4.8: 413 and 600), the single integration of rate 90 deg within 5 deg, with the zero
// from the turn recording's own rest before the turn. Issue 15: the calibration recording is
// another power-up of the same board, so its zero is off by the turn-on repeatability, and
// the study says how much of the seed's angle that move makes (Table 4.6 against 4.7).
TEST(Study, GyroAngleReproducesTheSeedsFailureAndFixesIt) {
  const auto dir = fresh_dir("study_gyro");
  const auto r = run_navbench("study gyro-angle --seed 3 --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(read_file(dir / "study.json"));
  for (const char* name : {"gyro_turn_20s", "gyro_turn_40s"}) {
    const auto& rec = j["recordings"][name];
    EXPECT_NEAR(rec["single_integration_own_zero_deg"].get<double>(), 90.0, 5.0) << name;
    EXPECT_GT(std::abs(rec["seed_double_integration_deg"].get<double>() - 90.0), 100.0) << name;
    EXPECT_NE(rec["offset_moved_counts"].get<double>(), 0.0) << name << ": a new power-up draws a new turn-on bias";
    // the move's share is what a constant zero error does to the double sum: dt^2 N (N + 1) / 2 / sensitivity
    EXPECT_NEAR(rec["seed_double_from_offset_move_deg"].get<double>(),
                rec["seed_double_integration_deg"].get<double>() - rec["seed_double_with_true_zero_deg"].get<double>(), 1e-9);
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "study.svg"));
}

}  // namespace
}  // namespace navbench

#include "estimator/mag_calibration.h"

#include "bench/scenario.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "common/board_log.h"
#include "common/error.h"
#include "common/frames.h"
#include "common/random_stream.h"
#include "sensormodel/board_model.h"
#include "sensormodel/board_preset.h"
#include "tests/bench/test_util.h"

namespace navbench::estimator {
namespace {

constexpr double kField_uT = 48.36;  // WMM2025 at Zurich, 2026.0 (BOARD.md / data/README.md)

// Readings of a constant field seen from n orientations spread over the sphere (a Fibonacci
// lattice of field directions in the board frame): m = o + K b, rounded to ADC counts.
std::vector<Vec3> readings(const Vec3& offset, const Mat3& gain, int n, double noise_counts, bool yaw_only = false) {
  RandomStream rng(11, "mag noise");
  std::vector<Vec3> out;
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    Vec3 b;
    if (yaw_only) {  // turned about z only: the field's direction sweeps a cone
      const double yaw = 2 * std::numbers::pi * i / n, dip = 63.5 * kRadPerDeg;
      b = kField_uT * Vec3(std::cos(dip) * std::cos(yaw), std::cos(dip) * std::sin(yaw), -std::sin(dip));
    } else {
      const double z = 1.0 - 2.0 * (i + 0.5) / n, r = std::sqrt(1 - z * z), phi = golden * i;
      b = kField_uT * Vec3(r * std::cos(phi), r * std::sin(phi), z);
    }
    const Vec3 m = offset + gain * b + noise_counts * Vec3(rng.normal(), rng.normal(), rng.normal());
    out.push_back(m.array().round().matrix());
  }
  return out;
}

const Vec3 kOffset(1530.25, 1493.125, 1424.0);  // the seed's Table 4.3 offsets

Mat3 soft_iron_gain() {
  Mat3 k;  // counts per uT: unequal gains (BOARD.md: 0.8..1.2 mV/V/gauss) and some cross-coupling
  k << 13.0, 0.4, -0.2,  //
      0.4, 12.1, 0.3,    //
      -0.2, 0.3, 14.2;
  return k;
}

TEST(MagCalibration, SeedMinMaxIsTheMidRange) {
  const auto m = seed_min_max_offsets({{1400, 1500, 1300}, {1660, 1486, 1548}, {1530, 1600, 1424}});
  EXPECT_DOUBLE_EQ(m.offset_counts.x(), 1530);
  EXPECT_DOUBLE_EQ(m.offset_counts.y(), 1543);
  EXPECT_DOUBLE_EQ(m.offset_counts.z(), 1424);
}

TEST(MagCalibration, EllipsoidRecoversHardAndSoftIron) {
  // GIVEN a board with hard and soft iron turned through every orientation, 1 count of noise
  const Mat3 gain = soft_iron_gain();
  const auto counts = readings(kOffset, gain, 2000, 1.0);
  // WHEN fitted with the field's magnitude
  const auto fit = fit_ellipsoid(counts, kField_uT);
  // THEN the offset comes back within a count and inside 4 of its own sigma, W is K^-1 to 1 %
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(fit.offset_counts[a], kOffset[a], 0.5) << a;
    EXPECT_LT(std::abs(fit.offset_counts[a] - kOffset[a]), 4 * fit.offset_sigma_counts[a] + 0.05) << a;
  }
  const Mat3 expected = gain.inverse();
  EXPECT_LT((fit.soft_iron - expected).norm() / expected.norm(), 0.01) << fit.soft_iron;
  EXPECT_LT(fit.residual_rel, 0.005);
  EXPECT_GT(fit.axis_ratio, 1.1);
}

TEST(MagCalibration, MinMaxIsRightOnlyWithoutCrossCoupling) {
  // with equal diagonal gains the seed's eq 4.13 agrees with the ellipsoid (full coverage) ...
  const auto plain = readings(kOffset, 13.0 * Mat3::Identity(), 4000, 0.0);
  const auto seed = seed_min_max_offsets(plain);
  EXPECT_LT((seed.offset_counts - kOffset).cwiseAbs().maxCoeff(), 1.0);
  EXPECT_LT((fit_ellipsoid(plain).offset_counts - kOffset).cwiseAbs().maxCoeff(), 0.5);
}

TEST(MagCalibration, TurningAboutOneAxisCannotDecideTheEllipsoid) {
  const auto counts = readings(kOffset, soft_iron_gain(), 500, 0.0, true);
  EXPECT_THROW(fit_ellipsoid(counts), SolveError);
}

// The command end to end: a board log written in the seed's format (cut first and last
// lines as the recorder makes them), one damaged line, the calibration file read back.
TEST(MagCalibration, CommandCalibratesABoardLogAndReportsDamage) {
  const auto dir = testing::fresh_dir("calibrate_mag");
  const auto counts = readings(kOffset, soft_iron_gain(), 1500, 1.0);
  {
    std::ofstream log(dir / "board.log");
    log << "7F9,227\n";  // the recorder's partial first line
    BoardSample sample;
    sample[LogColumn::kTemperature] = 0x8D5;
    for (std::size_t i = 0; i < counts.size(); ++i) {
      sample[LogColumn::kMagX] = static_cast<std::uint16_t>(counts[i].x());
      sample[LogColumn::kMagY] = static_cast<std::uint16_t>(counts[i].y());
      sample[LogColumn::kMagZ] = static_cast<std::uint16_t>(counts[i].z());
      log << (i == 700 ? std::string("8D5,7FA,ZZZ\n") : format_board_line(sample));
    }
    log << "8D6,7FA";  // and its partial last line
  }
  const auto r = testing::run_navbench("calibrate mag --log " + (dir / "board.log").string() + " --field-uT 48.36 --out " +
                                       (dir / "mag.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("1 damaged"), std::string::npos) << r.output;
  std::ifstream in(dir / "mag.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_NEAR(j["hard_iron_offset_counts"]["x"]["value"].get<double>(), kOffset.x(), 0.5);
  EXPECT_NEAR(j["hard_iron_offset_counts"]["z"]["value"].get<double>(), kOffset.z(), 0.5);
  EXPECT_NEAR(j["soft_iron"][1][1].get<double>(), soft_iron_gain().inverse()(1, 1), 0.002);
}

// Round trip through the sensor model: the modern board (hard iron, soft iron, misalignment,
// 22 counts of noise) tumbled for two minutes in the undisturbed Zurich field; the ellipsoid
// fit on its board.log finds the answer key's hard iron and the field magnitude.
TEST(MagCalibration, RecoversTheSensorModelsHardIronFromATumblingBoard) {
  const auto preset = sensormodel::load_board_preset_by_name("modern-mems");
  bench::Scenario scenario;
  scenario.name = "tumble";
  scenario.duration_s = 120.0;
  scenario.board.preset = "modern-mems";
  Truth truth;
  truth.duration_s = scenario.duration_s;
  for (int k = 0; k <= 12000; ++k) {
    const double t = k * 0.01;
    TruthSample s;
    s.t_ns = from_seconds(t);
    // three incommensurate turns: the field's direction sweeps the whole sphere
    s.q_nb = Quat(Eigen::AngleAxisd(0.9 * t, Vec3::UnitZ()) * Eigen::AngleAxisd(0.53 * t, Vec3::UnitY()) *
                  Eigen::AngleAxisd(0.31 * t, Vec3::UnitX()));
    s.f_b = s.q_nb.conjugate() * Vec3(0, 0, 9.807);
    s.temperature_degC = 25.0;
    truth.samples.push_back(s);
  }
  const auto rec = sensormodel::record(scenario, scenario, truth, preset, {17, 17});
  const auto dir = testing::fresh_dir("mag_tumble");
  sensormodel::write_recording(dir.string(), rec);
  const auto r = testing::run_navbench("calibrate mag --log " + (dir / "board.log").string() + " --board modern-mems --field-uT " +
                                       std::to_string(rec.key.earth_field_n_uT.norm()) + " --out " + (dir / "mag.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(dir / "mag.json");
  const auto j = nlohmann::json::parse(in);
  // the key's hard iron in counts: zero + sensitivity (M o)
  const auto& key = rec.key.mag;
  const Vec3 centre = key.zero_counts + key.counts_per_unit.cwiseProduct(key.input_offset);
  const char* axes[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    const double got = j["hard_iron_offset_counts"][axes[a]]["value"].get<double>();
    const double sigma = j["hard_iron_offset_counts"][axes[a]]["sigma"].get<double>();
    EXPECT_NEAR(got, centre[a], 5.0) << axes[a];  // 5 counts = 0.07 uT of a 5 uT hard iron
    EXPECT_LT(std::abs(got - centre[a]), 5 * sigma + 1.0) << axes[a];
  }
  EXPECT_LT(j["residual_rel"].get<double>(), 0.01);
}

}  // namespace
}  // namespace navbench::estimator

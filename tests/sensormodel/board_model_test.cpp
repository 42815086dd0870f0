#include "sensormodel/board_model.h"

#include <gtest/gtest.h>

#include "sim/scenario.h"

namespace navbench::sensormodel {
namespace {

// A flat board at rest for 2 s, at a given temperature, with every random error off.
SensorRecording flat_at(double temperature_degC) {
  sim::ScenarioSpec scenario;
  scenario.duration_s = 2.0;
  scenario.board = "thesis2006";
  Truth truth;
  truth.gravity_mps2 = kStandardGravity_mps2;
  for (int k = 0; k <= 200; ++k) {
    TruthSample s;
    s.t_ns = from_seconds(k * 0.01);
    s.f_b = {0, 0, kStandardGravity_mps2};
    s.temperature_degC = temperature_degC;
    s.stationary = true;
    truth.samples.push_back(s);
  }
  BoardPreset preset = load_board_preset_by_name("thesis2006");
  preset.errors = {};
  preset.errors.gas.mean_counts = {548, 617};
  preset.errors.gas.noise_sigma_counts = 0;
  return record(scenario, truth, preset, 1);
}

// BOARD.md sec 3, Table 4.2: flat z reads 2120.0754 at 25.88 degC and 2147.5679 at 3.8 degC.
TEST(BoardModel, FlatBoardReadsTheSeedsTable42) {
  const auto warm = flat_at(25.88), cold = flat_at(3.8);
  EXPECT_NEAR(warm.samples[10][LogColumn::kAccelZ], 2120.0754, 0.6);
  EXPECT_NEAR(cold.samples[10][LogColumn::kAccelZ], 2147.5679, 0.6);
  EXPECT_NEAR(warm.samples[10][LogColumn::kTemperature], 2261.0136, 0.6);
  EXPECT_NEAR(cold.samples[10][LogColumn::kTemperature], 1463.0238, 30);  // 3.8 degC is "about" (BOARD.md)
}

// The seed's two-recording procedure (sec 4.3.1) recovers its coefficient from our output.
TEST(BoardModel, SeedsTemperatureProcedureRecoversAT) {
  const auto warm = flat_at(25.88), cold = flat_at(3.8);
  const double z_w = warm.samples[10][LogColumn::kAccelZ], z_c = cold.samples[10][LogColumn::kAccelZ];
  const double t_w = warm.samples[10][LogColumn::kTemperature], t_c = cold.samples[10][LogColumn::kTemperature];
  // (1 + aT (T_c - T_w)) z_c = z_w  =>  aT = (z_w / z_c - 1) / (T_c - T_w)
  const double aT = (z_w / z_c - 1.0) / (t_c - t_w);
  EXPECT_NEAR(aT, 1.60424176e-5, 0.05 * 1.60424176e-5);  // quantisation of 12-bit counts limits it
}

// Undisturbed, the magnetometer reads WMM's total field at the place, within quantisation.
TEST(BoardModel, MagnetometerReadsTheWmmFieldMagnitude) {
  const auto rec = flat_at(25.88);
  const auto& key = rec.key;
  const BoardSample& s = rec.samples[20];
  const Vec3 counts(s[LogColumn::kMagX], s[LogColumn::kMagY], s[LogColumn::kMagZ]);
  const Vec3 b_uT = (counts - key.mag.zero_counts).cwiseQuotient(key.mag.counts_per_unit);
  EXPECT_NEAR(b_uT.norm(), key.earth_field_n_uT.norm(), 0.5 * std::sqrt(3.0) / 13.0);
  EXPECT_NEAR(key.earth_field_n_uT.norm(), 48.359, 0.002);  // WMM2025, Zurich, 2026.0
  EXPECT_LT(b_uT.z(), 0.0);  // the field points down into a flat board
}

TEST(BoardModel, SampleCountAndFragments) {
  const auto rec = flat_at(25.88);
  EXPECT_EQ(rec.samples.size(), static_cast<std::size_t>(std::llround(2.0 * 74.447)));
  EXPECT_FALSE(rec.head_fragment.empty());
  EXPECT_EQ(rec.head_fragment.substr(rec.head_fragment.size() - 2), "\r\n");
  EXPECT_EQ(rec.tail_fragment.find('\n'), std::string::npos);
}

TEST(BoardModel, UnknownPresetKeyIsRejected) {
  EXPECT_THROW(load_board_preset(std::filesystem::path(NAVBENCH_SOURCE_DIR) / "scenarios/thesis_out_and_back.yaml"),
               std::runtime_error);
}

}  // namespace
}  // namespace navbench::sensormodel

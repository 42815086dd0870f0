#include "sensormodel/board_model.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "common/board_log.h"

#include "bench/scenario.h"

namespace navbench::sensormodel {
namespace {

Truth flat_truth(double duration_s, double temperature_degC) {
  Truth truth;
  truth.gravity_mps2 = kStandardGravity_mps2;
  truth.duration_s = duration_s;
  for (int k = 0; k <= static_cast<int>(duration_s * 100); ++k) {
    TruthSample s;
    s.t_ns = from_seconds(k * 0.01);
    s.f_b = {0, 0, kStandardGravity_mps2};
    s.temperature_degC = temperature_degC;
    s.stationary = true;
    truth.samples.push_back(s);
  }
  return truth;
}

// A flat board at rest for 2 s, at a given temperature, with every random error off and
// no magnetic environment (the field is WMM's).
SensorRecording flat_at(double temperature_degC) {
  bench::Scenario scenario;
  scenario.duration_s = 2.0;
  scenario.magnetic.environment.kind = EnvironmentKind::kNone;
  scenario.board.preset = "thesis2006";
  const Truth truth = flat_truth(2.0, temperature_degC);
  BoardPreset preset = load_board_preset_by_name("thesis2006");
  preset.errors = {};
  preset.errors.gas.mean_counts = {548, 617};
  preset.errors.gas.noise_sigma_counts = 0;
  return record(scenario, scenario, truth, preset, {1, 1});
}

// Issue 15: recordings of two scenarios share no noise. Two 600 s flat recordings (the same
// truth, the keyed seeds of two scenarios) : the correlation of every channel's counts about
// their mean stays below 0.05 (chance alone: about 0.004 over 44 700 samples).
TEST(BoardModel, TwoScenariosRecordIndependentNoise) {
  bench::Scenario scenario;
  scenario.duration_s = 600.0;
  const Truth truth = flat_truth(600.0, 25.88);
  const BoardPreset preset = load_board_preset_by_name("thesis2006");
  const auto a = record(scenario, scenario, truth, preset, recording_seeds("walk_rectangle", "", 1));
  const auto b = record(scenario, scenario, truth, preset, recording_seeds("walk_circle", "", 1));
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (int c = 0; c < kLogColumns; ++c) {
    double ma = 0, mb = 0;
    const double n = static_cast<double>(a.samples.size());
    for (std::size_t k = 0; k < a.samples.size(); ++k) ma += a.samples[k].counts[static_cast<std::size_t>(c)] / n, mb += b.samples[k].counts[static_cast<std::size_t>(c)] / n;
    double sab = 0, saa = 0, sbb = 0;
    for (std::size_t k = 0; k < a.samples.size(); ++k) {
      const double x = a.samples[k].counts[static_cast<std::size_t>(c)] - ma, y = b.samples[k].counts[static_cast<std::size_t>(c)] - mb;
      sab += x * y, saa += x * x, sbb += y * y;
    }
    if (saa == 0 || sbb == 0) continue;
    EXPECT_LT(std::abs(sab / std::sqrt(saa * sbb)), 0.05) << log_column_name(c);
  }
  // and the same scenario and seed is the same recording, byte for byte
  const auto again = record(scenario, scenario, truth, preset, recording_seeds("walk_rectangle", "", 1));
  for (std::size_t k = 0; k < a.samples.size(); k += 997) EXPECT_EQ(a.samples[k].counts, again.samples[k].counts);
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

// The recorder's damage: the reader finds exactly the lines the answer key lists.
TEST(BoardModel, DamagedLinesAreInjectedAndTheReaderReportsExactlyThem) {
  bench::Scenario scenario;
  scenario.duration_s = 20.0;
  scenario.recorder.damaged_line_rate = 0.01;
  const auto rec = record(scenario, scenario, flat_truth(20.0, 25.0), load_board_preset_by_name("thesis2006"), {3, 3});
  ASSERT_GT(rec.key.damaged_lines.size(), 3u);
  const auto dir = std::filesystem::temp_directory_path() / "navbench_test_damage";
  std::filesystem::create_directories(dir);
  write_recording(dir.string(), rec);
  const BoardLog log = read_board_log(dir / "board.log");
  EXPECT_EQ(log.report.damaged, static_cast<long>(rec.key.damaged_lines.size()));
  EXPECT_EQ(log.slots.size(), rec.samples.size());  // every damaged line keeps its time slot
  for (std::size_t i = 0; i < log.report.first_damages.size(); ++i)
    EXPECT_EQ(log.report.first_damages[i].line, rec.key.damaged_lines[i]) << i;
}

// imu.csv is the log through the datasheet: an error-free flat board reads g on z (to half
// a count) and the temperature it is at.
TEST(BoardModel, ImuCsvIsTheLogInSiUnits) {
  const auto rec = flat_at(25.88);
  const auto dir = std::filesystem::temp_directory_path() / "navbench_test_imu_csv";
  std::filesystem::create_directories(dir);
  write_recording(dir.string(), rec);
  std::ifstream in(dir / "imu.csv");
  std::string line;
  std::getline(in, line);  // comment
  std::getline(in, line);  // header
  EXPECT_EQ(line.substr(0, 13), "t_s,f_x_mps2,");
  int rows = 0;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::vector<double> v;
    for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 12u);
    EXPECT_NEAR(v[3], kStandardGravity_mps2, 0.5 * kStandardGravity_mps2 / 140) << rows;
    EXPECT_NEAR(v[10], 25.88, 0.2) << rows;
    ++rows;
  }
  EXPECT_EQ(rows, static_cast<int>(rec.samples.size()));
}

// The clock: a drawn ppm error changes the true rate and so the number of samples.
TEST(BoardModel, ClockErrorChangesTheRate) {
  bench::Scenario scenario;
  scenario.duration_s = 1000.0;
  BoardPreset preset = load_board_preset_by_name("thesis2006");
  preset.errors.clock.rate_ppm_sigma = 500;
  const auto rec = record(scenario, scenario, flat_truth(1000.0, 25.0), preset, {5, 5});
  EXPECT_NE(rec.key.clock_ppm, 0.0);
  EXPECT_NEAR(rec.key.sample_rate_hz, 74.447 * (1 + 1e-6 * rec.key.clock_ppm), 1e-9);
  EXPECT_EQ(rec.samples.size(), static_cast<std::size_t>(std::llround(1000.0 * rec.key.sample_rate_hz)));
}

// The answer key is what the counts show: misalignment and g-sensitivity alone, noise off,
// a flat board: accel counts = zero + sensitivity (M f), gyro counts = zero + sensitivity (G f).
TEST(BoardModel, MisalignmentAndGSensitivityShowAsTheKeySays) {
  bench::Scenario scenario;
  scenario.duration_s = 1.0;
  scenario.board.preset = "modern-mems";
  BoardPreset preset = load_board_preset_by_name("modern-mems");
  const auto keep = preset.errors;
  preset.errors = {};
  preset.errors.accel.misalignment_sigma_rad = 0.02;
  preset.errors.gyro.g_sensitivity = 0.05;
  preset.errors.gas = keep.gas;
  const auto rec = record(scenario, scenario, flat_truth(1.0, 25.0), preset, {9, 9});
  const Vec3 f_g(0, 0, 1.0);
  const Vec3 accel = rec.key.accel.zero_counts + rec.key.accel.counts_per_unit.cwiseProduct(rec.key.accel.input_matrix * f_g);
  const Vec3 gyro = rec.key.gyro.zero_counts + rec.key.gyro.counts_per_unit.cwiseProduct(rec.key.gyro.g_sensitivity * f_g);
  const BoardSample& s = rec.samples[10];
  EXPECT_NEAR(s[LogColumn::kAccelX], accel.x(), 0.5);
  EXPECT_NEAR(s[LogColumn::kAccelY], accel.y(), 0.5);
  EXPECT_NEAR(s[LogColumn::kGyroX], gyro.x(), 0.5);
  EXPECT_NEAR(s[LogColumn::kGyroZ], gyro.z(), 0.5);
  EXPECT_NEAR(s[LogColumn::kAccelZ], accel.z(), 0.5);
  // the largest of six 0.02 rad draws, on 8192 counts per g: visible in the counts
  EXPECT_GT((rec.key.accel.misalignment - Mat3::Identity()).cwiseAbs().maxCoeff() * 8192, 50.0);
}

TEST(BoardModel, UnknownPresetKeyIsRejected) {
  EXPECT_THROW(load_board_preset(std::filesystem::path(NAVBENCH_SOURCE_DIR) / "scenarios/thesis_out_and_back.yaml"),
               std::runtime_error);
}

}  // namespace
}  // namespace navbench::sensormodel

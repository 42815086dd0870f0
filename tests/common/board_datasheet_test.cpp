#include "common/board_datasheet.h"

#include <gtest/gtest.h>

namespace navbench {
namespace {

// BOARD.md sec 2: the AD22103 conversion as the seed printed it (eq 4.3-4.6).
TEST(BoardDatasheet, TemperatureConversionMatchesTheSeed) {
  const BoardDatasheet sheet = load_board_datasheet_by_name("thesis2006");
  EXPECT_NEAR(sheet.temperature_counts_to_degC(2282.93), 26.48, 0.01);
  EXPECT_NEAR(sheet.temperature_counts_to_degC(2261.0136), 25.88, 0.005);
  EXPECT_NEAR(sheet.temperature_counts_to_degC(1463.0238), 3.8, 0.05);
  EXPECT_NEAR(sheet.degC_to_temperature_counts(sheet.temperature_counts_to_degC(1234.5)), 1234.5, 1e-9);
}

TEST(BoardDatasheet, SensitivitiesInSiUnits) {
  const BoardDatasheet sheet = load_board_datasheet_by_name("thesis2006");
  EXPECT_NEAR(sheet.accel_counts_per_mps2(), 140.0 / 9.80665, 1e-12);
  EXPECT_NEAR(sheet.gyro_counts_per_rads(), 1.0813 * 57.29577951308232, 1e-9);
  EXPECT_DOUBLE_EQ(sheet.adc.volts_per_count(), 0.0006103515625);  // eq 3.1
}

TEST(BoardDatasheet, UnknownPresetIsAnError) {
  EXPECT_THROW(load_board_datasheet_by_name("no-such-board"), std::runtime_error);
}

}  // namespace
}  // namespace navbench

namespace navbench {
namespace {

// The one counts <-> SI conversion against its definition, counts = zero + sign * S * value
// (S per g, deg/s or uT), on every triad of both presets.
TEST(BoardDatasheet, CountsToSiInvertsTheDatasheetModel) {
  for (const char* name : {"thesis2006", "modern-mems"}) {
    const BoardDatasheet sheet = load_board_datasheet_by_name(name);
    const std::pair<const TriadDatasheet*, double> triads[] = {
        {&sheet.accel, 9.80665}, {&sheet.gyro, 3.14159265358979323846 / 180.0}, {&sheet.mag, 1.0}};
    for (const auto& [t, si_per_unit] : triads) {
      for (int axis = 0; axis < 3; ++axis) {
        const double value_unit = 0.37;  // g, deg/s or uT
        const double counts = t->zero_counts[axis] + t->axis_sign[axis] * t->counts_per_unit * value_unit;
        EXPECT_NEAR(t->to_unit(counts, axis), value_unit, 1e-12) << name;
        EXPECT_NEAR(t->to_si(counts, axis), value_unit * si_per_unit, 1e-12) << name;
      }
      const Vec3 counts = t->zero_counts + t->axis_sign * t->counts_per_unit * 0.5;
      EXPECT_NEAR((t->to_si(counts) - Vec3::Constant(0.5 * si_per_unit)).norm(), 0.0, 1e-12) << name;
      EXPECT_NEAR(t->counts_per_si(), t->counts_per_unit / si_per_unit, 1e-9) << name;
    }
  }
}

}  // namespace
}  // namespace navbench

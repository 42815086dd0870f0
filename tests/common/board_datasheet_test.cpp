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

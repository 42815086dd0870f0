#include "estimator/block_average.h"

#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

namespace navbench::estimator {
namespace {

// MATLAB: smooth([1 4 9 16 25], 5) = [1 4.6667 11 16.6667 25]
TEST(BlockAverage, MovingAverageMatchesMatlabSmooth) {
  const auto out = matlab_moving_average({1, 4, 9, 16, 25}, 5);
  const double expected[] = {1, 14.0 / 3, 11, 50.0 / 3, 25};
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(out[static_cast<std::size_t>(i)], expected[i], 1e-12);
  // an even span is reduced by one, as in MATLAB
  EXPECT_EQ(matlab_moving_average({1, 4, 9, 16, 25}, 4), matlab_moving_average({1, 4, 9, 16, 25}, 3));
}

TEST(BlockAverage, KeepsRoundNOverSizeMinusOneBlocks) {
  CountRows rows;  // raw codes, as a board log holds them
  for (std::size_t i = 0; i < 10; ++i) {
    RawCountRow row;
    row.fill(static_cast<std::uint16_t>(i));
    rows.push_back(row);
  }
  const auto out = seed_block_average(rows, 3);
  ASSERT_EQ(out.size(), 2u);  // round(10 / 3) - 1
  // linear data is unchanged by the moving average; block means of 0..2 and 3..5
  EXPECT_DOUBLE_EQ(out[0][0], 1.0);
  EXPECT_DOUBLE_EQ(out[1][5], 4.0);
  EXPECT_EQ(seed_block_average(rows, 1).size(), rows.size());
  EXPECT_THROW(seed_block_average(rows, 0), std::invalid_argument);
}

// Rows kept as 16-bit codes read back as the doubles they are; block means are fractional.
TEST(CountRows, RawCodesReadAsDoublesAndAveragesKeepTheirFractions) {
  CountRows rows;
  RawCountRow a{}, b{};
  a.fill(4095);
  b.fill(4094);
  rows.push_back(b);
  rows.fill(a);  // damaged lines before the first good one take it
  rows.push_back(b);
  rows.push_back(a);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_DOUBLE_EQ(rows[0][3], 4095.0);
  EXPECT_DOUBLE_EQ(rows[1][11], 4094.0);
  double sum = 0;
  for (const auto& row : rows) sum += row[0];
  EXPECT_DOUBLE_EQ(sum, 4095.0 + 4094.0 + 4095.0);
  const CountRows averaged(std::vector<CountRow>{CountRow{0.25}});
  EXPECT_DOUBLE_EQ(averaged[0][0], 0.25);
}

}  // namespace
}  // namespace navbench::estimator

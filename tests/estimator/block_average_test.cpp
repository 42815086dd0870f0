#include "estimator/block_average.h"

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
  std::vector<CountRow> rows(10);
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i].fill(static_cast<double>(i));
  const auto out = seed_block_average(rows, 3);
  ASSERT_EQ(out.size(), 2u);  // round(10 / 3) - 1
  // linear data is unchanged by the moving average; block means of 0..2 and 3..5
  EXPECT_DOUBLE_EQ(out[0][0], 1.0);
  EXPECT_DOUBLE_EQ(out[1][5], 4.0);
  EXPECT_EQ(seed_block_average(rows, 1).size(), rows.size());
  EXPECT_THROW(seed_block_average(rows, 0), std::invalid_argument);
}

}  // namespace
}  // namespace navbench::estimator

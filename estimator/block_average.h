#pragma once
// The seed's import smoothing (Listing B.1): MATLAB's smooth() (a centred moving average of
// odd span, shrinking at the ends), then non-overlapping block means of `size` samples;
// round(N / size) - 1 blocks are kept, as the seed kept them. size = 1 leaves the data as is.
#include <vector>

#include "estimator/count_rows.h"

namespace navbench::estimator {

// MATLAB smooth(y, span) for one column.
std::vector<double> matlab_moving_average(const std::vector<double>& y, int span);

CountRows seed_block_average(const CountRows& rows, int size);

// rows themselves for size 1 (no copy), else their block average, kept in `averaged`
const CountRows& seed_block_average(const CountRows& rows, int size, CountRows& averaged);

}  // namespace navbench::estimator

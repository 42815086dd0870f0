#pragma once
// The seed's import smoothing (Listing B.1): MATLAB's smooth() (a centred moving average of
// odd span, shrinking at the ends), then non-overlapping block means of `size` samples;
// round(N / size) - 1 blocks are kept, as the seed kept them. size = 1 leaves the data as is.
#include <array>
#include <vector>

namespace navbench::estimator {

using CountRow = std::array<double, 12>;

// MATLAB smooth(y, span) for one column.
std::vector<double> matlab_moving_average(const std::vector<double>& y, int span);

std::vector<CountRow> seed_block_average(const std::vector<CountRow>& rows, int size);

// rows themselves for size 1 (no copy: a 10.5 h log is 270 MB of rows), else their block
// average, kept in `averaged`
const std::vector<CountRow>& seed_block_average(const std::vector<CountRow>& rows, int size,
                                                std::vector<CountRow>& averaged);

}  // namespace navbench::estimator

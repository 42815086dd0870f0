#include "estimator/block_average.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace navbench::estimator {

std::vector<double> matlab_moving_average(const std::vector<double>& y, int span) {
  const auto n = static_cast<long>(y.size());
  if (span % 2 == 0) --span;  // MATLAB reduces an even span by one
  const long half_max = (span - 1) / 2;
  std::vector<double> prefix(y.size() + 1, 0.0);
  for (long i = 0; i < n; ++i) prefix[static_cast<std::size_t>(i + 1)] = prefix[static_cast<std::size_t>(i)] + y[static_cast<std::size_t>(i)];
  std::vector<double> out(y.size());
  for (long i = 0; i < n; ++i) {
    // near the ends the window shrinks symmetrically so it stays centred
    const long half = std::min({half_max, i, n - 1 - i});
    const double sum = prefix[static_cast<std::size_t>(i + half + 1)] - prefix[static_cast<std::size_t>(i - half)];
    out[static_cast<std::size_t>(i)] = sum / static_cast<double>(2 * half + 1);
  }
  return out;
}

CountRows seed_block_average(const CountRows& rows, int size) {
  if (size < 1) throw std::invalid_argument("smooth size must be at least 1 (the seed's check)");
  if (size == 1) return rows;
  const auto blocks = static_cast<long>(std::lround(static_cast<double>(rows.size()) / size)) - 1;
  std::vector<CountRow> out(static_cast<std::size_t>(std::max(0L, blocks)));
  for (int c = 0; c < 12; ++c) {
    std::vector<double> column(rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) column[i] = rows[i][static_cast<std::size_t>(c)];
    const std::vector<double> smoothed = matlab_moving_average(column, size);
    for (std::size_t k = 0; k < out.size(); ++k) {
      double sum = 0;
      for (std::size_t i = k * static_cast<std::size_t>(size); i < (k + 1) * static_cast<std::size_t>(size); ++i) sum += smoothed[i];
      out[k][static_cast<std::size_t>(c)] = sum / size;
    }
  }
  return CountRows(std::move(out));
}

const CountRows& seed_block_average(const CountRows& rows, int size, CountRows& averaged) {
  if (size == 1) return rows;
  averaged = seed_block_average(rows, size);
  return averaged;
}

}  // namespace navbench::estimator

#pragma once
// Board-log counts in SI units, from the datasheet alone (what every estimator may know):
// specific force f_b (m/s^2), angular rate omega_b (rad/s) and field b_b (uT) in board axes.
// The gyro zero is measured on the recording's static start (the seed's Table 4.6
// procedure): the datasheet's gyro offsets move by several counts between recordings, and
// at about one count per deg/s that is a degree per second of drift.
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "common/board_datasheet.h"
#include "estimator/block_average.h"

namespace navbench::estimator {

class BoardReadings {
 public:
  BoardReadings(const BoardDatasheet& sheet, Vec3 gyro_zero_counts) : sheet_(&sheet), gyro_zero_(std::move(gyro_zero_counts)) {}
  Vec3 f_b(const CountRow& row) const;      // specific force (m/s^2), datasheet zero and scale
  Vec3 omega_b(const CountRow& row) const;  // angular rate (rad/s), zero from the static start
  Vec3 b_b(const CountRow& row) const;      // magnetic field (uT), datasheet zero and scale
  // temperature-corrected (eq 4.12) counts in board axes x y z (counts)
  Vec3 accel_counts(const CountRow& row) const;
  Vec3 raw_accel_counts(const CountRow& row) const;
  Vec3 gyro_counts(const CountRow& row) const;
  const Vec3& gyro_zero_counts() const { return gyro_zero_; }

 private:
  const BoardDatasheet* sheet_;
  Vec3 gyro_zero_;
};

// The mean temperature-corrected gyro counts over rows [0, static_samples): the gyro zero.
template <class Rows>
Vec3 static_gyro_zero(const BoardDatasheet& sheet, const Rows& rows, std::size_t static_samples);

// The mean specific force (m/s^2) and field (uT), board axes, over rows [0, static_samples).
struct StaticMeans {
  Vec3 f_b = Vec3::Zero();
  Vec3 b_b = Vec3::Zero();
};
StaticMeans static_means(const BoardReadings& readings, const CountRows& rows, std::size_t static_samples);

// The number of samples in the first `seconds` of a recording of n samples over duration_s;
// SolveError naming `who` when that is under 10 samples or the whole recording.
std::size_t static_start_samples(std::size_t n, double duration_s, double seconds, const char* who);

inline CountRow as_count_row(const CountRow& row) { return row; }
inline CountRow as_count_row(const std::array<std::uint16_t, 12>& counts) {
  CountRow row{};
  for (std::size_t c = 0; c < counts.size(); ++c) row[c] = counts[c];
  return row;
}

template <class Rows>
Vec3 static_gyro_zero(const BoardDatasheet& sheet, const Rows& rows, std::size_t static_samples) {
  const BoardReadings raw(sheet, Vec3::Zero());
  Vec3 sum = Vec3::Zero();
  for (std::size_t k = 0; k < static_samples; ++k) sum += raw.gyro_counts(as_count_row(rows[k]));
  return sum / static_cast<double>(static_samples);
}

}  // namespace navbench::estimator

#include "estimator/board_readings.h"

#include "common/sample_clock.h"

#include <fmt/format.h>

#include "common/error.h"
#include "common/recording.h"
#include "estimator/temperature_correction.h"

namespace navbench::estimator {
namespace {

Vec3 triad(const CountRow& row, LogColumn x, LogColumn y, LogColumn z) {
  return {row[static_cast<std::size_t>(x)], row[static_cast<std::size_t>(y)], row[static_cast<std::size_t>(z)]};
}

Vec3 corrected(Vec3 counts, const CountRow& row, const TriadDatasheet& sheet) {
  const double temperature = row[static_cast<std::size_t>(LogColumn::kTemperature)];
  for (int i = 0; i < 3; ++i) counts[i] = temperature_corrected(counts[i], temperature, sheet);
  return counts;
}

}  // namespace

Vec3 BoardReadings::gyro_counts(const CountRow& row) const {
  return corrected(triad(row, LogColumn::kGyroX, LogColumn::kGyroY, LogColumn::kGyroZ), row, sheet_->gyro);
}

Vec3 BoardReadings::raw_accel_counts(const CountRow& row) const {
  return triad(row, LogColumn::kAccelX, LogColumn::kAccelY, LogColumn::kAccelZ);
}

Vec3 BoardReadings::accel_counts(const CountRow& row) const { return corrected(raw_accel_counts(row), row, sheet_->accel); }

Vec3 BoardReadings::omega_b(const CountRow& row) const {
  return sheet_->gyro.to_si(gyro_counts(row), gyro_zero_);
}

// Accelerometer and magnetometer in SI from raw counts against the datasheet zero: the
// filters that use them need directions good to a degree, which eq 4.12 does not change.
Vec3 BoardReadings::f_b(const CountRow& row) const {
  return sheet_->accel.to_si(raw_accel_counts(row));
}

Vec3 BoardReadings::b_b(const CountRow& row) const {
  return sheet_->mag.to_si(triad(row, LogColumn::kMagX, LogColumn::kMagY, LogColumn::kMagZ));
}

StaticMeans static_means(const BoardReadings& readings, const CountRows& rows, std::size_t static_samples) {
  StaticMeans means;
  for (std::size_t k = 0; k < static_samples; ++k) {
    means.f_b += readings.f_b(rows[k]);
    means.b_b += readings.b_b(rows[k]);
  }
  means.f_b /= static_cast<double>(static_samples);
  means.b_b /= static_cast<double>(static_samples);
  return means;
}

std::size_t static_start_samples(std::size_t n, double duration_s, double seconds, const char* who) {
  const std::size_t count = SampleClock(duration_s, n).samples_in(seconds);
  if (count < 10 || count >= n)
    throw SolveError(fmt::format("{}: the static start ({} s) is shorter than 10 samples or the whole recording", who, seconds));
  return count;
}

}  // namespace navbench::estimator

#include "estimator/gyro_mag_detector.h"

#include "common/frames.h"
#include "common/sample_clock.h"

#include <cmath>

#include "common/error.h"
#include "estimator/attitude_filter.h"
#include "estimator/board_readings.h"

namespace navbench::estimator {

void GyroMagDetector::start(const BoardDatasheet& sheet, const SessionInfo& session) {
  sheet_ = sheet;
  session_ = session;
}

void GyroMagDetector::feed_sample(const LogSlot& slot) {
  counts_.push_back(slot.valid ? slot.sample.counts : (counts_.empty() ? slot.sample.counts : counts_.back()));
  valid_.push_back(slot.valid);
}

Estimate GyroMagDetector::finish() {
  const std::size_t n = counts_.size();
  if (n == 0) throw SolveError("gyro-mag-consistency: the board log holds no sample");
  const SampleClock clock(session_.duration_s, n);
  const double dt = clock.dt_s();
  const std::size_t static_n = static_start_samples(n, session_.duration_s, options_.static_start_s, "gyro-mag-consistency");
  const BoardReadings readings(sheet_, static_gyro_zero(sheet_, counts_, static_n));

  // references from the static start: gravity direction, field magnitude and direction
  Vec3 gravity_b = Vec3::Zero(), field_b = Vec3::Zero();
  for (std::size_t k = 0; k < static_n; ++k) {
    gravity_b += readings.f_b(as_count_row(counts_[k]));
    field_b += readings.b_b(as_count_row(counts_[k]));
  }
  field_b /= static_cast<double>(static_n);
  AttitudeFilter filter(gravity_b, field_b, readings.omega_b(as_count_row(counts_[0])),
                        {options_.tilt_time_s, options_.correction_time_s});

  const double gate = options_.heading_gate_deg * kRadPerDeg;
  double flagged_for_s = 0.0;
  Estimate estimate;
  estimate.detections.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const CountRow row = as_count_row(counts_[k]);
    // the magnetometer's heading against the propagated one
    const Vec3 b = readings.b_b(row);
    const double innovation = filter.heading_innovation(b);
    const double magnitude_change = std::abs(b.norm() - filter.field_reference_uT());
    const double score = std::max(std::abs(innovation) / gate, magnitude_change / options_.magnitude_gate_uT);
    const bool flagged = score > 1.0;
    // a flagged sample corrects nothing; flagged too long, start again from the magnetometer
    if (!flagged) {
      flagged_for_s = 0.0;
    } else if ((flagged_for_s += dt) > options_.reanchor_after_s) {
      filter.reanchor_heading(innovation);
      flagged_for_s = 0.0;
    }
    filter.update(readings.omega_b(row), readings.f_b(row), flagged ? std::nullopt : std::optional<double>(innovation), dt);
    estimate.detections.push_back({clock.sample_time_ns(k), score, flagged});
  }
  return estimate;
}

}  // namespace navbench::estimator

#include "estimator/disturbance/disturbance_detector.h"

#include <cmath>
#include <utility>

#include "common/earth_field.h"
#include "common/error.h"
#include "common/frames.h"
#include "common/sample_clock.h"
#include "estimator/board_readings.h"
#include "estimator/disturbance/disturbance_monitor.h"

namespace navbench::estimator {

PlaceField place_field(const SessionInfo& session) {
  PlaceField place;
  if (!session.has_origin) return place;
  const Vec3 b_n = EarthField().field_n_uT(session.origin_lat_deg, session.origin_lon_deg, session.origin_height_m, session.date_year);
  place.norm_uT = b_n.norm();
  place.dip_deg = std::atan2(-b_n.z(), b_n.head<2>().norm()) * kDegPerRad;
  return place;
}

DisturbanceDetector::DisturbanceDetector(std::string test, DisturbanceDetectorOptions options)
    : test_(std::move(test)), options_(std::move(options)) {
  make_disturbance_test(test_, options_.tests, {});  // an unknown name or a bad list fails here
}

void DisturbanceDetector::start(const BoardDatasheet& sheet, const SessionInfo& session) {
  sheet_ = sheet;
  session_ = session;
}

void DisturbanceDetector::feed_sample(const LogSlot& slot) {
  // a damaged line repeats the previous sample (the rate then reads as no rotation for a step)
  counts_.push_back(slot.valid || counts_.empty() ? slot.sample.counts : counts_.back());
}

Estimate DisturbanceDetector::finish() {
  const std::size_t n = counts_.size();
  if (n == 0) throw SolveError(test_ + ": the board log holds no sample");
  const SampleClock clock(session_.duration_s, n);
  const std::size_t static_n = static_start_samples(n, session_.duration_s, options_.static_start_s, test_.c_str());
  const BoardReadings readings(sheet_, static_gyro_zero(sheet_, counts_, static_n));
  DisturbanceMonitor monitor(test_, options_.tests, place_field(session_), sheet_.mag.zero_sigma_si());
  Estimate estimate;
  estimate.detections.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const CountRow row = as_count_row(counts_[k]);
    const double score = monitor.update(readings.omega_b(row), readings.f_b(row), readings.b_b(row), clock.dt_s()).score;
    estimate.detections.push_back({clock.sample_time_ns(k), score, score > options_.flag_threshold});
  }
  return estimate;
}

}  // namespace navbench::estimator

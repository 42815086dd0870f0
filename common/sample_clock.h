#pragma once
// The one clock of a board log. The log has no timestamps: N samples over the duration the
// user states (recording.json), so dt = duration / N (thesis Listing B.4) and sample k is
// taken at (k + 1/2) dt, the middle of its interval [k dt, (k + 1) dt). Estimators, the
// recording driver (which interleaves reference points and GNSS fixes with the samples) and
// imu.csv all use this clock; the board's nominal rate is only a check on N.
#include <cstddef>

#include "common/time.h"

namespace navbench {

class SampleClock {
 public:
  SampleClock(double duration_s, std::size_t samples);
  double dt_s() const { return dt_s_; }
  std::size_t samples() const { return samples_; }
  double sample_time_s(std::size_t k) const { return (static_cast<double>(k) + 0.5) * dt_s_; }
  TimeNs sample_time_ns(std::size_t k) const { return from_seconds(sample_time_s(k)); }
  // the start of sample k's interval, k dt (the end of the recording for k = N)
  TimeNs boundary_time_ns(std::size_t k) const { return from_seconds(static_cast<double>(k) * dt_s_); }
  // how many whole samples the first `seconds` hold
  std::size_t samples_in(double seconds) const { return static_cast<std::size_t>(seconds / dt_s_); }

 private:
  double duration_s_;
  std::size_t samples_;
  double dt_s_;
};

}  // namespace navbench

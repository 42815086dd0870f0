#pragma once
// Scoring a track in one pass over the truth, which is read a sample at a time: the track
// meets the truth at its own times (cubic Hermite between the two truth samples around each)
// and every metric is an accumulator fed in time order. So the truth of a 10.5-hour
// recording (3.8 M samples at 100 Hz, 0.6 GB as TruthSample) is never held whole, and the
// in-memory metrics (bench/metrics.h) are this same pass over a Truth in memory.
#include <cstddef>
#include <optional>
#include <vector>

#include "bench/metrics.h"
#include "common/truth_io.h"

namespace navbench::bench {

// Truth samples in time order.
class TruthSource {
 public:
  virtual ~TruthSource() = default;
  virtual bool next(TruthSample& sample) = 0;  // false after the last
};

class TruthInMemory final : public TruthSource {
 public:
  explicit TruthInMemory(const Truth& truth) : truth_(truth) {}
  bool next(TruthSample& sample) override {
    if (k_ >= truth_.samples.size()) return false;
    sample = truth_.samples[k_++];
    return true;
  }

 private:
  const Truth& truth_;
  std::size_t k_ = 0;
};

class TruthFromFile final : public TruthSource {
 public:
  explicit TruthFromFile(const std::filesystem::path& truth_csv) : reader_(truth_csv) {}
  bool next(TruthSample& sample) override { return reader_.next(sample); }

 private:
  TruthCsvReader reader_;
};

// What the pass learns of the truth alone: its time span, and the mean specific force and
// angular rate in board axes (the true inputs a mean-input calibration is scored against).
struct TruthSummary {
  std::size_t samples = 0;
  TimeNs first_t_ns = 0, last_t_ns = 0;
  Vec3 mean_f_b_mps2 = Vec3::Zero(), mean_omega_b_rads = Vec3::Zero();
};

struct TrackScores {
  Metrics position, vertical_and_attitude, outages, consistency;  // as bench/metrics.h defines them
  double coverage = 0.0;  // track_coverage
  TruthSummary truth;
};

struct ScoringOptions {
  double floor_height_m = 3.0;     // storey height (m)
  std::vector<Interval> outages;   // GNSS outages (s)
  double coverage_gap_s = 1.0;     // a truth sample is covered by a track sample this near (s)
};

// The track must not be empty; the source must hold at least one sample.
TrackScores score_track(const Track& track, TruthSource& truth, const ScoringOptions& options);

}  // namespace navbench::bench

#include "estimator/thesis_parallel_double.h"

#include <algorithm>

#include "common/error.h"
#include "common/frames.h"
#include "common/sample_clock.h"
#include "estimator/board_readings.h"
#include "estimator/known_positions.h"
#include "estimator/temperature_correction.h"

namespace navbench::estimator {
namespace {

constexpr int kAccel[3] = {static_cast<int>(LogColumn::kAccelX), static_cast<int>(LogColumn::kAccelY),
                           static_cast<int>(LogColumn::kAccelZ)};
constexpr int kTemperature = static_cast<int>(LogColumn::kTemperature);

Vec3 axis_conditions(const ParallelDoubleSolution& solution) {
  return {solution.axes[0].condition, solution.axes[1].condition, solution.axes[2].condition};
}

}  // namespace

void ThesisParallelDouble::start(const BoardDatasheet& sheet, const SessionInfo& session) {
  sheet_ = sheet;
  session_ = session;
}

void ThesisParallelDouble::feed_sample(const LogSlot& slot) { samples_.feed(slot); }

void ThesisParallelDouble::feed_reference(const ReferencePoint& point) { references_.push_back(point); }

void ThesisParallelDouble::feed_gnss(const GnssPosition& fix) {
  if (options_.gnss_fixes) gnss_.push_back({fix.t_ns, fix.p_n, options_.gnss_sigma_m});
}

Estimate ThesisParallelDouble::finish() {
  if (!samples_.any_valid()) throw SolveError("the board log holds no valid sample");
  // the static start over the samples as logged: the seed's smoothing leaves too few in a 1 s start
  const auto& logged = samples_.rows();
  const std::size_t static_n = static_start_samples(logged.size(), session_.duration_s, options_.static_start_s, "thesis-parallel-double");
  const StaticMeans at_rest = static_means(BoardReadings(sheet_, Vec3::Zero()), logged, static_n);
  CountRows averaged;
  const CountRows& rows = seed_block_average(samples_.rows(), options_.smooth, averaged);
  ParallelDoubleProblem pb;
  // the log has no timestamps: dt = duration / number of samples (Listing B.4)
  pb.dt_s = SampleClock(session_.duration_s, samples_.rows().size()).dt_s() * options_.smooth;
  pb.nominal_offset_counts = sheet_.accel.zero_counts;
  pb.nominal_scale_mps2_per_count = 1.0 / sheet_.accel_counts_per_mps2();
  pb.counts.reserve(rows.size());
  for (const auto& row : rows) {
    Vec3 a;
    for (int i = 0; i < 3; ++i) {
      const double raw = row[static_cast<std::size_t>(kAccel[i])];
      a[i] = options_.temperature_correction ? temperature_corrected(raw, row[kTemperature], sheet_.accel) : raw;
    }
    pb.counts.push_back(a);
  }
  // the rows are in pb.counts now: freed before the track, which is as long (a 10.5 h log's
  // estimate fits in 300 MB only so)
  averaged = CountRows();
  samples_.release();
  KnownPositions known = known_positions(references_, gnss_, "thesis-parallel-double");
  // solved in the board's start frame: the board keeps its attitude, so its axes are that frame's
  const StartFrame frame(known.start_n, options_.known_positions_in_board_frame
                                            ? 0.0
                                            : start_heading_rad(at_rest.f_b, at_rest.b_b, session_, false));
  known = in_start_frame(std::move(known), frame);
  pb.v0_n = frame.vector_to_start(session_.v0_n);
  pb.start_n = known.start_n;
  pb.fixes = std::move(known.fixes);

  const ParallelDoubleSolution solution = solve_parallel_double(pb, options_.solver);
  std::vector<Vec3>().swap(pb.counts);
  Estimate estimate;
  Track& track = estimate.smoothed.emplace();  // through every fix: an interpolation
  track.samples.reserve(solution.path_n.size());
  for (std::size_t k = 0; k < solution.path_n.size(); ++k)
    track.samples.push_back({from_seconds(static_cast<double>(k) * pb.dt_s), frame.position_to_enu(solution.path_n[k]), std::nullopt});
  estimate.calibration.accel = accel_calibration(solution.axes, BiasDatum::kMeanInput);  // gravity is in the offsets
  estimate.diagnostics.axis_condition = axis_conditions(solution);
  estimate.diagnostics.start_heading_deg = frame.heading_rad() * kDegPerRad;
  return estimate;
}

}  // namespace navbench::estimator

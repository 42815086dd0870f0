#include "bench/realdata/orientation_metrics.h"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "common/error.h"
#include "common/frames.h"

namespace navbench::realdata {
namespace {

constexpr TimeNs kMatchTolerance_ns = 1'000'000;

// For each truth sample, the estimate sample at the same time, or nullptr.
std::vector<const TrackSample*> match(const Track& estimate, const OrientationTruth& truth) {
  std::vector<const TrackSample*> matched(truth.samples.size(), nullptr);
  std::size_t j = 0;
  for (std::size_t i = 0; i < truth.samples.size(); ++i) {
    const TimeNs t = truth.samples[i].t_ns;
    while (j + 1 < estimate.samples.size() && std::llabs(estimate.samples[j + 1].t_ns - t) <= std::llabs(estimate.samples[j].t_ns - t)) ++j;
    if (j < estimate.samples.size() && std::llabs(estimate.samples[j].t_ns - t) <= kMatchTolerance_ns && estimate.samples[j].q_nb)
      matched[i] = &estimate.samples[j];
  }
  return matched;
}

}  // namespace

OrientationError orientation_error(const Quat& q_est, const Quat& q_true) {
  const Quat e = q_est * q_true.conjugate();
  const double w = std::abs(e.w()), z = std::abs(e.z());  // q and -q are one rotation
  OrientationError out;
  out.total_deg = 2.0 * std::acos(std::min(1.0, w)) * kDegPerRad;
  out.heading_deg = 2.0 * std::atan(z / w) * kDegPerRad;
  out.inclination_deg = 2.0 * std::acos(std::min(1.0, std::sqrt(e.w() * e.w() + e.z() * e.z()))) * kDegPerRad;
  return out;
}

BroadScores broad_scores(const Track& estimate, const OrientationTruth& truth) {
  const auto matched = match(estimate, truth);
  double sum_total = 0, sum_heading = 0, sum_incl = 0;
  long with_truth = 0, scored = 0;
  for (std::size_t i = 0; i < truth.samples.size(); ++i) {
    const auto& t = truth.samples[i];
    if (!t.scored || !t.q_nb) continue;
    ++with_truth;
    if (!matched[i]) continue;
    const OrientationError e = orientation_error(*matched[i]->q_nb, *t.q_nb);
    sum_total += e.total_deg * e.total_deg;
    sum_heading += e.heading_deg * e.heading_deg;
    sum_incl += e.inclination_deg * e.inclination_deg;
    ++scored;
  }
  if (with_truth == 0) throw SolveError("the answer key scores no sample with optical truth");
  BroadScores s;
  s.scored_samples = scored;
  s.coverage = static_cast<double>(scored) / static_cast<double>(with_truth);
  if (s.coverage < 0.9)
    throw SolveError(fmt::format("the track has an orientation at {:.1f} % of the scored samples (at least 90 % needed)", 100.0 * s.coverage));
  s.total_rmse_deg = std::sqrt(sum_total / static_cast<double>(scored));
  s.heading_rmse_deg = std::sqrt(sum_heading / static_cast<double>(scored));
  s.inclination_rmse_deg = std::sqrt(sum_incl / static_cast<double>(scored));
  return s;
}

std::vector<OrientationError> error_series(const Track& estimate, const OrientationTruth& truth) {
  const auto matched = match(estimate, truth);
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<OrientationError> out(truth.samples.size(), OrientationError{nan, nan, nan});
  for (std::size_t i = 0; i < truth.samples.size(); ++i)
    if (matched[i] && truth.samples[i].q_nb) out[i] = orientation_error(*matched[i]->q_nb, *truth.samples[i].q_nb);
  return out;
}

}  // namespace navbench::realdata

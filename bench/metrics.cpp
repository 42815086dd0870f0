#include "bench/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include "bench/track_scoring.h"
#include "common/error.h"

namespace navbench::bench {

PositionErrors position_errors(const Track& track, const Truth& truth) {
  PositionErrors out;
  for (const auto& s : track.samples) {
    out.t_ns.push_back(s.t_ns);
    out.error_m.push_back((s.p_n - interpolate_truth(truth, s.t_ns).p_n).norm());
  }
  return out;
}

namespace {

TrackScores scores_in_memory(const Track& track, const Truth& truth, double floor_height_m = 3.0,
                             const std::vector<Interval>& outages = {}) {
  TruthInMemory source(truth);
  return score_track(track, source, {floor_height_m, outages, 1.0});
}

}  // namespace

Metrics consistency_metrics(const Track& track, const Truth& truth) { return scores_in_memory(track, truth).consistency; }

AttitudeError broad_attitude_error(const Quat& q_est_nb, const Quat& q_true_nb) {
  constexpr double kDeg = 180.0 / 3.14159265358979323846;
  const Quat e = q_est_nb * q_true_nb.conjugate();
  const double w = std::abs(e.w()), x = e.x(), y = e.y(), z = std::abs(e.z());
  // the atan2 forms equal BROAD's 2 acos|w| and 2 acos sqrt(w^2 + z^2) for a unit
  // quaternion, without acos's loss of precision near zero error
  AttitudeError out;
  out.total_deg = 2.0 * std::atan2(std::sqrt(x * x + y * y + z * z), w) * kDeg;
  out.heading_deg = 2.0 * std::atan2(z, w) * kDeg;
  out.inclination_deg = 2.0 * std::atan2(std::sqrt(x * x + y * y), std::sqrt(w * w + z * z)) * kDeg;
  return out;
}

Metrics vertical_and_attitude_metrics(const Track& track, const Truth& truth, double floor_height_m) {
  return scores_in_memory(track, truth, floor_height_m).vertical_and_attitude;
}

Metrics outage_metrics(const Track& track, const Truth& truth, const std::vector<Interval>& outages) {
  return scores_in_memory(track, truth, 3.0, outages).outages;
}

RigidAlignment umeyama_alignment(const std::vector<Vec3>& est, const std::vector<Vec3>& truth) {
  AlignmentMoments moments;
  for (std::size_t i = 0; i < est.size(); ++i) moments.add(est[i], truth[i]);
  return moments.alignment();
}

double rpe_rmse_m(const std::vector<Vec3>& est, const std::vector<Vec3>& truth, double delta_m) {
  DisplacementPairs pairs(delta_m);
  for (std::size_t i = 0; i < est.size(); ++i) pairs.add(est[i], truth[i]);
  return pairs.rmse();
}

double track_coverage(const Track& track, const Truth& truth, double max_gap_s) {
  if (truth.samples.empty() || track.samples.empty()) return 0.0;
  TruthInMemory source(truth);
  return score_track(track, source, {3.0, {}, max_gap_s}).coverage;
}

Metrics position_metrics(const Track& track, const Truth& truth) { return scores_in_memory(track, truth).position; }

}  // namespace navbench::bench

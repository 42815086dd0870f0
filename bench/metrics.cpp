#include "bench/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>
#include <Eigen/Geometry>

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

Metrics consistency_metrics(const Track& track, const Truth& truth) {
  double pos_sum = 0, att_sum = 0;
  long pos_n = 0, att_n = 0;
  for (const auto& s : track.samples) {
    if (!s.P_p_m2 && !s.P_th_rad2) continue;
    const TruthSample t = interpolate_truth(truth, s.t_ns);
    if (s.P_p_m2) {
      const Vec3 e = t.p_n - s.p_n;
      pos_sum += e.dot(s.P_p_m2->ldlt().solve(e));
      ++pos_n;
    }
    if (s.P_th_rad2 && s.q_nb) {
      const Eigen::AngleAxisd turn((t.q_nb * s.q_nb->conjugate()).normalized());
      const Vec3 e = turn.angle() * turn.axis();
      att_sum += e.dot(s.P_th_rad2->ldlt().solve(e));
      ++att_n;
    }
  }
  Metrics m;
  if (pos_n) m.emplace_back("nees_position_mean", pos_sum / static_cast<double>(pos_n));
  if (att_n) m.emplace_back("nees_attitude_mean", att_sum / static_cast<double>(att_n));
  return m;
}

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
  double up_sq = 0, total_sq = 0, heading_sq = 0, incl_sq = 0, floors_right = 0;
  bool attitude = true;
  const double z0 = track.samples.front().p_n.z();
  const bool floors_change = std::any_of(truth.samples.begin(), truth.samples.end(), [](const auto& s) { return s.floor != 0; });
  for (const auto& s : track.samples) {
    const TruthSample t = interpolate_truth(truth, s.t_ns);
    floors_right += std::lround((s.p_n.z() - z0) / floor_height_m) == t.floor;
    up_sq += (s.p_n.z() - t.p_n.z()) * (s.p_n.z() - t.p_n.z());
    if (!s.q_nb) {
      attitude = false;
      continue;
    }
    const AttitudeError e = broad_attitude_error(*s.q_nb, t.q_nb);
    total_sq += e.total_deg * e.total_deg;
    heading_sq += e.heading_deg * e.heading_deg;
    incl_sq += e.inclination_deg * e.inclination_deg;
  }
  const double n = static_cast<double>(track.samples.size());
  Metrics m = {{"vertical_rmse_m", std::sqrt(up_sq / n)}};
  if (floors_change) m.emplace_back("floor_correct_pct", 100.0 * floors_right / n);
  if (attitude)
    m.insert(m.end(), {{"attitude_rmse_deg", std::sqrt(total_sq / n)},
                       {"heading_rmse_deg", std::sqrt(heading_sq / n)},
                       {"inclination_rmse_deg", std::sqrt(incl_sq / n)}});
  return m;
}

Metrics outage_metrics(const Track& track, const Truth& truth, const std::vector<Interval>& outages) {
  if (outages.empty()) return {};
  double worst_error = 0.0, worst_pct = 0.0, worst_end = 0.0;
  for (const auto& o : outages) {
    const TimeNs a = from_seconds(o.start_s), b = from_seconds(o.end_s);
    double max_error = 0.0, end_error = 0.0;
    for (const auto& s : track.samples)
      if (s.t_ns >= a && s.t_ns < b) {
        const double e = (s.p_n - interpolate_truth(truth, s.t_ns).p_n).norm();
        max_error = std::max(max_error, e);
        end_error = e;  // the last sample before the fixes return
      }
    worst_end = std::max(worst_end, end_error);
    double distance = 0.0;
    Vec3 previous = interpolate_truth(truth, a).p_n;
    for (const auto& s : truth.samples)
      if (s.t_ns > a && s.t_ns < b) {
        distance += (s.p_n - previous).norm();
        previous = s.p_n;
      }
    distance += (interpolate_truth(truth, b).p_n - previous).norm();
    worst_error = std::max(worst_error, max_error);
    if (distance > 0) worst_pct = std::max(worst_pct, 100.0 * max_error / distance);
  }
  return {{"outage_max_error_m", worst_error}, {"outage_drift_pct", worst_pct}, {"outage_end_error_m", worst_end}};
}

RigidAlignment umeyama_alignment(const std::vector<Vec3>& est, const std::vector<Vec3>& truth) {
  RigidAlignment out;
  if (est.size() < 3) return out;
  Eigen::Matrix3Xd src(3, static_cast<Eigen::Index>(est.size())), dst(3, static_cast<Eigen::Index>(truth.size()));
  for (std::size_t i = 0; i < est.size(); ++i) {
    src.col(static_cast<Eigen::Index>(i)) = est[i];
    dst.col(static_cast<Eigen::Index>(i)) = truth[i];
  }
  const Eigen::Matrix4d T = Eigen::umeyama(src, dst, false);
  out.R = T.topLeftCorner<3, 3>();
  out.t = T.topRightCorner<3, 1>();
  return out;
}

double rpe_rmse_m(const std::vector<Vec3>& est, const std::vector<Vec3>& truth, double delta_m) {
  std::vector<double> travelled(truth.size(), 0.0);
  for (std::size_t i = 1; i < truth.size(); ++i) travelled[i] = travelled[i - 1] + (truth[i] - truth[i - 1]).norm();
  double sum_sq = 0.0;
  std::size_t pairs = 0, j = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    j = std::max(j, i + 1);
    while (j < truth.size() && travelled[j] - travelled[i] < delta_m) ++j;
    if (j >= truth.size()) break;
    const double e = ((est[j] - est[i]) - (truth[j] - truth[i])).norm();
    sum_sq += e * e;
    ++pairs;
  }
  return pairs ? std::sqrt(sum_sq / static_cast<double>(pairs)) : std::numeric_limits<double>::quiet_NaN();
}

double track_coverage(const Track& track, const Truth& truth, double max_gap_s) {
  if (truth.samples.empty() || track.samples.empty()) return 0.0;
  const TimeNs gap_ns = from_seconds(max_gap_s);
  std::size_t covered = 0, j = 0;
  for (const auto& s : truth.samples) {
    // the track samples are in time order: the nearest one is at j or j - 1
    while (j < track.samples.size() && track.samples[j].t_ns < s.t_ns) ++j;
    TimeNs nearest = std::numeric_limits<TimeNs>::max();
    if (j < track.samples.size()) nearest = track.samples[j].t_ns - s.t_ns;
    if (j > 0) nearest = std::min(nearest, s.t_ns - track.samples[j - 1].t_ns);
    covered += nearest <= gap_ns;
  }
  return static_cast<double>(covered) / static_cast<double>(truth.samples.size());
}

Metrics position_metrics(const Track& track, const Truth& truth) {
  if (track.samples.empty()) throw InputError("estimate holds no track samples");
  // the truth at the estimate's times, once, for every metric below
  std::vector<Vec3> est_p, true_p;
  for (const auto& s : track.samples) {
    est_p.push_back(s.p_n);
    true_p.push_back(interpolate_truth(truth, s.t_ns).p_n);
  }
  double sum_sq = 0.0, max_error = 0.0;
  for (std::size_t i = 0; i < est_p.size(); ++i) {
    const double v = (est_p[i] - true_p[i]).norm();
    sum_sq += v * v;
    max_error = std::max(max_error, v);
  }
  double excursion = 0.0;
  for (const auto& p : est_p) excursion = std::max(excursion, std::abs(p.x() - est_p.front().x()));
  double truth_excursion = 0.0;
  for (const auto& s : truth.samples)
    truth_excursion = std::max(truth_excursion, std::abs(s.p_n.x() - truth.samples.front().p_n.x()));
  const RigidAlignment align = umeyama_alignment(est_p, true_p);
  double aligned_sq = 0.0;
  for (std::size_t i = 0; i < est_p.size(); ++i) aligned_sq += (align.R * est_p[i] + align.t - true_p[i]).squaredNorm();
  const double n = static_cast<double>(est_p.size());
  return {{"ate_rmse_m", std::sqrt(sum_sq / n)},
          {"max_error_m", max_error},
          {"final_error_m", (est_p.back() - true_p.back()).norm()},
          {"max_excursion_x_m", excursion},
          {"truth_max_excursion_x_m", truth_excursion},
          {"ape_aligned_rmse_m", std::sqrt(aligned_sq / n)},
          {"rpe_truth_5m_rmse_m", rpe_rmse_m(est_p, true_p, 5.0)}};
}

}  // namespace navbench::bench

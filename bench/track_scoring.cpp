#include "bench/track_scoring.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <functional>
#include <limits>
#include <optional>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include "common/error.h"

namespace navbench::bench {
namespace {

// Walks the truth forward: at(t) for non-decreasing t, each sample read handed to the
// observer once, in time order, with the sample read before it.
class TruthWalk {
 public:
  using Observer = std::function<void(const TruthSample& sample, const TruthSample* before)>;
  TruthWalk(TruthSource& source, Observer observer) : source_(source), observer_(std::move(observer)) { advance(); }

  // As interpolate_truth: the first sample up to it, the last from it, else cubic Hermite
  // between the samples around t.
  TruthSample at(TimeNs t_ns) {
    while (next_ && next_->t_ns <= t_ns) advance();
    if (t_ns <= front_.t_ns) return front_;
    if (!next_) return *last_;
    return interpolate_between(*last_, *next_, t_ns);
  }
  void drain() {
    while (next_) advance();
  }

 private:
  void advance() {
    if (next_) last_ = next_;
    TruthSample s;
    if (!source_.next(s)) {
      if (!last_) throw InputError("the truth holds no samples");
      next_.reset();
      return;
    }
    if (!last_ && !next_) front_ = s;
    observer_(s, last_ ? &*last_ : nullptr);
    next_ = s;
  }

  TruthSource& source_;
  Observer observer_;
  TruthSample front_;
  std::optional<TruthSample> last_, next_;
};

// The distance the truth travels in one outage [a, b), from the truth interpolated at a,
// through the samples inside, to the truth interpolated at b.
class OutageDistance {
 public:
  OutageDistance(TimeNs a, TimeNs b) : a_(a), b_(b) {}
  void observe(const TruthSample& s, const TruthSample* before) {
    if (done_) return;
    if (!started_) {
      if (s.t_ns <= a_) return;
      previous_ = before ? interpolate_between(*before, s, a_).p_n : s.p_n;
      started_ = true;
    }
    if (s.t_ns < b_) {
      distance_ += (s.p_n - previous_).norm();
      previous_ = s.p_n;
      return;
    }
    if (s.t_ns > b_ || !before) {
      finish(before && before->t_ns <= b_ ? interpolate_between(*before, s, b_).p_n : s.p_n);
    }
  }
  // After the last sample: what is still open ends at the truth's last position.
  void finish_at_end(const Vec3& back_p) {
    if (done_) return;
    if (!started_) previous_ = back_p;
    finish(back_p);
  }
  double distance() const { return distance_; }
  bool contains(TimeNs t_ns) const { return t_ns >= a_ && t_ns < b_; }

 private:
  void finish(const Vec3& p_b) {
    distance_ += (p_b - previous_).norm();
    done_ = true;
  }
  TimeNs a_, b_;
  bool started_ = false, done_ = false;
  Vec3 previous_ = Vec3::Zero();
  double distance_ = 0.0;
};

}  // namespace

void AlignmentMoments::add(const Vec3& est, const Vec3& truth) {
  if (n_ == 0) shift_est_ = est, shift_true_ = truth;
  const Vec3 x = est - shift_est_, y = truth - shift_true_;
  sx_ += x;
  sy_ += y;
  sxx_ += x.squaredNorm();
  syy_ += y.squaredNorm();
  cyx_ += y * x.transpose();
  sum_sq_ += (est - truth).squaredNorm();
  ++n_;
}

RigidAlignment AlignmentMoments::alignment() const {
  RigidAlignment out;
  if (n_ < 3) return out;
  const double n = static_cast<double>(n_);
  const Vec3 mx = sx_ / n, my = sy_ / n;
  const Mat3 sigma = cyx_ / n - my * mx.transpose();  // cross-covariance, truth x estimate
  const Eigen::JacobiSVD<Mat3> svd(sigma, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 S = Mat3::Identity();
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0) S(2, 2) = -1;  // a rotation, not a reflection
  out.R = svd.matrixU() * S * svd.matrixV().transpose();
  out.t = (my + shift_true_) - out.R * (mx + shift_est_);
  return out;
}

double AlignmentMoments::aligned_sum_sq() const {
  if (n_ < 3) return sum_sq_;
  const double n = static_cast<double>(n_);
  const Vec3 mx = sx_ / n, my = sy_ / n;
  const Mat3 C = cyx_ - n * my * mx.transpose();
  const double centred = (sxx_ - n * mx.squaredNorm()) + (syy_ - n * my.squaredNorm()) - 2.0 * (alignment().R * C.transpose()).trace();
  return std::max(0.0, centred);
}

void DisplacementPairs::add(const Vec3& est, const Vec3& truth) {
  if (have_last_) travelled_ += (truth - last_true_).norm();
  last_true_ = truth;
  have_last_ = true;
  // each waiting sample pairs with the first sample the truth reaches delta further
  while (!waiting_.empty() && travelled_ - waiting_.front().travelled >= delta_m_) {
    const Waiting& i = waiting_.front();
    const double e = ((est - i.est) - (truth - i.truth)).norm();
    sum_sq_ += e * e;
    ++pairs_;
    waiting_.pop_front();
  }
  waiting_.push_back({est, truth, travelled_});
}

double DisplacementPairs::rmse() const {
  return pairs_ ? std::sqrt(sum_sq_ / static_cast<double>(pairs_)) : std::numeric_limits<double>::quiet_NaN();
}

TrackScores score_track(const Track& track, TruthSource& source, const ScoringOptions& options) {
  if (track.samples.empty()) throw InputError("estimate holds no track samples");
  TrackScores out;
  // the truth alone, sample by sample
  std::size_t covered = 0, j = 0;
  const TimeNs gap_ns = from_seconds(options.coverage_gap_s);
  bool floors_change = false;
  double truth_excursion = 0.0, truth_front_x = 0.0;
  Vec3 sum_f = Vec3::Zero(), sum_omega = Vec3::Zero(), back_p = Vec3::Zero();
  std::vector<OutageDistance> outage_distance;
  for (const auto& o : options.outages) outage_distance.emplace_back(from_seconds(o.start_s), from_seconds(o.end_s));
  TruthWalk walk(source, [&](const TruthSample& s, const TruthSample* before) {
    TruthSummary& t = out.truth;
    if (t.samples == 0) t.first_t_ns = s.t_ns, truth_front_x = s.p_n.x();
    ++t.samples;
    t.last_t_ns = s.t_ns;
    sum_f += s.f_b;
    sum_omega += s.omega_b;
    back_p = s.p_n;
    floors_change = floors_change || s.floor != 0;
    truth_excursion = std::max(truth_excursion, std::abs(s.p_n.x() - truth_front_x));
    // the track samples are in time order: the nearest one is at j or j - 1
    while (j < track.samples.size() && track.samples[j].t_ns < s.t_ns) ++j;
    TimeNs nearest = std::numeric_limits<TimeNs>::max();
    if (j < track.samples.size()) nearest = track.samples[j].t_ns - s.t_ns;
    if (j > 0) nearest = std::min(nearest, s.t_ns - track.samples[j - 1].t_ns);
    covered += nearest <= gap_ns;
    for (auto& d : outage_distance) d.observe(s, before);
  });

  // the track at the truth, sample by sample
  double sum_sq = 0.0, max_error = 0.0, final_error = 0.0, excursion = 0.0;
  AlignmentMoments alignment;
  DisplacementPairs pairs(5.0);
  double up_sq = 0, total_sq = 0, heading_sq = 0, incl_sq = 0, floors_right = 0;
  bool attitude = true;
  const double z0 = track.samples.front().p_n.z(), x0 = track.samples.front().p_n.x();
  std::vector<double> outage_max(options.outages.size(), 0.0), outage_end(options.outages.size(), 0.0);
  // the error the filter carried into each outage (at its first sample there), and how far the
  // error moved from it: what the outage added, without what the fixes had left
  std::vector<std::optional<Vec3>> outage_entry(options.outages.size());
  std::vector<double> outage_growth(options.outages.size(), 0.0);
  double pos_nees = 0, att_nees = 0;
  long pos_n = 0, att_n = 0;
  for (const auto& s : track.samples) {
    const TruthSample t = walk.at(s.t_ns);
    const double e = (s.p_n - t.p_n).norm();
    sum_sq += e * e;
    max_error = std::max(max_error, e);
    final_error = e;
    excursion = std::max(excursion, std::abs(s.p_n.x() - x0));
    alignment.add(s.p_n, t.p_n);
    pairs.add(s.p_n, t.p_n);
    for (std::size_t o = 0; o < options.outages.size(); ++o)
      if (outage_distance[o].contains(s.t_ns)) {
        outage_max[o] = std::max(outage_max[o], e);
        outage_end[o] = e;  // the last sample before the fixes return
        const Vec3 error_n = s.p_n - t.p_n;
        if (!outage_entry[o]) outage_entry[o] = error_n;
        outage_growth[o] = std::max(outage_growth[o], (error_n - *outage_entry[o]).norm());
      }
    floors_right += std::lround((s.p_n.z() - z0) / options.floor_height_m) == t.floor;
    up_sq += (s.p_n.z() - t.p_n.z()) * (s.p_n.z() - t.p_n.z());
    if (s.P_p_m2) {
      const Vec3 d = t.p_n - s.p_n;
      pos_nees += d.dot(s.P_p_m2->ldlt().solve(d));
      ++pos_n;
    }
    if (!s.q_nb) {
      attitude = false;
      continue;
    }
    if (s.P_th_rad2) {
      const Eigen::AngleAxisd turn((t.q_nb * s.q_nb->conjugate()).normalized());
      const Vec3 d = turn.angle() * turn.axis();
      att_nees += d.dot(s.P_th_rad2->ldlt().solve(d));
      ++att_n;
    }
    const AttitudeError a = broad_attitude_error(*s.q_nb, t.q_nb);
    total_sq += a.total_deg * a.total_deg;
    heading_sq += a.heading_deg * a.heading_deg;
    incl_sq += a.inclination_deg * a.inclination_deg;
  }
  walk.drain();
  for (auto& d : outage_distance) d.finish_at_end(back_p);

  const double n = static_cast<double>(track.samples.size());
  out.coverage = static_cast<double>(covered) / static_cast<double>(out.truth.samples);
  out.truth.mean_f_b_mps2 = sum_f / static_cast<double>(out.truth.samples);
  out.truth.mean_omega_b_rads = sum_omega / static_cast<double>(out.truth.samples);
  out.position = {{"ate_rmse_m", std::sqrt(sum_sq / n)},
                  {"max_error_m", max_error},
                  {"final_error_m", final_error},
                  {"max_excursion_x_m", excursion},
                  {"truth_max_excursion_x_m", truth_excursion},
                  {"ape_aligned_rmse_m", std::sqrt(alignment.aligned_sum_sq() / n)},
                  {"rpe_truth_5m_rmse_m", pairs.rmse()}};
  out.vertical_and_attitude = {{"vertical_rmse_m", std::sqrt(up_sq / n)}};
  if (floors_change) out.vertical_and_attitude.emplace_back("floor_correct_pct", 100.0 * floors_right / n);
  if (attitude)
    out.vertical_and_attitude.insert(out.vertical_and_attitude.end(), {{"attitude_rmse_deg", std::sqrt(total_sq / n)},
                                                                       {"heading_rmse_deg", std::sqrt(heading_sq / n)},
                                                                       {"inclination_rmse_deg", std::sqrt(incl_sq / n)}});
  if (!options.outages.empty()) {
    double worst_error = 0.0, worst_pct = 0.0, worst_end = 0.0, worst_growth_pct = 0.0;
    for (std::size_t o = 0; o < options.outages.size(); ++o) {
      worst_end = std::max(worst_end, outage_end[o]);
      worst_error = std::max(worst_error, outage_max[o]);
      if (outage_distance[o].distance() > 0) {
        worst_pct = std::max(worst_pct, 100.0 * outage_max[o] / outage_distance[o].distance());
        worst_growth_pct = std::max(worst_growth_pct, 100.0 * outage_growth[o] / outage_distance[o].distance());
      }
    }
    out.outages = {{"outage_max_error_m", worst_error},
                   {"outage_drift_pct", worst_pct},
                   {"outage_end_error_m", worst_end},
                   {"outage_growth_pct", worst_growth_pct}};
  }
  if (pos_n) out.consistency.emplace_back("nees_position_mean", pos_nees / static_cast<double>(pos_n));
  if (att_n) out.consistency.emplace_back("nees_attitude_mean", att_nees / static_cast<double>(att_n));
  return out;
}

}  // namespace navbench::bench

#include "estimator/ins/eskf.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "common/earth_field.h"
#include "common/error.h"
#include "common/normal_gravity.h"
#include "common/sample_clock.h"
#include "estimator/board_readings.h"
#include "estimator/ins/eskf_output.h"
#include "estimator/ins/kalman_update.h"
#include "estimator/ins/mag_field_fusion.h"
#include "estimator/ins/mag_heading_fusion.h"
#include "estimator/ins/nonholonomic_fusion.h"
#include "estimator/ins/position_fusion.h"
#include "estimator/ins/step_fusion.h"
#include "estimator/ins/strapdown.h"
#include "estimator/ins/tilt_fusion.h"
#include "estimator/ins/zero_motion_fusion.h"
#include "estimator/start_frame.h"

namespace navbench::estimator {
namespace {

using namespace ins;
constexpr double kRadPerDeg = std::numbers::pi / 180.0;

// The board's readings in SI, every sample, through the datasheet and eq 4.12.
struct Readings {
  std::vector<ImuReading> imu;
  std::vector<Vec3> b_b;  // field (uT)
};

Readings board_readings(const BoardDatasheet& sheet, const std::vector<CountRow>& rows) {
  const BoardReadings nominal(sheet, sheet.gyro.zero_counts);
  Readings r;
  r.imu.reserve(rows.size());
  r.b_b.reserve(rows.size());
  for (const auto& row : rows) {
    r.imu.push_back({sheet.gyro.to_si(nominal.gyro_counts(row)), sheet.accel.to_si(nominal.accel_counts(row))});
    r.b_b.push_back(nominal.b_b(row));
  }
  return r;
}

// Means and white noise of the static start.
struct StaticStart {
  Vec3 f_b = Vec3::Zero(), omega_b = Vec3::Zero(), b_b = Vec3::Zero();
  double accel_density = 0.0, gyro_density = 0.0;  // (m/s^2/sqrt(Hz)), (rad/s/sqrt(Hz))
  double gyro_mean_sigma = 0.0;                     // standard error of the mean rate (rad/s)
};

// A hand-held board is never as still as a table: over the seed's one-second "static" start
// the hand tilts it by a degree or more (degrees per second), which the mean rate takes for
// gyro bias and the heading then drifts by as much per second. The accelerometer sees the
// tilting part: gravity's direction in board axes turns by -theta, so between the first and
// the last quarter f_last - f_first = f_first x theta and theta_perp = -f_first x (f_last -
// f_first) / |f|^2. That rate is taken out of the zero; the turn about gravity it cannot see
// is left in the zero's uncertainty, as large as the tilt rate.
void remove_tilt_rate(const Readings& r, std::size_t n, double dt_s, double f_sample_sigma, StaticStart& s) {
  const std::size_t quarter = n / 4;
  if (quarter < 2) return;
  Vec3 first = Vec3::Zero(), last = Vec3::Zero();
  for (std::size_t k = 0; k < quarter; ++k) first += r.imu[k].f_b_mps2, last += r.imu[n - 1 - k].f_b_mps2;
  first /= static_cast<double>(quarter), last /= static_cast<double>(quarter);
  const double span_s = static_cast<double>(n - quarter) * dt_s;
  const Vec3 tilt_rate = -first.cross(last - first) / first.squaredNorm() / span_s;
  s.omega_b -= tilt_rate;
  const double seen_sigma = std::sqrt(2.0 / static_cast<double>(quarter)) * f_sample_sigma / first.norm() / span_s;
  s.gyro_mean_sigma = std::sqrt(s.gyro_mean_sigma * s.gyro_mean_sigma + seen_sigma * seen_sigma + tilt_rate.squaredNorm());
}

StaticStart static_start(const Readings& r, std::size_t n, double dt_s, const BoardDatasheet& sheet) {
  StaticStart s;
  for (std::size_t k = 0; k < n; ++k) s.f_b += r.imu[k].f_b_mps2, s.omega_b += r.imu[k].omega_b_rads, s.b_b += r.b_b[k];
  const double N = static_cast<double>(n);
  s.f_b /= N, s.omega_b /= N, s.b_b /= N;
  Vec3 var_f = Vec3::Zero(), var_w = Vec3::Zero();
  for (std::size_t k = 0; k < n; ++k) {
    var_f += (r.imu[k].f_b_mps2 - s.f_b).cwiseAbs2();
    var_w += (r.imu[k].omega_b_rads - s.omega_b).cwiseAbs2();
  }
  // a quiet channel still has its quantisation: one count's uniform spread at least
  const double accel_lsb = 1.0 / sheet.accel.counts_per_si(), gyro_lsb = 1.0 / sheet.gyro.counts_per_si();
  const double sf = std::max(std::sqrt(var_f.maxCoeff() / N), accel_lsb / std::sqrt(12.0));
  const double sw = std::max(std::sqrt(var_w.maxCoeff() / N), gyro_lsb / std::sqrt(12.0));
  s.accel_density = sf * std::sqrt(dt_s);
  s.gyro_density = sw * std::sqrt(dt_s);
  s.gyro_mean_sigma = sw / std::sqrt(N);
  remove_tilt_rate(r, n, dt_s, sf, s);
  return s;
}

// The attitude at the start: levelled by the mean specific force, its heading the
// magnetometer's against the model (start_frame.h).
Quat start_attitude(const StaticStart& s, const SessionInfo& session) {
  const Quat q_level = Quat::FromTwoVectors(s.f_b.normalized(), Vec3::UnitZ());
  const Vec3 x_level = q_level * Vec3::UnitX();
  const double heading = start_heading_rad(s.f_b, s.b_b, session, true);
  const double turn = heading - std::atan2(x_level.y(), x_level.x());
  return (Quat(Eigen::AngleAxisd(turn, Vec3::UnitZ())) * q_level).normalized();
}

// The prior 1-sigma of a triad's zero in SI: the datasheet's, else the option's.
double zero_sigma_si(const TriadDatasheet& triad, double fallback) {
  return triad.zero_sigma_counts > 0 ? triad.zero_sigma_counts / triad.counts_per_si() : fallback;
}

ErrorCov initial_covariance(const EskfOptions& o, const StaticStart& s, const BoardDatasheet& sheet) {
  ErrorCov P = ErrorCov::Zero();
  const auto set = [&](int at, int n, double sigma) {
    for (int i = at; i < at + n; ++i) P(i, i) = sigma * sigma;
  };
  set(kP, 3, o.initial_position_sigma_m);
  set(kV, 3, o.initial_velocity_sigma_mps);
  set(kTh, 2, o.initial_tilt_sigma_deg * kRadPerDeg);
  set(kTh + 2, 1, o.initial_heading_sigma_deg * kRadPerDeg);
  set(kBa, 3, zero_sigma_si(sheet.accel, o.accel_bias_sigma_mps2));
  set(kBg, 3, std::hypot(o.gyro_bias_sigma_dps * kRadPerDeg, s.gyro_mean_sigma));
  set(kKa, 3, o.accel_scale_sigma);
  set(kKg, 3, o.gyro_scale_sigma);
  set(kStep, 1, o.step_length_sigma_m);
  set(kGnss, 2, o.gnss_correlated_sigma_h_m);
  set(kGnss + 2, 1, o.gnss_correlated_sigma_v_m);
  const double hard_iron = o.mag_model == MagModel::kVector ? zero_sigma_si(sheet.mag, o.mag_hard_iron_sigma_uT) : 0.0;
  set(kMag, 3, hard_iron);
  // the start heading is the magnetometer's: its hard iron turns it by up to atan(h / B_h)
  const double horizontal_uT = std::max(1.0, s.b_b.norm() * 0.3);
  const double heading_sigma = std::hypot(o.initial_heading_sigma_deg * kRadPerDeg, std::atan(hard_iron / horizontal_uT));
  P(kTh + 2, kTh + 2) = heading_sigma * heading_sigma;
  return P;
}

// The Earth's field where the session is (the model's); without an origin, the static
// start's own field taken as undisturbed, with magnetic north for north.
struct FieldModel {
  Vec3 field_n_uT = Vec3::Zero();
  double heading_rad = std::numbers::pi / 2;
};

FieldModel field_model(const SessionInfo& session, const StaticStart& s, const Quat& q0) {
  FieldModel m;
  if (session.has_origin) {
    m.field_n_uT = EarthField().field_n_uT(session.origin_lat_deg, session.origin_lon_deg, session.origin_height_m, session.date_year);
    m.heading_rad = std::atan2(m.field_n_uT.y(), m.field_n_uT.x());
  } else {
    const Vec3 b_n = q0 * s.b_b;
    m.field_n_uT = Vec3(0.0, b_n.head<2>().norm(), b_n.z());
  }
  return m;
}

// A position measurement due at a sample.
struct PositionEvent {
  std::size_t sample = 0;
  Vec3 p_n = Vec3::Zero();
  double sigma_h_m = 0, sigma_v_m = 0;
  bool gated = false;  // a GNSS fix (tested), or a reference point (always taken)
};

class ForwardFilter {
 public:
  ForwardFilter(const EskfOptions& o, const Readings& r, double dt_s, double gravity_mps2, const FieldModel& field,
                const std::string& carrier, std::size_t static_n)
      : o_(o), r_(r), dt_s_(dt_s), g_n_(0, 0, -gravity_mps2), gravity_(gravity_mps2), field_(field), carrier_(carrier),
        static_n_(static_n) {}

  std::vector<Epoch> run(NominalState x, ErrorCov P, const ProcessNoise& q, const std::vector<bool>& still,
                         const std::vector<Step>& steps, const std::vector<PositionEvent>& fixes);

 private:
  // still: at rest (the detector's verdict, or the user's static start); detector_still: the
  // detector's own, which the zero-rate update needs (a hand that stands still still turns)
  void fuse_pseudo(std::size_t k, bool still, bool detector_still, const Step* step);
  bool fuse(const Measurement& m, double gate_nis);
  template <class Model>
  bool fuse_iterated(const Model& model, double gate_nis) {
    // relinearising pays only while the heading is still uncertain (a hard iron being learned)
    const bool uncertain = P_(kTh + 2, kTh + 2) > std::pow(5.0 * kRadPerDeg, 2);
    const UpdateResult u = iterated_kalman_update(x_, P_, model, gate_nis, uncertain ? o_.mag_iterations : 1);
    if (u.accepted) correction_ += u.correction;
    return u.accepted;
  }

  const EskfOptions& o_;
  const Readings& r_;
  double dt_s_;
  Vec3 g_n_;
  double gravity_;
  FieldModel field_;
  std::string carrier_;
  std::size_t static_n_;  // the user's static start (samples): the carrier stands, the hand may tilt
  NominalState x_;
  ErrorCov P_;
  ErrorVec correction_ = ErrorVec::Zero();
  std::size_t last_mag_ = 0;
  bool mag_started_ = false;
};

bool ForwardFilter::fuse(const Measurement& m, double gate_nis) {
  const UpdateResult u = kalman_update(x_, P_, m, gate_nis);
  if (u.accepted) correction_ += u.correction;
  return u.accepted;
}

void ForwardFilter::fuse_pseudo(std::size_t k, bool still, bool detector_still, const Step* step) {
  const double t_s = static_cast<double>(k) * dt_s_;
  if (o_.dead_reckoning && t_s > o_.static_start_s) return;
  const std::size_t half = static_cast<std::size_t>(std::max(1.0, 0.25 / dt_s_));
  Vec3 w = Vec3::Zero(), f = Vec3::Zero();
  if (still) {
    // window means of the rate and force around k (the detector's own window, causal up to it)
    const std::size_t lo = k > half ? k - half : 0, hi = std::min(r_.imu.size(), k + half + 1);
    for (std::size_t i = lo; i < hi; ++i) w += r_.imu[i].omega_b_rads, f += r_.imu[i].f_b_mps2;
    w /= static_cast<double>(hi - lo), f /= static_cast<double>(hi - lo);
    // a board starting to move slowly (a walker's first step, a car pulling away) looks still
    // to the detector, but its force is no longer gravity where the filter expects it
    still = tilt_measurement(x_, f, gravity_, o_.tilt_sigma_mps2).residual.norm() < o_.still_force_tolerance_mps2;
  }
  if (still) {
    fuse(zero_velocity_measurement(x_, o_.zero_velocity_sigma_mps), 0.0);
    if (detector_still) fuse(zero_rate_measurement(x_, w, o_.zero_rate_sigma_dps * kRadPerDeg), 0.0);
    fuse(tilt_measurement(x_, f, gravity_, o_.tilt_sigma_mps2), 0.0);
  } else if (carrier_ == "wheeled") {
    fuse(nonholonomic_measurement(x_, true, o_.nonholonomic_sigma_mps), 0.0);
  } else if (carrier_ == "pedestrian" || carrier_ == "pedestrian-free") {
    // a walker moves along the board's x and, on level ground, not up. Known defect: fused
    // every epoch these damp the gait's own sway and bob, and through their correlation with
    // the accelerometer's scale errors the filter learns scales that shrink the gait (the y
    // scale reaches 10-20 % over the 12-minute sports-field walk; docs/ins.md). A stride
    // model on cloned positions avoids that but scored worse on position so far.
    if (carrier_ == "pedestrian") fuse(nonholonomic_measurement(x_, false, o_.walker_sideways_sigma_mps), 0.0);
    if (o_.walker_vertical_sigma_mps > 0) fuse(level_walk_measurement(x_, o_.walker_vertical_sigma_mps), 0.0);
    // the speed says nothing of the direction: only once the filter's own velocity has one
    // (twice its uncertainty) is a step taken, and one that disagrees too much is not
    const double speed = x_.v_n.head<2>().norm(), speed_sigma = std::sqrt(P_.block<2, 2>(kV, kV).trace());
    if (step && step->cadence_hz > 0 && speed > 2.0 * speed_sigma)
      fuse(step_speed_measurement(x_, step->cadence_hz, o_.step_speed_sigma_mps), chi_square_quantile(1, o_.gate_probability));
  }
  const bool mag_due = !mag_started_ || static_cast<double>(k - last_mag_) * dt_s_ >= 1.0 / o_.mag_rate_hz;
  if (o_.use_magnetometer && mag_due) {
    const Vec3 b_earth = r_.b_b[k] - x_.hard_iron_b_uT;
    const FieldTest test = test_field(x_, b_earth, field_.field_n_uT);
    // while the hard iron is uncertain, so is the earth field's norm and dip the board sees
    const double slack = 2.0 * std::sqrt(P_.block<3, 3>(kMag, kMag).trace()) / field_.field_n_uT.norm();
    if (std::abs(test.norm_ratio - 1.0) <= o_.mag_norm_tolerance + slack &&
        std::abs(test.dip_error_deg) <= o_.mag_dip_tolerance_deg + slack * 180.0 / std::numbers::pi) {
      if (o_.mag_model == MagModel::kVector)
        // no innovation gate: the norm and dip test above is the disturbance test, and while
        // the hard iron is being learned the first turn's large innovation is the information
        fuse_iterated([&](const NominalState& x) { return mag_field_measurement(x, r_.b_b[k], field_.field_n_uT, o_.mag_field_sigma_uT); },
                      0.0);
      else
        fuse(mag_heading_measurement(x_, b_earth, field_.heading_rad, o_.mag_heading_sigma_deg * kRadPerDeg),
             chi_square_quantile(1, o_.gate_probability));
    }
    last_mag_ = k;
    mag_started_ = true;
  }
}

std::vector<Epoch> ForwardFilter::run(NominalState x, ErrorCov P, const ProcessNoise& q, const std::vector<bool>& still,
                                      const std::vector<Step>& steps, const std::vector<PositionEvent>& fixes) {
  x_ = x;
  P_ = P;
  const std::size_t n = r_.imu.size();
  const auto epoch_samples = static_cast<std::size_t>(std::max(1.0, std::round(o_.epoch_s / dt_s_)));
  std::vector<Epoch> epochs;
  epochs.reserve(n / epoch_samples + fixes.size() + 2);
  const double gate3 = chi_square_quantile(3, o_.gate_probability);
  const double gnss_decay = gnss_error_decay(q, dt_s_);
  ErrorCov Phi = ErrorCov::Identity(), Q = ErrorCov::Zero();
  std::size_t next_fix = 0, next_step = 0, last_epoch = 0;
  int rejected_fixes = 0;
  const Step* pending_step = nullptr;
  for (std::size_t k = 0; k < n; ++k) {
    if (k > 0) {
      accumulate_transition(x_, r_.imu[k], dt_s_, Phi);
      Phi.middleRows<3>(kGnss) *= gnss_decay;
      x_.gnss_error_n *= gnss_decay;
      add_process_noise(q, dt_s_, Q);
      propagate_nominal(x_, r_.imu[k - 1], r_.imu[k], dt_s_, g_n_);
    }
    while (next_step < steps.size() && steps[next_step].sample <= k) pending_step = &steps[next_step++];
    const bool fix_due = next_fix < fixes.size() && fixes[next_fix].sample <= k;
    if (k == 0 || fix_due || k - last_epoch >= epoch_samples || k + 1 == n) {
      P_ = propagate_covariance(Phi, P_) + Q;
      correction_.setZero();
      for (; next_fix < fixes.size() && fixes[next_fix].sample <= k; ++next_fix) {
        const PositionEvent& e = fixes[next_fix];
        if (o_.dead_reckoning && (e.gated || static_cast<double>(k) * dt_s_ > o_.static_start_s)) continue;
        // a filter that has drifted away rejects every fix after: the run of rejections ends it
        const bool test = e.gated && rejected_fixes < o_.gate_reset_fixes;
        const bool taken = fuse(position_measurement(x_, e.p_n, e.sigma_h_m, e.sigma_v_m, e.gated), test ? gate3 : 0.0);
        if (e.gated) rejected_fixes = taken ? 0 : rejected_fixes + 1;
      }
      fuse_pseudo(k, still[k] || k < static_n_, still[k], pending_step);
      pending_step = nullptr;
      Epoch epoch;
      epoch.sample = k;
      epoch.x = x_;
      epoch.P = P_.cast<float>();
      epoch.Phi = Phi.cast<float>();
      epoch.Q_diag = Q.diagonal();
      epoch.correction = correction_;
      epochs.push_back(std::move(epoch));
      Phi.setIdentity();

      Q.setZero();
      last_epoch = k;
    }
  }
  return epochs;
}

std::vector<PositionEvent> position_events(const std::vector<ReferencePoint>& refs, const std::vector<GnssPosition>& gnss,
                                           const EskfOptions& o, const SampleClock& clock) {
  std::vector<PositionEvent> events;
  const auto sample_at = [&](TimeNs t) {
    const double k = std::round(to_seconds(t) / clock.dt_s() - 0.5);
    return static_cast<std::size_t>(std::clamp(k, 0.0, static_cast<double>(clock.samples() - 1)));
  };
  for (const auto& r : refs) {
    const double sigma = std::max(r.sigma_m, 1e-3);
    events.push_back({sample_at(r.t_ns), r.p_n, sigma, sigma, false});
  }
  for (const auto& g : gnss)
    events.push_back({sample_at(g.t_ns), g.p_n, o.gnss_sigma_h_m * std::max(1.0, g.hdop), o.gnss_sigma_v_m * std::max(1.0, g.hdop), true});
  std::stable_sort(events.begin(), events.end(), [](const auto& a, const auto& b) { return a.sample < b.sample; });
  return events;
}

// A calibration from an earlier recording as the prior, each value's variance grown by what a
// new power-up and a new day change (the forgetting options). The gyro zero is not carried:
// the static start measures it afresh, better than any earlier recording knows it.
void start_from_carried(const CarriedCalibration& c, const EskfOptions& o, const BoardDatasheet& sheet, NominalState& x, ErrorCov& P) {
  if (c.board != sheet.name)
    throw InputError("calibration-in", 0, "board", fmt::format("the calibration was learned on board '{}', this recording is '{}'", c.board, sheet.name));
  const auto take = [&P](const CarriedValue3& v, int at, double forget, Vec3& state) {
    state = v.value;
    for (int i = 0; i < 3; ++i) P(at + i, at + i) = v.sigma[i] * v.sigma[i] + forget * forget;
  };
  take(c.accel_bias_mps2, kBa, o.carry_bias_forgetting * zero_sigma_si(sheet.accel, o.accel_bias_sigma_mps2), x.ba_b);
  take(c.accel_scale_error, kKa, o.carry_scale_forgetting, x.ka_b);
  take(c.gyro_scale_error, kKg, o.carry_scale_forgetting, x.kg_b);
  if (o.mag_model == MagModel::kVector) take(c.mag_hard_iron_uT, kMag, o.carry_hard_iron_forgetting_uT, x.hard_iron_b_uT);
  if (c.step_length_m > 0) {
    x.step_length_m = c.step_length_m;
    P(kStep, kStep) = c.step_length_sigma_m * c.step_length_sigma_m + o.carry_step_forgetting_m * o.carry_step_forgetting_m;
  }
}

CarriedCalibration carried_out(const Epoch& last, const std::string& board, int recordings, bool walked) {
  const ErrorCov P = last.P.cast<double>();
  const auto triple = [&P](const Vec3& v, int at) {
    return CarriedValue3{v, Vec3(std::sqrt(P(at, at)), std::sqrt(P(at + 1, at + 1)), std::sqrt(P(at + 2, at + 2)))};
  };
  CarriedCalibration c;
  c.board = board;
  c.recordings = recordings;
  c.accel_bias_mps2 = triple(last.x.ba_b, kBa);
  c.accel_scale_error = triple(last.x.ka_b, kKa);
  c.gyro_bias_rads = triple(last.x.bg_b, kBg);
  c.gyro_scale_error = triple(last.x.kg_b, kKg);
  c.mag_hard_iron_uT = triple(last.x.hard_iron_b_uT, kMag);
  if (walked) c.step_length_m = last.x.step_length_m, c.step_length_sigma_m = std::sqrt(P(kStep, kStep));
  return c;
}

}  // namespace

void Eskf::start(const BoardDatasheet& sheet, const SessionInfo& session) {
  sheet_ = sheet;
  session_ = session;
}

Estimate Eskf::finish() {
  if (!samples_.any_valid()) throw SolveError("eskf: the board log holds no valid sample");
  const auto& rows = samples_.rows();
  const SampleClock clock(session_.duration_s, rows.size());
  const double dt = clock.dt_s();
  const std::size_t static_n = static_start_samples(rows.size(), session_.duration_s, options_.static_start_s, "eskf");
  const Readings readings = board_readings(sheet_, rows);
  const StaticStart at_rest = static_start(readings, static_n, dt, sheet_);
  const double gravity = session_.has_origin ? normal_gravity_mps2(session_.origin_lat_deg, session_.origin_height_m) : kStandardGravity_mps2;

  NominalState x0;
  x0.q_nb = start_attitude(at_rest, session_);
  x0.v_n = session_.v0_n;
  x0.bg_b = at_rest.omega_b;  // the seed's static gyro calibration
  x0.step_length_m = options_.step_length_m;
  const FieldModel field = field_model(session_, at_rest, x0.q_nb);

  ProcessNoise q;
  q.accel_mps2_per_rthz = options_.noise_inflation * at_rest.accel_density;
  q.gyro_rads_per_rthz = options_.noise_inflation * at_rest.gyro_density;
  q.accel_bias_walk = options_.accel_bias_walk;
  q.gyro_bias_walk = options_.gyro_bias_walk_dps * kRadPerDeg;
  q.scale_walk_per_rts = options_.scale_walk_per_rts;
  q.step_length_walk = options_.step_length_walk;
  q.gnss_error_sigma_h_m = options_.gnss_correlated_sigma_h_m;
  q.gnss_error_sigma_v_m = options_.gnss_correlated_sigma_v_m;
  q.gnss_error_time_s = options_.gnss_correlation_s;

  std::vector<Vec3> f(rows.size()), w(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) f[k] = readings.imu[k].f_b_mps2, w[k] = readings.imu[k].omega_b_rads - at_rest.omega_b;
  std::vector<bool> still = detect_still(f, w, dt, at_rest.f_b.norm(), options_.still);
  const std::vector<Step> steps = session_.carrier.rfind("pedestrian", 0) == 0 ? detect_steps(f, dt, at_rest.f_b.norm(), options_.steps) : std::vector<Step>{};

  ErrorCov P0 = initial_covariance(options_, at_rest, sheet_);
  if (carried_) start_from_carried(*carried_, options_, sheet_, x0, P0);
  ForwardFilter filter(options_, readings, dt, gravity, field, session_.carrier, static_n);
  const std::vector<Epoch> epochs = filter.run(x0, P0, q, still, steps, position_events(references_, gnss_, options_, clock));
  const std::vector<SmoothedEpoch> smoothed = options_.dead_reckoning ? std::vector<SmoothedEpoch>{} : rts_smooth(epochs);
  Estimate estimate = eskf_estimate(epochs, smoothed, clock, sheet_);
  estimate.carried = carried_out(epochs.back(), sheet_.name, carried_ ? carried_->recordings + 1 : 1, session_.carrier.rfind("pedestrian", 0) == 0);
  return estimate;
}

}  // namespace navbench::estimator

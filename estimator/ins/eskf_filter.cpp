#include "estimator/ins/eskf_filter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/frames.h"
#include "estimator/ins/carrier_level_fusion.h"
#include "estimator/ins/climb_fusion.h"
#include "estimator/ins/gnss_velocity_fusion.h"
#include "estimator/ins/mag_field_fusion.h"
#include "estimator/ins/mag_heading_fusion.h"
#include "estimator/ins/nonholonomic_fusion.h"
#include "estimator/ins/position_fusion.h"
#include "estimator/ins/step_fusion.h"
#include "estimator/ins/tilt_fusion.h"
#include "estimator/ins/zero_motion_fusion.h"

namespace navbench::estimator::ins {
namespace {

}  // namespace

bool ForwardFilter::fuse(const Measurement& m, double gate_nis) {
  const UpdateResult u = kalman_update(x_, P_, m, gate_nis);
  corrected(u);
  return u.accepted;
}

void ForwardFilter::corrected(const UpdateResult& u) {
  if (!u.accepted) return;
  correction_ += u.correction;
  motion_.correct(u.correction.segment<3>(kV), u.correction.segment<3>(kTh));
}

void ForwardFilter::fuse_walker(std::size_t k, const Step* step, double cadence_hz) {
  // along the board's x: a walker holding it along the way it walks does not move sideways
  // beyond the gait's sway: instant by instant, or as the mean of now and one step ago, in
  // which the sway cancels (walker_sideways; docs/ins.md, "The walker's sway")
  const std::size_t stride_n = stride_window(cadence_hz, o_.walker_stride_s, dt_s_, motion_.capacity());
  if (carrier_ == Carrier::kPedestrian) {
    if (o_.walker_sideways == SidewaysModel::kStepPair && motion_.size() > stride_n / 2)
      fuse(step_pair_sideways_measurement(motion_, stride_n / 2, x_, dt_s_, g_n_, o_.walker_sideways_sigma_mps), 0.0);
    else
      fuse(nonholonomic_measurement(x_, false, o_.walker_sideways_sigma_mps, 0.0), 0.0);
  }
  fuse_walker_vertical(k, stride_n, cadence_hz);
  fuse_walker_step(k, step);
}

void ForwardFilter::fuse_walker_vertical(std::size_t k, std::size_t stride_n, double cadence_hz) {
  if (!in_.climb.climbs.empty()) {
    // a climbing pass, told where the flights of stairs were (climb_fusion.h)
    if (in_.climb.climbs[k] != Climb::kUnknown && in_.climb.climbs[k] != Climb::kFlightEnd)
      fuse(stride_climb_measurement(motion_, stride_n, in_.climb.climbs[k], in_.climb.rise_m, cadence_hz, o_.walker_vertical_sigma_mps,
                                    o_.stair_climb_sigma_mps),
           0.0);
  } else if (o_.walker_vertical_sigma_mps > 0) {
    if (o_.walker_vertical_over_stride) {
      fuse(stride_vertical_measurement(motion_, stride_n, o_.walker_vertical_sigma_mps), 0.0);
    } else {
      fuse(level_motion_measurement(x_, o_.walker_vertical_sigma_mps), 0.0);
    }
  }
}

void ForwardFilter::fuse_walker_step(std::size_t k, const Step* step) {
  // on a flight of stairs, and at its ends where the stride is not clearly level, a step goes
  // one tread along (climb_fusion.h). It is taken whatever the filter's speed: the test below
  // turned most of them away on the slow flights and left them to drift (docs/ins.md, "Stairs:
  // the tread")
  const double tread_m = o_.stair_step_formula_m - 2.0 * in_.climb.rise_m;
  const bool on_stairs = !in_.climb.climbs.empty() && (on_a_flight(in_.climb.climbs[k]) || in_.climb.climbs[k] == Climb::kFlightEnd);
  if (step && step->cadence_hz > 0 && on_stairs && o_.stair_step_formula_m > 0 && tread_m > 0) {
    fuse(flight_step_speed_measurement(x_, tread_m, step->cadence_hz, o_.step_speed_sigma_mps), chi_square_quantile(1, o_.gate_probability));
    return;
  }
  // the speed says nothing of the direction: only once the filter's own velocity has one
  // (twice its uncertainty) is a step taken, and one that disagrees too much is not
  const double speed = x_.v_n.head<2>().norm(), speed_sigma = std::sqrt(P_.block<2, 2>(kV, kV).trace());
  if (step && step->cadence_hz > 0 && speed > 2.0 * speed_sigma) {
    if (o_.step_speed_over_step) {
      fuse(step_mean_speed_measurement(motion_, window_samples(1.0 / step->cadence_hz), x_.step_length_m, step->cadence_hz,
                                       o_.step_speed_sigma_mps),
           chi_square_quantile(1, o_.gate_probability));
    } else {
      fuse(step_speed_measurement(x_, step->cadence_hz, o_.step_speed_sigma_mps), chi_square_quantile(1, o_.gate_probability));
    }
  }
}

void ForwardFilter::fuse_pseudo(std::size_t k, bool still, bool not_turning, const Step* step, double cadence_hz, const Vec3& epoch_force_b,
                                double epoch_s) {
  const double t_s = static_cast<double>(k) * dt_s_;
  if (o_.dead_reckoning && t_s > o_.static_start_s) return;
  const std::size_t half = static_cast<std::size_t>(std::max(1.0, 0.25 / dt_s_));
  Vec3 w = Vec3::Zero(), f = Vec3::Zero();
  if (still) {
    // window means of the rate and force around k (the detector's own window, causal up to it)
    const std::size_t lo = k > half ? k - half : 0, hi = std::min(r_.imu.size(), k + half + 1);
    for (std::size_t i = lo; i < hi; ++i) w += r_.imu[i].omega_b_rads, f += r_.imu[i].f_b_mps2;
    w /= static_cast<double>(hi - lo), f /= static_cast<double>(hi - lo);
    // a board starting to move smoothly (a car pulling away, a walker's first slow steps)
    // looks still to the detector, but its force is no longer gravity where the filter
    // expects it. A walker's stop is taken untested where it begins: the tilt drifts while
    // walking (the stairs: 2-4 deg), and the test refused exactly the stops that put it right
    // (docs/ins.md, "A walker's stops"); once taken, the tilt is right and the test ends it
    const bool begins = !was_still_ && k >= static_n_;
    if (!(is_pedestrian(carrier_) && begins))
      still = tilt_measurement(x_, f, gravity_, o_.tilt_sigma_mps2).residual.norm() < o_.still_force_tolerance_mps2;
    if (still && carrier_ == Carrier::kWheeled) still = wheeled_stop_holds(k, begins, f);
  }
  was_still_ = still;
  if (still) {
    fuse(zero_velocity_measurement(x_, o_.zero_velocity_sigma_mps), 0.0);
    const double rate_sigma_dps = is_pedestrian(carrier_) ? o_.walker_zero_rate_sigma_dps : o_.zero_rate_sigma_dps;
    if (not_turning) fuse(zero_rate_measurement(x_, w, rate_sigma_dps * kRadPerDeg), 0.0);
    fuse(tilt_measurement(x_, f, gravity_, o_.tilt_sigma_mps2), 0.0);
  } else if (carrier_ == Carrier::kWheeled) {
    // the body pitches on its suspension as it speeds up and brakes (the simulated car by 8 mrad
    // per m/s^2 of its 0-4.7 m/s^2): over the epoch's mean force, along the track
    const double pitch_sigma_rad = o_.wheeled_pitch_sigma_rad + o_.wheeled_pitch_per_accel_rad_per_mps2 * std::abs(along_track_acceleration_mps2(x_, epoch_force_b, g_n_));
    const double vertical_sigma_mps = speed_scaled_sigma_mps(x_, pitch_sigma_rad, o_.wheeled_suspension_sigma_mps);
    fuse(nonholonomic_measurement(x_, true, o_.wheeled_sideways_sigma_mps, vertical_sigma_mps), 0.0);
    if (o_.wheeled_grade_sigma > 0)
      fuse(level_motion_measurement(x_, speed_scaled_sigma_mps(x_, o_.wheeled_grade_sigma, o_.wheeled_suspension_sigma_mps)), 0.0);
  } else if (is_pedestrian(carrier_)) {
    // a walker moves along the board's x and, on level ground, not up, at its steps' speed
    fuse_walker(k, step, cadence_hz);
  }
  if (carrier_ == Carrier::kWheeled) remember_track_motion(k, still, epoch_force_b, epoch_s);
  const bool mag_due = !mag_started_ || static_cast<double>(k - last_mag_) * dt_s_ >= 1.0 / o_.mag_rate_hz;
  // at rest the magnetometer reads the same place's field every time: its error there (the
  // room's field, the soft iron at this heading) does not average out, and fusing it again and
  // again would make the heading overconfident. A walker standing is not at rest for the
  // heading: nothing holds the rate there, and without the magnetometer the heading would
  // drift at the gyro's bias (walk_straight_100m, smoothed heading RMSE: 0.72 -> 0.88 deg)
  const bool same_place = still && not_turning && t_s > o_.static_start_s && !o_.mag_while_still;
  if (o_.use_magnetometer && mag_due && !same_place) {
    const Vec3 b_earth = earth_field_b(x_, r_.b_b[k]);
    if (field_trusted(k, b_earth)) {
      if (o_.mag_model == MagModel::kVector)
        // no innovation gate: field_trusted is the disturbance test, and while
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

bool ForwardFilter::wheeled_stop_holds(std::size_t k, bool begins, const Vec3& f_b) {
  if (k < static_n_ || o_.wheeled_stop_lookback_s <= 0) {
    stop_force_b_ = f_b;
    return true;
  }
  if (begins) {
    const TrackMotionHistory::Entry then = track_.before(k, stop_lookback_n_);
    if (!wheeled_stop_credible(then.speed, track_speed(carrier_forward_n(x_)), track_.integrated_mps() - then.integrated_mps,
                               travel_.direction(), o_.wheeled_stop_slow_mps, o_.wheeled_stop_braking_mps, o_.wheeled_stop_braking_fraction))
      return false;
    stop_force_b_ = f_b;
    return true;
  }
  return (f_b - stop_force_b_).norm() < o_.still_force_tolerance_mps2;
}

TrackSpeed ForwardFilter::track_speed(const Vec3& forward_n) const {
  return {x_.v_n.dot(forward_n), std::sqrt(forward_n.dot(P_.block<3, 3>(kV, kV) * forward_n))};
}

void ForwardFilter::remember_track_motion(std::size_t k, bool still, const Vec3& epoch_force_b, double epoch_s) {
  const Vec3 forward_n = carrier_forward_n(x_);
  const double accel_mps2 = forward_n.dot(x_.q_nb * true_force_b(x_, epoch_force_b) + g_n_);
  track_.push({k, track_speed(forward_n), track_.integrated_mps() + accel_mps2 * epoch_s}, stop_lookback_n_);
  travel_.update(k, still, track_.integrated_mps(), o_.wheeled_stop_braking_mps, stop_lookback_n_);
}

bool ForwardFilter::field_trusted(std::size_t k, const Vec3& b_earth) const {
  if (!in_.mag_disturbed.empty()) return !in_.mag_disturbed[k];
  if (o_.mag_gate == "none") return true;
  const FieldTest test = test_field(x_, b_earth, field_.field_n_uT);
  // while the hard iron is uncertain, so is the earth field's norm and dip the board sees
  const double slack = 2.0 * std::sqrt(P_.block<3, 3>(kMag, kMag).trace()) / field_.field_n_uT.norm();
  return std::abs(test.norm_ratio - 1.0) <= o_.mag_norm_tolerance + slack &&
         std::abs(test.dip_error_deg) <= o_.mag_dip_tolerance_deg + slack * kDegPerRad;
}

FilterCursor ForwardFilter::start(const NominalState& x, const ErrorCov& P) {
  FilterCursor c;
  c.x = x;
  c.P = P;
  return c;
}

void ForwardFilter::resume(const FilterCursor& c) {
  x_ = c.x;
  P_ = c.P;
  last_mag_ = c.last_mag;
  mag_started_ = c.mag_started;
  was_still_ = c.was_still;
  motion_ = c.motion.capacity() == motion_capacity_ ? c.motion : RecentMotion(motion_capacity_);
  track_ = c.track;
  stop_force_b_ = c.stop_force_b;
  travel_ = c.travel;
}

void ForwardFilter::checkpoint(FilterCursor& c) const {
  c.x = x_;
  c.P = P_;
  c.last_mag = last_mag_;
  c.mag_started = mag_started_;
  c.was_still = was_still_;
  c.motion = motion_;
  c.track = track_;
  c.stop_force_b = stop_force_b_;
  c.travel = travel_;
}

Epoch ForwardFilter::next_epoch(FilterCursor& c) {
  const std::size_t n = r_.imu.size();
  ErrorCov Phi = ErrorCov::Identity(), Q = ErrorCov::Zero();
  const Step* pending_step = nullptr;
  Vec3 force_sum_b = Vec3::Zero();  // over the epoch's samples, c.k to k
  for (std::size_t k = c.k; k < n; ++k) {
    force_sum_b += r_.imu[k].f_b_mps2;
    if (k > 0) {
      accumulate_transition(x_, r_.imu[k], dt_s_, Phi);
      Phi.middleRows<3>(kGnss) *= gnss_decay_;
      x_.gnss_error_n *= gnss_decay_;
      add_process_noise(in_.q, dt_s_, Q);
      propagate_nominal(x_, r_.imu[k - 1], r_.imu[k], dt_s_, g_n_);
    }
    if (motion_capacity_ > 1) motion_.push(x_.v_n, x_.q_nb * Vec3::UnitY());  // only where the stride window is used
    while (c.next_step < in_.steps.size() && in_.steps[c.next_step].sample <= k) pending_step = &in_.steps[c.next_step++];
    const bool fix_due = c.next_fix < in_.fixes.size() && in_.fixes[c.next_fix].sample <= k;
    if (!(k == 0 || fix_due || k - c.last_epoch >= epoch_samples_ || k + 1 == n)) continue;
    P_ = propagate_covariance(Phi, P_) + Q;
    correction_.setZero();
    for (; c.next_fix < in_.fixes.size() && in_.fixes[c.next_fix].sample <= k; ++c.next_fix) {
      const PositionEvent& e = in_.fixes[c.next_fix];
      if (o_.dead_reckoning && (e.gated || static_cast<double>(k) * dt_s_ > o_.static_start_s)) continue;
      // a filter that has drifted away rejects every fix after: the run of rejections ends it
      const bool test = e.gated && c.rejected_fixes < o_.gate_reset_fixes;
      const bool taken = fuse(position_measurement(x_, e.p_n, e.sigma_h_m, e.sigma_v_m, e.gated), test ? gate3_ : 0.0);
      if (e.gated) c.rejected_fixes = taken ? 0 : c.rejected_fixes + 1;
      // the velocity is tested on its own (multipath can spoil one and not the other), and
      // taken untested when the position had to be
      if (e.has_velocity) fuse(gnss_velocity_measurement(x_, e.v_en_mps, e.velocity_sigma_mps), test ? gate2_ : 0.0);
    }
    // the static start's last epoch: a wheeled carrier stood level, which ties its mount to
    // the tilt gravity gave (carrier_level_fusion.h); once, its ground's slope being one
    if (carrier_ == Carrier::kWheeled && o_.mount_pitch_sigma_deg > 0 && o_.wheeled_grade_sigma > 0 && k + 1 >= static_n_ &&
        c.last_epoch + 1 < static_n_)
      fuse(carrier_level_measurement(x_, o_.wheeled_grade_sigma), 0.0);
    const double cadence_hz = c.next_step > 0 ? in_.steps[c.next_step - 1].cadence_hz : 0.0;
    fuse_pseudo(k, in_.still[k] || k < static_n_, in_.not_turning[k], pending_step, cadence_hz, force_sum_b / static_cast<double>(k - c.k + 1),
                static_cast<double>(k - c.k + 1) * dt_s_);
    Epoch epoch;
    epoch.sample = k;
    epoch.x = x_;
    epoch.P = PackedCovarianceF(P_);
    epoch.Phi = TransitionF(Phi);
    epoch.Q_diag = Q.diagonal();
    epoch.correction = correction_;
    c.k = k + 1;
    c.last_epoch = k;
    return epoch;
  }
  c.k = n;
  throw std::logic_error("eskf: no epoch after the board log's last sample");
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
  for (const auto& g : gnss) {
    const double dilution = std::max(1.0, g.hdop);
    PositionEvent e{sample_at(g.t_ns), g.p_n, o.gnss_sigma_h_m * dilution, o.gnss_sigma_v_m * dilution, true};
    if (o.use_gnss_velocity && g.has_velocity) {
      e.has_velocity = true;
      e.v_en_mps = velocity_over_ground_en(g.speed_mps, g.course_deg);
      e.velocity_sigma_mps = o.gnss_velocity_sigma_mps * dilution;
    }
    events.push_back(e);
  }
  std::stable_sort(events.begin(), events.end(), [](const auto& a, const auto& b) { return a.sample < b.sample; });
  return events;
}

}  // namespace navbench::estimator::ins

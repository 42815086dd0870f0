#pragma once
// The aided INS's forward pass: the strapdown between epochs, the transition and process
// noise accumulated over them, and at each epoch (every epoch_s, and at every fix) the
// measurements due: positions, rest, the carrier's constraints, steps, the magnetometer.
// It hands every epoch to a sink (the tracks, the smoother: checkpointed_smoother.h) and can
// resume from a cursor saved at any epoch.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "estimator/estimator.h"
#include "estimator/ins/climb_fusion.h"
#include "estimator/ins/eskf_options.h"
#include "estimator/ins/eskf_start.h"
#include "estimator/ins/kalman_update.h"
#include "estimator/ins/motion_detectors.h"
#include "estimator/ins/rts_smoother.h"
#include "estimator/ins/stride_fusion.h"
#include "estimator/ins/wheeled_stop.h"
#include "common/sample_clock.h"

namespace navbench::estimator::ins {

// A position measurement due at a sample.
struct PositionEvent {
  std::size_t sample = 0;
  Vec3 p_n = Vec3::Zero();
  double sigma_h_m = 0, sigma_v_m = 0;
  bool gated = false;  // a GNSS fix (tested), or a reference point (always taken)
  // a fix's velocity over ground, where the receiver gave one and the options take it
  bool has_velocity = false;
  Eigen::Vector2d v_en_mps = Eigen::Vector2d::Zero();
  double velocity_sigma_mps = 0;
};

// Reference points and GNSS fixes as events at their nearest samples, in time order.
std::vector<PositionEvent> position_events(const std::vector<ReferencePoint>& refs, const std::vector<GnssPosition>& gnss,
                                           const EskfOptions& o, const SampleClock& clock);

// What the forward pass reads besides the board: all fixed before it starts.
struct FilterInputs {
  const ProcessNoise& q;
  // per sample: at rest, for the zero velocity and the tilt (the rest detector's verdict, or a
  // walker standing: eskf.cpp)
  const std::vector<bool>& still;
  // per sample: at rest and not turning either, for the zero rate too (the rest detector's own)
  const std::vector<bool>& not_turning;
  const std::vector<Step>& steps;        // in sample order
  const std::vector<PositionEvent>& fixes;  // in sample order
  // per sample, when options.mag_gate names a disturbance test: its verdict that the field is
  // disturbed (empty: the builtin norm-and-dip test, or no gate)
  const std::vector<bool>& mag_disturbed;
  // on a walker's climbing pass: the flights of stairs the pass before found, per sample, and
  // their rise (climb_fusion.h; no samples: the first pass, or no climb model)
  const ClimbProfile& climb;
};

// Everything the forward pass carries from one epoch to the next: a run resumed from a cursor
// makes, bit for bit, the epochs the uninterrupted run made (the smoother's checkpoints).
struct FilterCursor {
  std::size_t k = 0;  // the next sample to take
  NominalState x;
  ErrorCov P = ErrorCov::Zero();
  std::size_t next_fix = 0, next_step = 0, last_epoch = 0, last_mag = 0;
  int rejected_fixes = 0;
  bool mag_started = false;
  bool was_still = false;  // the last epoch took a stop
  RecentMotion motion;  // the last stride's velocities (stride_fusion.h)
  TrackMotionHistory track;  // a wheeled carrier's motion along the track, for its stops (wheeled_stop.h)
  Vec3 stop_force_b = Vec3::Zero();  // the force its stop began with (m/s^2)
  TravelDirection travel;            // and which way it goes
};

class ForwardFilter {
 public:
  ForwardFilter(const EskfOptions& o, const Readings& r, double dt_s, double gravity_mps2, const FieldModel& field,
                Carrier carrier, std::size_t static_n, const FilterInputs& in)
      : o_(o), r_(r), dt_s_(dt_s), g_n_(0, 0, -gravity_mps2), gravity_(gravity_mps2), field_(field), carrier_(carrier),
        static_n_(static_n), in_(in), epoch_samples_(static_cast<std::size_t>(std::max(1.0, std::round(o.epoch_s / dt_s)))),
        gate2_(chi_square_quantile(2, o.gate_probability)), gate3_(chi_square_quantile(3, o.gate_probability)), gnss_decay_(gnss_error_decay(in.q, dt_s)),
        motion_capacity_(stride_window_capacity(o, carrier, dt_s)),
        stop_lookback_n_(static_cast<std::size_t>(std::round(o.wheeled_stop_lookback_s / dt_s))) {}

  static FilterCursor start(const NominalState& x, const ErrorCov& P);
  // the samples the stride window holds (one where the carrier does not use it)
  std::size_t stride_capacity() const { return motion_capacity_; }
  bool done(const FilterCursor& c) const { return c.k >= r_.imu.size(); }
  // At most this many epochs in the whole recording: one every epoch_s, one at every fix, the last.
  std::size_t max_epochs() const { return r_.imu.size() / epoch_samples_ + in_.fixes.size() + 2; }
  // Runs on from the cursor until `count` epochs are made (or the board log ends), handing
  // each to sink; returns the cursor after the last.
  template <class Sink>
  FilterCursor run(FilterCursor c, std::size_t count, Sink&& sink) {
    resume(c);
    for (std::size_t made = 0; made < count && !done(c); ++made) sink(next_epoch(c));
    checkpoint(c);
    return c;
  }

 private:
  // The state from the cursor, and into it: the state itself stays in the filter while it runs.
  void resume(const FilterCursor& c);
  void checkpoint(FilterCursor& c) const;
  // From the cursor's sample to the next epoch, which it returns; the cursor's bookkeeping moves past it.
  Epoch next_epoch(FilterCursor& c);
  // still: at rest (the detectors' verdict, or the user's static start); not_turning: the rest
  // detector's own, which the zero rate needs (a walker standing still turns the board in the
  // hand); cadence_hz: the last step's (0 before the first); epoch_force_b: the board's mean
  // force over the epoch (m/s^2), whose acceleration along the track pitches a wheeled body
  // and, over the epoch's epoch_s (s), shows a wheeled carrier braking into its stops
  void fuse_pseudo(std::size_t k, bool still, bool not_turning, const Step* step, double cadence_hz, const Vec3& epoch_force_b, double epoch_s);
  void fuse_walker(std::size_t k, const Step* step, double cadence_hz);
  // the walker's vertical speed over the stride: level, or on a climbing pass the flights'
  void fuse_walker_vertical(std::size_t k, std::size_t stride_n, double cadence_hz);
  // the step's speed: step length (or on a flight the tread) times the cadence
  void fuse_walker_step(std::size_t k, const Step* step);
  bool fuse(const Measurement& m, double gate_nis);
  // A wheeled carrier's stop where the detector reports one (f_b: the window's mean force,
  // m/s^2): where it begins, the carrier must have braked into it (wheeled_stop.h); while it
  // lasts, the board's force must stay the one it began with. A cart pulling away smoothly
  // keeps the detector quiet, and the tilt update would turn the attitude to follow its
  // growing force, so the tilt's own test never ends the stop. At the static start, and with
  // wheeled_stop_lookback_s 0, every stop holds.
  bool wheeled_stop_holds(std::size_t k, bool begins, const Vec3& f_b);
  // the filter's speed along the carrier's forward axis forward_n (ENU, unit) and its 1-sigma
  TrackSpeed track_speed(const Vec3& forward_n) const;
  // each epoch of a wheeled carrier: its speed, the force's acceleration along the track over
  // the epoch's epoch_s (s), and which way it travels, for its stops (wheeled_stop.h)
  void remember_track_motion(std::size_t k, bool still, const Vec3& epoch_force_b, double epoch_s);
  // whether the magnetometer's sample k (its earth field b_earth, hard iron removed) may be fused
  bool field_trusted(std::size_t k, const Vec3& b_earth) const;
  void corrected(const UpdateResult& u);
  template <class Model>
  bool fuse_iterated(const Model& model, double gate_nis) {
    // relinearising pays only while the heading is still uncertain (a hard iron being learned)
    const bool uncertain = P_(kTh + 2, kTh + 2) > std::pow(5.0 * 3.14159265358979323846 / 180.0, 2);
    const UpdateResult u = iterated_kalman_update(x_, P_, model, gate_nis, uncertain ? o_.mag_iterations : 1);
    corrected(u);
    return u.accepted;
  }

  const EskfOptions& o_;
  const Readings& r_;
  double dt_s_;
  Vec3 g_n_;
  double gravity_;
  FieldModel field_;
  Carrier carrier_;
  std::size_t static_n_;  // the user's static start (samples): the carrier stands, the hand may tilt
  const FilterInputs& in_;
  std::size_t epoch_samples_;  // an epoch at least every this many samples
  double gate2_, gate3_;       // the fixes' innovation gates: velocity, position
  double gnss_decay_;          // the GNSS error's decay over a sample
  NominalState x_;
  ErrorCov P_;
  ErrorVec correction_ = ErrorVec::Zero();
  std::size_t last_mag_ = 0;
  bool mag_started_ = false;
  bool was_still_ = false;
  // the slowest stride the window holds (s): two steps at 0.8 steps per second
  static constexpr double kLongestStride_s = 2.5;
  // samples the stride window holds: none kept (one slot) for a carrier that does not use it
  static std::size_t stride_window_capacity(const EskfOptions& o, Carrier carrier, double dt_s) {
    const bool used = is_pedestrian(carrier) && ((o.walker_vertical_over_stride && o.walker_vertical_sigma_mps > 0) || o.walker_sideways != SidewaysModel::kInstant || o.step_speed_over_step);
    return used ? static_cast<std::size_t>(std::ceil(kLongestStride_s / dt_s)) + 1 : 1;
  }
  // the held samples that span `duration_s` (at least one, at most the window's)
  std::size_t window_samples(double duration_s) const {
    return samples_spanning(duration_s, dt_s_, motion_.capacity());
  }
  std::size_t motion_capacity_;
  RecentMotion motion_;
  std::size_t stop_lookback_n_;  // wheeled_stop_lookback_s in samples
  TrackMotionHistory track_;
  Vec3 stop_force_b_ = Vec3::Zero();
  TravelDirection travel_;
};

}  // namespace navbench::estimator::ins

#include "estimator/ins/eskf.h"

#include <cmath>

#include <fmt/format.h>

#include "common/error.h"
#include "common/frames.h"
#include "common/normal_gravity.h"
#include "common/sample_clock.h"
#include "estimator/board_readings.h"
#include "estimator/disturbance/disturbance_detector.h"
#include "estimator/disturbance/disturbance_monitor.h"
#include "estimator/ins/carrier_level_fusion.h"
#include "estimator/ins/checkpointed_smoother.h"
#include "estimator/ins/climb_fusion.h"
#include "estimator/ins/eskf_filter.h"
#include "estimator/ins/eskf_output.h"
#include "estimator/ins/eskf_start.h"
#include "estimator/ins/motion_detectors.h"
#include "estimator/ins/rts_smoother.h"

namespace navbench::estimator {
namespace {

using namespace ins;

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
  if (o.mag_model == MagModel::kVector) {
    take(c.mag_hard_iron_uT, kMag, o.carry_hard_iron_forgetting_uT, x.hard_iron_b_uT);
    if (c.mag_scale_error.sigma.minCoeff() > 0) take(c.mag_scale_error, kMagScale, o.carry_scale_forgetting, x.mag_scale_b);
  }
  if (c.step_length_m > 0) {
    x.step_length_m = c.step_length_m;
    P(kStep, kStep) = c.step_length_sigma_m * c.step_length_sigma_m + o.carry_step_forgetting_m * o.carry_step_forgetting_m;
  }
}

CarriedCalibration carried_out(const Epoch& last, const std::string& board, int recordings, bool walked) {
  const ErrorCov P = last.P.unpacked();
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
  c.mag_scale_error = triple(last.x.mag_scale_b, kMagScale);
  if (walked) c.step_length_m = last.x.step_length_m, c.step_length_sigma_m = std::sqrt(P(kStep, kStep));
  return c;
}

// The named disturbance test over the whole board log (rate with the static start's zero
// removed, force, field), as its detector runs it: per sample, whether it says the field is
// disturbed. Computed before the filter from the log alone, so a resumed segment sees the same.
std::vector<bool> mag_gate_verdicts(const EskfOptions& o, const std::vector<Vec3>& f, const std::vector<Vec3>& w, const std::vector<Vec3>& b,
                                    double dt_s, const SessionInfo& session, const BoardDatasheet& sheet) {
  DisturbanceMonitor monitor(o.mag_gate, o.mag_gate_tests, place_field(session), sheet.mag.zero_sigma_si());
  std::vector<bool> out(b.size());
  for (std::size_t k = 0; k < b.size(); ++k) out[k] = monitor.update(w[k], f[k], b[k], dt_s).score > 1.0;
  return out;
}

ClimbModel climb_model(const EskfOptions& o) {
  ClimbModel m;
  m.rise_m = o.stair_rise_m;
  m.tolerance = o.stair_tolerance;
  m.min_flight_s = o.stair_min_flight_s;
  m.default_stride_s = o.walker_stride_s;
  return m;
}

}  // namespace

std::string mag_gate_error(const std::string& gate) {
  if (gate == "builtin" || gate == "none" || is_disturbance_test(gate)) return {};
  std::string known = "builtin, none";
  for (const auto& name : disturbance_test_names()) known += ", " + name;
  return fmt::format("unknown gate '{}' (known: {})", gate, known);
}

Eskf::Eskf(const EskfOptions& options) : options_(options) {
  if (const std::string why = mag_gate_error(options_.mag_gate); !why.empty()) throw InputError("eskf", 0, "mag_gate", why);
}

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
  StaticStart at_rest = static_start(readings, static_n, dt, sheet_);
  // a hard iron (and sensitivity) carried from an earlier recording is known: the start
  // heading reads the field without it
  const bool carried_hard_iron = carried_ && options_.mag_model == MagModel::kVector;
  if (carried_hard_iron) {
    NominalState carried_mag;
    carried_mag.hard_iron_b_uT = carried_->mag_hard_iron_uT.value;
    carried_mag.mag_scale_b = carried_->mag_scale_error.value;  // zero where the file had none
    at_rest.b_b = earth_field_b(carried_mag, at_rest.b_b);
  }
  const double gravity = session_.has_origin ? normal_gravity_mps2(session_.origin_lat_deg, session_.origin_height_m) : kStandardGravity_mps2;

  NominalState x0;
  x0.q_nb = start_attitude(at_rest, session_);
  x0.v_n = session_.v0_n;
  x0.bg_b = at_rest.omega_b;  // the seed's static gyro calibration
  x0.step_length_m = options_.step_length_m;
  // a wheeled carrier stands level at the start: its x axis is the board's turned level
  if (session_.carrier == Carrier::kWheeled && options_.mount_pitch_sigma_deg > 0) x0.mount_pitch_rad = level_mount_pitch_rad(x0.q_nb);
  const FieldModel field = field_model(session_, at_rest, x0.q_nb);

  ProcessNoise q;
  q.accel_mps2_per_rthz = options_.noise_inflation * at_rest.accel_density;
  q.gyro_rads_per_rthz = options_.noise_inflation * at_rest.gyro_density;
  q.accel_bias_walk = options_.accel_bias_walk;
  q.gyro_bias_walk = options_.gyro_bias_walk_dps * kRadPerDeg;
  q.scale_walk_per_rts = options_.scale_walk_per_rts;
  q.step_length_walk = options_.step_length_walk;
  q.mag_scale_walk_per_rts = options_.mag_model == MagModel::kVector ? options_.mag_scale_walk_per_rts : 0.0;
  q.gnss_error_sigma_h_m = options_.gnss_correlated_sigma_h_m;
  q.gnss_error_sigma_v_m = options_.gnss_correlated_sigma_v_m;
  q.gnss_error_time_s = options_.gnss_correlation_s;

  std::vector<Vec3> f(rows.size()), w(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) f[k] = readings.imu[k].f_b_mps2, w[k] = readings.imu[k].omega_b_rads - at_rest.omega_b;
  // only wheels roll quietly: a walker's steps shake the board far above any rest, while the
  // hand at a stop can tremble more than it did during the static start
  StillDetectorOptions still_options = options_.still;
  if (session_.carrier != Carrier::kWheeled) still_options.spread_over_rest = 0.0;
  const RestWindows rest = rest_windows(f, w, dt, at_rest.f_b.norm(), at_rest.f_spread_mps2, still_options);
  // a cart rolling quietly reads like rest for a moment (trolley_rectangle seed 9: runs of
  // 0.1-0.4 s at 0.74 m/s, each a zero velocity that stopped the filter); a carrier that
  // really stops stands for seconds, and to stop it must brake, which no such run shows
  const std::size_t min_stop_n = session_.carrier == Carrier::kWheeled ? static_cast<std::size_t>(std::round(options_.wheeled_min_stop_s / dt)) : 1;
  const std::vector<bool> not_turning = held_at_least(rest.still_below(still_options.rate_dps), min_stop_n);
  // a walker standing: the same test with the rate the hand turns the board at
  const bool standing = is_pedestrian(session_.carrier) && options_.walker_standing_rate_dps > 0;
  const std::vector<bool> still = standing ? rest.still_below(std::max(still_options.rate_dps, options_.walker_standing_rate_dps)) : not_turning;
  const std::vector<Step> steps = is_pedestrian(session_.carrier) ? detect_steps(f, dt, at_rest.f_b.norm(), options_.steps) : std::vector<Step>{};

  ErrorCov P0 = initial_covariance(options_, at_rest, sheet_);
  if (carried_) start_from_carried(*carried_, options_, sheet_, x0, P0);
  if (carried_hard_iron) correlate_start_heading(P0, at_rest, options_.initial_heading_sigma_deg * kRadPerDeg);
  const std::vector<PositionEvent> fixes = position_events(references_, gnss_, options_, clock);
  if (verdicts_override_ && verdicts_override_->size() != rows.size())
    throw SolveError(fmt::format("eskf: {} magnetometer verdicts for {} board samples", verdicts_override_->size(), rows.size()));
  const std::vector<bool> mag_disturbed = verdicts_override_                         ? *verdicts_override_
                                          : is_disturbance_test(options_.mag_gate) ? mag_gate_verdicts(options_, f, w, readings.b_b, dt, session_, sheet_)
                                                                                   : std::vector<bool>{};
  const ClimbProfile no_climbs;
  const FilterInputs inputs{q, still, not_turning, steps, fixes, mag_disturbed, no_climbs};
  ForwardFilter filter(options_, readings, dt, gravity, field, session_.carrier, static_n, inputs);
  const auto filter_run = [&](ForwardFilter& pass) {
    return filter_and_smooth(pass, ForwardFilter::start(x0, P0), !options_.dead_reckoning, segment_epochs_within(options_.smoother_memory_mb),
                             clock, frame_covariance_rad2(sheet_));
  };
  FilteredRun run = filter_run(filter);
  Estimate estimate;
  estimate.causal = std::move(run.causal);
  // A walker's flights of stairs, found in a pass's smoothed height: the next pass climbs them
  // at the rise they were climbed at, and each pass reads both better (climb_fusion.h). These
  // passes knew the future, so the causal track stays the first pass's.
  const bool climbs_stairs = is_pedestrian(session_.carrier) && options_.stair_rise_m > 0 && options_.walker_vertical_over_stride &&
                             options_.walker_vertical_sigma_mps > 0;
  if (climbs_stairs && run.smoothed) {
    ClimbModel model = climb_model(options_);
    for (int pass = 0; pass < options_.stair_passes; ++pass) {
      const ClimbProfile climb = classify_climbs(*run.smoothed, clock, steps, filter.stride_capacity(), model);
      if (!climb.any_flight()) break;
      model.rise_m = climb.rise_m;
      const FilterInputs told{q, still, not_turning, steps, fixes, mag_disturbed, climb};
      ForwardFilter climbing(options_, readings, dt, gravity, field, session_.carrier, static_n, told);
      FilteredRun climbed = filter_run(climbing);
      run.smoothed = std::move(climbed.smoothed);
      run.last = climbed.last;
    }
  }
  estimate.smoothed = std::move(run.smoothed);
  estimate = with_calibration(std::move(estimate), run.last, sheet_);
  estimate.carried = carried_out(run.last, sheet_.name, carried_ ? carried_->recordings + 1 : 1, is_pedestrian(session_.carrier));
  return estimate;
}

}  // namespace navbench::estimator

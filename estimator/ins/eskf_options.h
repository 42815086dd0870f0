#pragma once
// Options of the aided INS "eskf" (eskf.h), every one with its unit. The sensor noise is not
// an option: the filter measures it on the recording's static start (the only honest source
// a user has besides a datasheet that does not give it), and inflates it by noise_inflation.
#include <array>
#include <utility>

#include <string>

#include "estimator/disturbance/disturbance_tests.h"
#include "estimator/ins/motion_detectors.h"

namespace navbench::estimator::ins {

// How the magnetometer enters: the field vector with the board's hard iron as states
// (mag_field_fusion.h), or its heading alone (mag_heading_fusion.h).
enum class MagModel { kVector, kHeading };
constexpr std::array<std::pair<const char*, MagModel>, 2> enum_names(MagModel) {
  return {{{"vector", MagModel::kVector}, {"heading", MagModel::kHeading}}};
}

// How a walker's "no sideways speed" enters: at every epoch as it is (nonholonomic_fusion.h),
// or as the mean of now and one step ago (stride_fusion.h), which cancels the sway (once a
// stride) and keeps what the gait's surge (once a step) says of the heading.
enum class SidewaysModel { kInstant, kStepPair };
constexpr std::array<std::pair<const char*, SidewaysModel>, 2> enum_names(SidewaysModel) {
  return {{{"instant", SidewaysModel::kInstant}, {"step-pair", SidewaysModel::kStepPair}}};
}

struct EskfOptions {
  double static_start_s = 1.0;           // the recording starts at rest this long (s)
  double epoch_s = 0.1;                  // covariance epoch: propagation and pseudo-measurements (s)
  double smoother_memory_mb = 256.0;     // the smoother's epochs held at once (MB); a longer recording re-runs the filter per segment
  double noise_inflation = 2.0;          // the static start's white noise times this (1)
  double accel_bias_walk = 2e-4;         // accelerometer bias random walk (m/s^3/sqrt(Hz))
  // gyro bias random walk (deg/s/sqrt(s)): the seed board class's own (3e-3) and its
  // uncorrected temperature drift, plus its in-run instability, a flicker floor of 0.05 deg/s
  // (180 deg/h, vibrating ceramic gyros) that a walk of 3e-3 (0.03 deg/s in 100 s) does not
  // follow: measured against the truth on four simulated seed boards walking, the zeros
  // wander by about 0.1 deg/s within 80 s. A random walk reaches that in 100 s at 1e-2.
  double gyro_bias_walk_dps = 1e-2;
  double scale_walk_per_rts = 1e-5;      // scale-error random walk (1/sqrt(s))
  double step_length_walk = 1e-3;        // step-length random walk (m/sqrt(s))
  // prior 1-sigma at the start
  double initial_velocity_sigma_mps = 0.05;  // about the stated v0 (m/s)
  double initial_position_sigma_m = 100.0;   // before the first known position (m)
  double initial_heading_sigma_deg = 5.0;    // from the static start's magnetometer (deg)
  double initial_tilt_sigma_deg = 2.0;       // from its accelerometer (deg)
  // the datasheet zeros are rough (the seed's board: 8-13 counts, 0.6-0.9 m/s^2, off on seed 1)
  double accel_bias_sigma_mps2 = 1.0;        // accelerometer zero against the datasheet, where it states no zero_sigma_counts (m/s^2)
  double gyro_bias_sigma_dps = 0.3;          // gyro zero after the static start's mean (deg/s)
  double accel_scale_sigma = 0.03;           // sensitivity against the datasheet (1)
  double gyro_scale_sigma = 0.03;            // (1)
  double step_length_m = 0.7;                // prior step length (m)
  double step_length_sigma_m = 0.2;          // (m)
  // measurements
  bool use_gnss = true;                  // fuse GNSS fixes when the recording has them
  // a receiver's error is mostly slow (multipath, atmosphere: a minute or more), some white
  double gnss_sigma_h_m = 0.7;           // GNSS white horizontal error per coordinate, 1 sigma (m)
  double gnss_sigma_v_m = 1.5;           // vertical (m)
  double gnss_correlated_sigma_h_m = 2.0;  // its correlated error, steady 1 sigma per coordinate (m)
  double gnss_correlated_sigma_v_m = 4.0;  // vertical (m)
  double gnss_correlation_s = 100.0;     // the correlated error's correlation time (s)
  bool use_gnss_velocity = true;         // fuse the fixes' speed and course over ground (RMC) where the receiver gives them
  double gnss_velocity_sigma_mps = 0.15; // their error per horizontal component, 1 sigma (m/s): Doppler, white
  double gate_probability = 0.9999;      // innovation gate of fixes and magnetometer (chi-square, 1)
  int gate_reset_fixes = 5;              // after this many fixes rejected in a row, take the next one untested (1)
  bool use_magnetometer = true;          // fuse the magnetometer's heading
  double mag_rate_hz = 2.0;              // how often (Hz)
  bool mag_while_still = false;          // fuse it at rest too (after the static start), where every reading repeats the same place's error
  MagModel mag_model = MagModel::kVector;  // the field and the hard iron, or the heading only
  double mag_heading_sigma_deg = 3.0;    // the heading's 1-sigma (deg): calibration and soft iron, not noise
  double mag_field_sigma_uT = 1.5;       // the vector's 1-sigma per axis (uT): soft iron and scale, not noise
  double mag_scale_sigma = 0.05;         // prior 1-sigma of the magnetometer's sensitivity error per axis, where the datasheet states no scale_sigma (1)
  double mag_scale_walk_per_rts = 1e-3;  // its random walk (1/sqrt(s)): the AMR's -2700 ppm/degC as the board warms or cools
  double mag_hard_iron_sigma_uT = 5.0;   // prior 1-sigma of the hard iron, where the datasheet states no zero_sigma_counts (uT)
  int mag_iterations = 3;                // Gauss-Newton steps of the magnetometer's update (1): 1 = the plain EKF
  double mag_norm_tolerance = 0.08;      // |b| within this fraction of the model's |B| (1)
  double mag_dip_tolerance_deg = 4.0;    // dip within this of the model's (deg)
  // What keeps a disturbed field out of the magnetometer update: "builtin" (the norm and dip
  // against the model above, widened while the hard iron is uncertain), "none", or one of the
  // disturbance tests (estimator/disturbance/, the detectors' own: field-norm, dip-angle,
  // quasi-static, gyro-consistency, combined), run over the whole board log before the
  // filter, its score above 1 keeping the sample out in place of the builtin test.
  std::string mag_gate = "builtin";
  DisturbanceTestOptions mag_gate_tests;  // the test's parameters when mag_gate names one
  double zero_velocity_sigma_mps = 0.01; // at rest (m/s)
  double zero_rate_sigma_dps = 0.05;     // at rest, the window mean's (deg/s)
  // A hand-held board at rest is turned by the hand at up to the rest detector's rate limit
  // (still.rate_dps, 1 deg/s; the seed's walk's static start: 0.5-1 deg/s), so for a walker the
  // zero rate is that uncertain. At 0.05 deg/s it had taken the hand's turning for gyro bias,
  // and the heading drifted by as much (docs/ins.md, "The hand at rest").
  double walker_zero_rate_sigma_dps = 1.0;  // (deg/s)
  double tilt_sigma_mps2 = 0.05;         // gravity at rest (m/s^2)
  double still_force_tolerance_mps2 = 0.2;  // at rest the force is gravity where the filter expects it, within this (m/s^2; a walker's stop is taken untested at its first epoch, docs/ins.md)
  // A walker who stops holds the board in a hand that turns it at 0.4-1.6 deg/s, above the rest
  // detector's rate limit (the static start: 0.1-0.2 deg/s), so no stop after the start was
  // seen. Standing is the rest detector's test with this rate limit: it gives the zero
  // velocity and the tilt, not the zero rate. 0 turns it off.
  double walker_standing_rate_dps = 6.0;  // (deg/s)
  double wheeled_sideways_sigma_mps = 0.3;  // sideways speed of a wheeled board (m/s): off the axle it swings through turns
  // a wheeled carrier moves along its own z only as the body pitches on its suspension (the
  // speed times the pitch: the simulated trolley's body 0.55 mrad RMS against its path, the
  // car's 4 deg per g of braking) and as the suspension travels; with the ground's slope this
  // holds the tilt while it rolls, which nothing else does: a tilt error leaks gravity into the
  // speed (1 deg: 0.17 m/s^2). The defaults are a trolley's or a car's on level floors and
  // flat roads (docs/ins.md, "The board's mount")
  double wheeled_pitch_sigma_rad = 0.003;       // the body's pitch against its path (rad)
  double wheeled_pitch_per_accel_rad_per_mps2 = 0.008;  // and more as it speeds up or brakes: its pitch per m/s^2 along the track (rad s^2/m)
  double wheeled_suspension_sigma_mps = 0.005;  // the suspension's vertical speed (m/s)
  // A wheeled carrier's stop is taken once the rest detector has held it this long: rolling
  // quietly, a cart reads like rest for 0.1-0.4 s at a time (docs/ins.md, "The board's mount")
  double wheeled_min_stop_s = 0.6;  // (s)
  // and only if the force along the track braked it (against its direction of travel, by
  // braking_mps and braking_fraction of its speed before) over the lookback, or the filter
  // knows it is slow: to stop, a carrier brakes, and on a smooth ride rolling reads like rest
  // (wheeled_stop.h). 0 s takes every stop the detector holds.
  double wheeled_stop_lookback_s = 2.5;  // (s)
  double wheeled_stop_braking_mps = 0.2; // (m/s)
  double wheeled_stop_braking_fraction = 0.5;  // and at least this fraction of the speed before (1)
  double wheeled_stop_slow_mps = 0.3;    // (m/s)
  // The board's pitch on a wheeled carrier is a state (nav_state.h): the triad's misalignment
  // alone turns the carrier's path 0.6 deg out of the board's x-y plane, and the constraint
  // above, fused at every epoch, pulled the tilt to the board's axes, putting gravity into the
  // speed (docs/ins.md, "The board's mount"). The carrier is taken as standing level at the
  // static start (within wheeled_grade_sigma), which ties the mount to the start's tilt.
  // 0 fixes the mount to the board's axes.
  double mount_pitch_sigma_deg = 5.0;  // prior 1-sigma of the mount's pitch (deg)
  // the ground under a wheeled carrier is level within this slope (an indoor floor; a road
  // through a flat town): its vertical speed in ENU is this times its horizontal speed, 1-sigma.
  // Hilly roads want more (a 6 % climb is 0.06); 0 turns it off.
  double wheeled_grade_sigma = 0.003;  // (1)
  double walker_sideways_sigma_mps = 0.25;  // sideways speed of a walker (m/s)
  // The instant one reads the walker's sway (0.13 m/s once a stride) as heading, and the
  // heading, turned back and forth a little behind the sway, turns the sway's acceleration
  // into a drag along the walk that the step length learns: 1.0-1.4 % too slow. The step
  // pair has none of it (docs/ins.md, "The walker's sway"); the default since 2026-12-21.
  SidewaysModel walker_sideways = SidewaysModel::kStepPair;
  double step_speed_sigma_mps = 0.15;    // step length times cadence against speed (m/s)
  // the step speed as its mean over the last step (step_fusion.h), whose step length is the
  // walker's own (0.636 m against the truth's 0.646, at the epoch after the step 0.70 m: the
  // gait's surge); false: at the epoch after the step, which the suite's walks score better
  bool step_speed_over_step = false;
  // a walker on level ground has no mean vertical speed; this board's accelerometer cannot
  // hold the height by itself for a minute (0.01 m/s^2 of z bias: 18 m). 0 turns it off.
  double walker_vertical_sigma_mps = 0.3;  // (m/s)
  // the vertical speed as its mean over the last stride, two steps at the step detector's
  // cadence (stride_fusion.h); false: instant by instant, as before 2026-12-21, when the
  // gait's bob taught the filter a z scale 35 % off
  bool walker_vertical_over_stride = true;
  double walker_stride_s = 1.1;  // the stride's duration until the first step gives a cadence (s)
  // On stairs a walker climbs one rise per step. Where a pass's smoothed height shows a
  // flight, the next pass holds the stride's vertical speed to the rise times the cadence
  // (climb_fusion.h; the smoothed track only: the causal one stays the first pass's). This
  // rise only sorts the strides into level and flights, within stair_tolerance; the rise
  // held to is the one the flights were climbed at. Building codes put it at 0.15-0.19 m;
  // the thesis's building's stairs are not stated. 0 turns the climb model off.
  double stair_rise_m = 0.17;            // (m)
  // each climbing pass re-reads the flights and their rise from the pass before: from the
  // first pass the rise comes out 4-8 % short (its flights were held level), from the next
  // 2-5 % (docs/ins.md, "Stairs: the climb model")
  int stair_passes = 2;
  double stair_climb_sigma_mps = 0.05;   // the stride's mean vertical speed on a flight about the rise times the cadence (m/s)
  double stair_tolerance = 0.25;         // within this fraction of a rise per step a stride is level or on a flight (1)
  double stair_min_flight_s = 2.0;       // a climb shorter than this is not a flight (s)
  // on a flight a step goes one tread along: Blondel's step formula, twice the rise plus the
  // tread (building codes: 0.59-0.65 m; DIN 18065's nominal 0.63), gives it from the rise.
  // 0: the walker's level step length on flights too. The default since a walker's stops
  // are taken (2026-12-22): the stairs' smoothed max error 2.27 -> 1.07 m (seed's board) and
  // 1.46 -> 1.34 m (modern); before, one modern seed had gone 15 -> 48 m (docs/ins.md,
  // "Stairs: the tread").
  double stair_step_formula_m = 0.63;    // (m)
  // what a calibration carried from an earlier recording (--calibration-in) loses on the way,
  // added to its variance: a new power-up moves the zeros by the datasheet's spread (times
  // this), while scales, the board's own hard iron and the user's step length barely change
  double carry_bias_forgetting = 1.0;        // times the datasheet's zero 1-sigma (1)
  double carry_scale_forgetting = 0.002;     // (1)
  double carry_hard_iron_forgetting_uT = 0.5;  // (uT)
  double carry_step_forgetting_m = 0.03;     // (m)
  bool dead_reckoning = false;           // no aiding after the static start and the first known position
  StillDetectorOptions still;
  StepDetectorOptions steps;

  template <class V> void visit(V& v) {
    v("static_start_s", static_start_s, "the recording starts at rest this long (s)", 0.05, 600.0);
    v("epoch_s", epoch_s, "covariance epoch: propagation and pseudo-measurements (s)", 0.005, 10.0);
    v("smoother_memory_mb", smoother_memory_mb, "the smoother's epochs held at once (MB): a recording longer than that re-runs the filter segment by segment (about twice the time)", 0.001, 1e6);
    v("noise_inflation", noise_inflation, "the static start's white noise times this (1)", 0.1, 100.0);
    v("accel_bias_walk", accel_bias_walk, "accelerometer bias random walk (m/s^3/sqrt(Hz))", 0.0, 10.0);
    v("gyro_bias_walk_dps", gyro_bias_walk_dps, "gyro bias random walk (deg/s/sqrt(s))", 0.0, 10.0);
    v("scale_walk_per_rts", scale_walk_per_rts, "scale-error random walk (1/sqrt(s))", 0.0, 1.0);
    v("step_length_walk", step_length_walk, "step-length random walk (m/sqrt(s))", 0.0, 1.0);
    v("initial_velocity_sigma_mps", initial_velocity_sigma_mps, "prior 1-sigma of the start velocity (m/s)", 1e-6, 100.0);
    v("initial_position_sigma_m", initial_position_sigma_m, "prior 1-sigma of the position before a known one (m)", 1e-3, 1e6);
    v("initial_heading_sigma_deg", initial_heading_sigma_deg, "prior 1-sigma of the start heading (deg)", 1e-3, 180.0);
    v("initial_tilt_sigma_deg", initial_tilt_sigma_deg, "prior 1-sigma of the start roll and pitch (deg)", 1e-3, 90.0);
    v("accel_bias_sigma_mps2", accel_bias_sigma_mps2, "prior 1-sigma of the accelerometer zero (m/s^2)", 1e-6, 10.0);
    v("gyro_bias_sigma_dps", gyro_bias_sigma_dps, "prior 1-sigma of the gyro zero after the static start (deg/s)", 1e-6, 100.0);
    v("accel_scale_sigma", accel_scale_sigma, "prior 1-sigma of the accelerometer sensitivity error (1)", 1e-6, 1.0);
    v("gyro_scale_sigma", gyro_scale_sigma, "prior 1-sigma of the gyro sensitivity error (1)", 1e-6, 1.0);
    v("step_length_m", step_length_m, "prior step length (m)", 0.1, 3.0);
    v("step_length_sigma_m", step_length_sigma_m, "prior 1-sigma of the step length (m)", 1e-4, 3.0);
    v("use_gnss", use_gnss, "fuse GNSS fixes when the recording has them");
    v("gnss_sigma_h_m", gnss_sigma_h_m, "GNSS white horizontal error per coordinate, 1 sigma (m)", 0.01, 1000.0);
    v("gnss_sigma_v_m", gnss_sigma_v_m, "GNSS white vertical error, 1 sigma (m)", 0.01, 1000.0);
    v("gnss_correlated_sigma_h_m", gnss_correlated_sigma_h_m, "GNSS correlated horizontal error, steady 1 sigma per coordinate (m)", 0.0, 1000.0);
    v("gnss_correlated_sigma_v_m", gnss_correlated_sigma_v_m, "GNSS correlated vertical error, steady 1 sigma (m)", 0.0, 1000.0);
    v("gnss_correlation_s", gnss_correlation_s, "correlation time of the GNSS correlated error (s)", 1.0, 1e6);
    v("use_gnss_velocity", use_gnss_velocity, "fuse the fixes' speed and course over ground (RMC) where the receiver gives them");
    v("gnss_velocity_sigma_mps", gnss_velocity_sigma_mps, "1-sigma of the GNSS velocity per horizontal component (m/s)", 0.001, 100.0);
    v("gate_probability", gate_probability, "innovation gate of fixes and magnetometer: chi-square probability (1)", 0.5, 0.999999);
    v("gate_reset_fixes", gate_reset_fixes, "after this many GNSS fixes rejected in a row, take the next one untested (1)", 1, 1000000);
    v("use_magnetometer", use_magnetometer, "fuse the magnetometer's heading");
    v("mag_rate_hz", mag_rate_hz, "magnetometer heading updates per second (Hz)", 0.01, 1000.0);
    v("mag_while_still", mag_while_still, "fuse the magnetometer at rest too, after the static start");
    v("mag_model", mag_model, "\"vector\" (the field and the board's hard iron) or \"heading\" (its heading only)");
    v("mag_heading_sigma_deg", mag_heading_sigma_deg, "1-sigma of the magnetometer heading (deg)", 0.01, 180.0);
    v("mag_field_sigma_uT", mag_field_sigma_uT, "1-sigma of the magnetometer vector per axis (uT)", 0.001, 1000.0);
    v("mag_iterations", mag_iterations, "Gauss-Newton steps of the magnetometer update; 1 = the plain EKF (1)", 1, 20);
    v("mag_scale_sigma", mag_scale_sigma, "prior 1-sigma of the magnetometer's sensitivity error per axis (1)", 1e-6, 1.0);
    v("mag_scale_walk_per_rts", mag_scale_walk_per_rts, "random walk of the magnetometer's sensitivity error (1/sqrt(s))", 0.0, 1.0);
    v("mag_hard_iron_sigma_uT", mag_hard_iron_sigma_uT, "prior 1-sigma of the magnetometer hard iron (uT)", 0.0, 1000.0);
    v("mag_norm_tolerance", mag_norm_tolerance, "|b| within this fraction of the model's |B| (1)", 0.0, 10.0);
    v("mag_dip_tolerance_deg", mag_dip_tolerance_deg, "dip within this of the model's (deg)", 0.0, 180.0);
    v("mag_gate", mag_gate, "what keeps a disturbed field out of the magnetometer update: builtin (the norm and dip above), none, field-norm, dip-angle, quasi-static, gyro-consistency, combined");
    v("mag_gate_tests", mag_gate_tests, "the disturbance test's parameters when mag_gate names one");
    v("zero_velocity_sigma_mps", zero_velocity_sigma_mps, "1-sigma of zero velocity at rest (m/s)", 1e-6, 10.0);
    v("zero_rate_sigma_dps", zero_rate_sigma_dps, "1-sigma of zero rate at rest, the window mean's (deg/s)", 1e-6, 100.0);
    v("walker_zero_rate_sigma_dps", walker_zero_rate_sigma_dps, "1-sigma of zero rate at rest for a walker, the hand turning the board (deg/s)", 1e-6, 100.0);
    v("tilt_sigma_mps2", tilt_sigma_mps2, "1-sigma of gravity at rest (m/s^2)", 1e-6, 10.0);
    v("still_force_tolerance_mps2", still_force_tolerance_mps2, "at rest the force is gravity where the filter expects it, within this (m/s^2); a walker's stop is taken untested at its first epoch", 0.0, 100.0);
    v("walker_standing_rate_dps", walker_standing_rate_dps, "a walker stands where the rest detector's test passes with this rate limit: zero velocity and tilt, no zero rate (deg/s); 0: not used", 0.0, 1000.0);
    v("wheeled_sideways_sigma_mps", wheeled_sideways_sigma_mps, "1-sigma of a wheeled board's sideways speed (m/s)", 1e-4, 10.0);
    v("wheeled_pitch_sigma_rad", wheeled_pitch_sigma_rad, "1-sigma of a wheeled body's pitch against its path (rad)", 0.0, 1.0);
    v("wheeled_pitch_per_accel_rad_per_mps2", wheeled_pitch_per_accel_rad_per_mps2, "a wheeled body's further pitch against its path per m/s^2 of acceleration along the track (rad s^2/m)", 0.0, 1.0);
    v("wheeled_min_stop_s", wheeled_min_stop_s, "a wheeled carrier's stop is taken once the rest detector has held it this long (s)", 0.0, 60.0);
    v("wheeled_stop_lookback_s", wheeled_stop_lookback_s, "a wheeled carrier's stop is taken only if it braked within this, or the filter knows it is slow (s); 0: every stop the detector holds", 0.0, 600.0);
    v("wheeled_stop_braking_mps", wheeled_stop_braking_mps, "braking: the force along the track changed the speed by at least this over wheeled_stop_lookback_s (m/s)", 0.0, 100.0);
    v("wheeled_stop_braking_fraction", wheeled_stop_braking_fraction, "braking: and at least this fraction of the speed along the track wheeled_stop_lookback_s before (1)", 0.0, 2.0);
    v("wheeled_stop_slow_mps", wheeled_stop_slow_mps, "slow: the filter's speed along the track, plus twice its 1-sigma, under this (m/s)", 0.0, 100.0);
    v("mount_pitch_sigma_deg", mount_pitch_sigma_deg, "prior 1-sigma of the board's pitch on a wheeled carrier, a state taken level at the static start (deg); 0: the board's own axes", 0.0, 90.0);
    v("wheeled_suspension_sigma_mps", wheeled_suspension_sigma_mps, "1-sigma of a wheeled board's vertical speed from the suspension's travel (m/s)", 1e-4, 10.0);
    v("wheeled_grade_sigma", wheeled_grade_sigma, "1-sigma of the slope of the ground under a wheeled carrier (1); 0: not used", 0.0, 1.0);
    v("walker_sideways_sigma_mps", walker_sideways_sigma_mps, "1-sigma of a walker's sideways speed (m/s)", 1e-4, 10.0);
    v("walker_sideways", walker_sideways, "a walker's sideways speed: \"instant\" (as it is at every epoch) or \"step-pair\" (the mean of now and one step ago, in which the sway cancels)");
    v("walker_vertical_over_stride", walker_vertical_over_stride, "fuse a walker's vertical speed as its mean over the last stride (true) or instant by instant (false)");
    v("walker_stride_s", walker_stride_s, "the stride's duration until the first step gives a cadence (s)", 0.2, 2.5);
    v("walker_vertical_sigma_mps", walker_vertical_sigma_mps, "1-sigma of a walker's vertical speed about zero, its mean over a stride with walker_vertical_over_stride (m/s); 0: not used", 0.0, 10.0);
    v("stair_rise_m", stair_rise_m, "a staircase's nominal rise per step (m), which sorts a pass's strides into level and flights; the next pass climbs the flights at the rise they show; 0: no climb model", 0.0, 0.5);
    v("stair_passes", stair_passes, "passes after the first that climb the flights of stairs the pass before found, each re-reading them and their rise", 1, 5);
    v("stair_climb_sigma_mps", stair_climb_sigma_mps, "1-sigma of a stride's mean vertical speed on a flight about the rise times the cadence (m/s)", 1e-4, 10.0);
    v("stair_tolerance", stair_tolerance, "a stride within this fraction of a rise per step of level or of one rise per step is that; between, no vertical constraint (1)", 0.01, 0.5);
    v("stair_step_formula_m", stair_step_formula_m, "twice a staircase's rise plus its tread (Blondel's step formula, m): a step on a flight goes one tread along; 0: the walker's level step length", 0.0, 2.0);
    v("stair_min_flight_s", stair_min_flight_s, "a climb shorter than this is not a flight of stairs (s)", 0.0, 60.0);
    v("step_speed_over_step", step_speed_over_step, "fuse a walker's step speed as its mean over the last step (true) or at the epoch after the step (false)");
    v("step_speed_sigma_mps", step_speed_sigma_mps, "1-sigma of step length times cadence against the speed (m/s)", 1e-4, 10.0);
    v("carry_bias_forgetting", carry_bias_forgetting, "a carried accelerometer zero's variance grows by this times the datasheet's zero 1-sigma, squared (1)", 0.0, 100.0);
    v("carry_scale_forgetting", carry_scale_forgetting, "a carried scale error's 1-sigma grows by this, in quadrature (1)", 0.0, 1.0);
    v("carry_hard_iron_forgetting_uT", carry_hard_iron_forgetting_uT, "a carried hard iron's 1-sigma grows by this, in quadrature (uT)", 0.0, 1000.0);
    v("carry_step_forgetting_m", carry_step_forgetting_m, "a carried step length's 1-sigma grows by this, in quadrature (m)", 0.0, 3.0);
    v("dead_reckoning", dead_reckoning, "no aiding after the static start and the first known position (the dead-reckoning baseline)");
    v("still", still, "rest detection");
    v("steps", steps, "step detection (pedestrians)");
  }
};

}  // namespace navbench::estimator::ins

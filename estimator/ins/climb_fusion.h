#pragma once
// A walker on stairs climbs one rise per step. Without a barometer the filter's height comes
// from the accelerometer and the walker constraints, and "no vertical speed over a stride"
// (stride_fusion.h) is wrong on every flight: the floor came out right in 96 % of the
// stairs' samples (docs/ins.md, "Stairs: the climb model"). A staircase is regular, so on a
// flight the stride's mean vertical speed is the rise times the cadence, which the step
// detector gives.
//
// Which strides are on a flight is decided from a first pass's smoothed height, not by the
// filter from its own velocity: a filter that decides for itself locks onto a wrong flight
// and holds it (the decision's measurement confirms the decision); three seeds in ten came
// out at 81-90 % floor right that way. The first pass's smoothed height, anchored by the
// reference points, reads a stride's climb to 0.01-0.03 m/s (median; a flight is 0.28 m/s).
// Strides that are neither clearly level nor clearly one rise per step (a flight's first and
// last step, where the stride holds both) get no vertical constraint at all; a stride with
// no step in it is level (nobody climbs stairs without stepping). The later
// passes use future information, so the causal track stays the first pass's.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/sample_clock.h"
#include "common/track.h"
#include "estimator/ins/measurement.h"
#include "estimator/ins/motion_detectors.h"
#include "estimator/ins/nav_state.h"
#include "estimator/ins/stride_fusion.h"

namespace navbench::estimator::ins {

// Down or up one rise per step, level, or neither clearly (no vertical constraint): at a
// flight's start or end, where the stride holds both, or elsewhere.
enum class Climb : std::int8_t { kDown = -1, kLevel = 0, kUp = 1, kUnknown = 2, kFlightEnd = 3 };
inline bool on_a_flight(Climb c) { return c == Climb::kUp || c == Climb::kDown; }

struct ClimbModel {
  double rise_m = 0.17;         // the staircase's rise per step (m)
  double tolerance = 0.25;      // a stride within this fraction of a rise per step of level or of one rise is that (1)
  double min_flight_s = 2.0;    // a climb shorter than this is not a flight (s)
  double default_stride_s = 1.1;  // the stride before the first step gives a cadence (s)
};

// The flights of stairs in a recording: per board sample, whether the stride that ends at
// the sample went up or down one rise per step, stayed level, or neither (empty: not
// classified), and the staircase's rise those strides climbed.
struct ClimbProfile {
  std::vector<Climb> climbs;
  double rise_m = 0.0;  // the median over the flights' strides of their climb over their steps (m)
  bool any_flight() const;
};

// From a first pass's (smoothed) track. The nominal rise (model.rise_m) only sorts the
// strides; the rise the second pass holds them to is the one they climbed, so a staircase
// steeper or shallower than the nominal is climbed at its own rise. steps: the step
// detector's, in sample order; capacity: the filter's stride window (samples).
ClimbProfile classify_climbs(const Track& first_pass, const SampleClock& clock, const std::vector<Step>& steps, std::size_t capacity,
                             const ClimbModel& model);

// The stride's mean vertical speed against the climb: zero when level (level_sigma, m/s),
// the rise times the cadence up or down on a flight (climb_sigma, m/s). Not for kUnknown or
// kFlightEnd.
Measurement stride_climb_measurement(const RecentMotion& motion, std::size_t n, Climb climb, double rise_m, double cadence_hz,
                                     double level_sigma_mps, double climb_sigma_mps);

// A step on a flight goes one tread along, not a step of level ground: the walker's step
// length (0.65 m on the simulated walks) over a 0.28 m tread read the flights 2.3 times too
// long and turned the heading to make up for it. The tread comes from Blondel's step formula,
// twice the rise plus the tread is a stride's comfortable length, which building codes
// hold to 0.59-0.65 m (DIN 18065; 0.63 m nominal): tread = formula - 2 rise. The step length
// state is left out: a tread says nothing of the walker's steps on level ground.
// h = |v_h|, z = tread x cadence; sigma_mps: 1-sigma (m/s).
Measurement flight_step_speed_measurement(const NominalState& x, double tread_m, double cadence_hz, double sigma_mps);

}  // namespace navbench::estimator::ins

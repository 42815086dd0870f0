#pragma once
// What the board's own signals say about the motion, for the pseudo-measurements:
//  - still: over a window centred on the sample, the specific force's spread (as a vector) and the mean
//    rate (the static start's gyro zero removed) are both small, and the mean |f| is the
//    static start's (a car accelerating smoothly has a steady |f| too, but a larger one). The window looks half of
//    itself ahead (0.25 s by default): the causal track is causal up to that. "Small" is the
//    lower of a fixed limit and, on wheels, a multiple of the static start's own spread: a trolley rolling
//    at constant speed on a smooth floor shakes the board little more than its noise (0.10
//    against 0.08 m/s^2 on the seed's board), and a zero velocity taken there is a disaster.
//  - steps: a step is where the low-passed |f| - g rises through an upper threshold after
//    having been below a lower one (the heel strike's peak of the vertical acceleration),
//    at least min_step_s after the previous; the cadence is the inverse of the interval.
#include <vector>

#include "common/frames.h"
#include "common/time.h"

namespace navbench::estimator::ins {

struct StillDetectorOptions {
  double window_s = 0.5;           // test window (s)
  double accel_spread_mps2 = 0.15; // largest spread of f at rest, sqrt of its covariance's trace (m/s^2)
  double rate_dps = 1.0;           // largest |mean rate| at rest (deg/s)
  double norm_tolerance_mps2 = 0.15;  // |mean |f| - the static start's| at rest (m/s^2)
  double spread_over_rest = 1.2;   // largest spread at rest as a multiple of the static start's (1); 0: not used (eskf: on wheels only)
  template <class V> void visit(V& v) {
    v("window_s", window_s, "test window, centred on the sample (s)", 0.02, 60.0);
    v("accel_spread_mps2", accel_spread_mps2, "largest spread of f at rest, the square root of its covariance's trace (m/s^2)", 0.0, 100.0);
    v("rate_dps", rate_dps, "largest magnitude of the window's mean rate at rest (deg/s)", 0.0, 1000.0);
    v("norm_tolerance_mps2", norm_tolerance_mps2, "largest difference of the window's mean |f| from the static start's at rest (m/s^2)", 0.0, 100.0);
    v("spread_over_rest", spread_over_rest, "largest spread of f at rest as a multiple of the static start's spread (1), on wheeled carriers; 0: not used", 0.0, 100.0);
  }
};

struct StepDetectorOptions {
  double lowpass_tau_s = 0.08;   // low-pass time constant of |f| - g (s)
  double upper_mps2 = 0.4;       // rising through this is a step (m/s^2)
  double lower_mps2 = -0.3;      // the signal must have been below this since the last step (m/s^2)
  double min_step_s = 0.25;      // shortest step (s)
  double max_step_s = 1.5;       // longest step: a longer gap is a stop, no cadence (s)
  template <class V> void visit(V& v) {
    v("lowpass_tau_s", lowpass_tau_s, "low-pass time constant of |f| - g (s)", 0.001, 10.0);
    v("upper_mps2", upper_mps2, "rising through this is a step (m/s^2)", 0.0, 100.0);
    v("lower_mps2", lower_mps2, "the signal must have been below this since the last step (m/s^2)", -100.0, 0.0);
    v("min_step_s", min_step_s, "shortest step (s)", 0.05, 10.0);
    v("max_step_s", max_step_s, "longest step; a longer gap is a stop (s)", 0.1, 10.0);
  }
};

struct Step {
  std::size_t sample = 0;  // index of the sample the step is detected at
  double cadence_hz = 0;   // steps per second over the interval that ends here (1/s)
};

// omega_b: rates with the static gyro zero removed (rad/s); dt_s: the sample period (s);
// rest_norm_mps2: |f| at rest (the static start's mean); rest_spread_mps2: f's spread there,
// the square root of its covariance's trace (m/s^2), which spread_over_rest multiplies.
std::vector<bool> detect_still(const std::vector<Vec3>& f_b_mps2, const std::vector<Vec3>& omega_b_rads, double dt_s,
                               double rest_norm_mps2, double rest_spread_mps2, const StillDetectorOptions& options);
// The rest test in two parts, for callers that try it at more than one rate limit (eskf: at
// rest, and a walker standing): per sample, whether the window's force passes (spread and
// norm, as above) and its mean rate's magnitude (rad/s). options.rate_dps is not used here.
struct RestWindows {
  std::vector<bool> force_at_rest;
  std::vector<double> mean_rate_rads;
  // still where the force passes and the mean rate is under rate_dps (deg/s)
  std::vector<bool> still_below(double rate_dps) const;
};
RestWindows rest_windows(const std::vector<Vec3>& f_b_mps2, const std::vector<Vec3>& omega_b_rads, double dt_s, double rest_norm_mps2,
                         double rest_spread_mps2, const StillDetectorOptions& options);
// Rest only once it has lasted min_samples in a row (causal: the samples before it only).
std::vector<bool> held_at_least(const std::vector<bool>& still, std::size_t min_samples);
// rest_norm_mps2: what |f| reads at rest on this board (the static start's mean), not g: the
// datasheet's zeros and scales put it 0.3 m/s^2 off on the seed's board.
std::vector<Step> detect_steps(const std::vector<Vec3>& f_b_mps2, double dt_s, double rest_norm_mps2, const StepDetectorOptions& options);

}  // namespace navbench::estimator::ins

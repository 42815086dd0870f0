#pragma once
// What an estimator returns, typed: its tracks, the sensor calibration it found (each value
// with its 1-sigma), its disturbance detections and its own account of the solve. The bench
// scores every track it is given and compares the calibration with the answer key through
// one function (bench/calibration_errors.h). estimate_io.h reads and writes estimate.json,
// which external estimators may write too (docs/formats.md).
#include <optional>
#include <vector>

#include "common/frames.h"
#include "common/time.h"
#include "common/track.h"
#include "estimator/carried_calibration.h"

namespace navbench::estimator {

// A disturbance detector's verdict on one board sample.
struct Detection {
  TimeNs t_ns = 0;
  double score = 0.0;  // test statistic over its threshold: > 1 means flagged (1)
  bool flagged = false;
};

// Which track a track is.
enum class TrackKind {
  kCausal,    // at each moment, what the estimator knew from the data up to then (a filter's output)
  kSmoothed,  // using the whole recording, every fix before and after (a smoother, the seed's interpolation)
};
const char* track_kind_name(TrackKind kind);  // "causal" | "smoothed"

// Where a triad's bias is counted from.
enum class BiasDatum {
  kZeroInput,  // the reading at zero input (the sensor's zero)
  kMeanInput,  // the reading at the recording's mean input: a parallel board folds the mean
               // gravity projection into its accelerometer offsets (the seed's eq 2.23)
};
const char* bias_datum_name(BiasDatum datum);  // "zero_input" | "mean_input"

// One triad's calibration in board axes x y z. The unit of the scale is the triad's SI unit
// per count: m/s^2 (accelerometer), rad/s (gyro), uT (magnetometer).
struct TriadCalibration {
  Vec3 bias_counts = Vec3::Zero();            // reading at the datum (counts)
  Vec3 bias_sigma_counts = Vec3::Zero();      // its 1-sigma (counts)
  Vec3 scale_si_per_count = Vec3::Zero();     // sensitivity (SI unit per count)
  Vec3 scale_sigma_si_per_count = Vec3::Zero();  // its 1-sigma (SI unit per count)
  BiasDatum datum = BiasDatum::kZeroInput;
  std::optional<Mat3> misalignment;           // small-angle axis misalignment, where estimated (rad)
  std::optional<Mat3> misalignment_sigma;     // its 1-sigma per element (rad)
};

struct Calibration {
  std::optional<TriadCalibration> accel, gyro, mag;
  std::optional<Vec3> gravity_n_mps2;        // a free board's specific force of gravity, start frame (m/s^2)
  std::optional<Vec3> gravity_sigma_n_mps2;  // its 1-sigma (m/s^2)
};

// The estimator's own account of its solve; every field optional.
struct Diagnostics {
  std::optional<int> iterations;          // solver steps (1)
  std::optional<bool> converged;          // false: stopped at its step limit
  std::optional<double> cost;             // least-squares cost at the solution, chi^2 (1)
  std::optional<double> condition;        // condition number of the problem (1)
  std::optional<Vec3> axis_condition;     // per axis, where the axes are solved apart (1)
  std::optional<double> worst_misfit_m;   // largest coordinate miss at a fix (m)
  std::optional<double> start_heading_deg;  // the board's heading at the start, from east counter-clockwise (deg)
};

struct Estimate {
  std::optional<Track> causal;        // what it knew at each moment
  std::optional<Track> smoothed;      // using the whole recording
  Calibration calibration;
  std::vector<Detection> detections;  // magnetic-disturbance flags (detectors only)
  Diagnostics diagnostics;
  std::optional<CarriedCalibration> carried;  // what the next recording may start from (estimators that learn one)

  // The track written as estimate.csv: the smoothed one when there is one.
  const Track* primary_track() const { return smoothed ? &*smoothed : causal ? &*causal : nullptr; }
  TrackKind primary_kind() const { return smoothed ? TrackKind::kSmoothed : TrackKind::kCausal; }
};

}  // namespace navbench::estimator

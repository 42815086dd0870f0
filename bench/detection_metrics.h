#pragma once
// Scoring magnetic-disturbance detectors against the answer key (disturbance.csv).
// Per sample (each detection matched to the nearest labelled sample): precision, recall,
// F1. Per event (a run of disturbed samples): found when a flag falls inside it or within
// 0.5 s after it; latency from its start to the first flag; false alarms are flagged runs
// that touch no event, per minute of recording.
#include <filesystem>
#include <optional>
#include <utility>
#include <vector>

#include "bench/metrics.h"
#include "estimator/estimator.h"

namespace navbench::bench {

struct DisturbanceLabel {
  TimeNs t_ns = 0;
  double heading_error_deg = 0.0;
  bool disturbed = false;
  // the place's own field is off by more than the label threshold here (the compass is wrong,
  // though no source is): a flag is neither a hit nor a false alarm
  bool environment_off = false;
};

std::vector<DisturbanceLabel> read_disturbance_key(const std::filesystem::path& path);
void write_detections(const std::filesystem::path& path, const std::vector<estimator::Detection>& detections);
std::vector<estimator::Detection> read_detections(const std::filesystem::path& path);

// What a detector's flags (score over `threshold`) count against the labels. An event is a run
// of labelled samples; with major_deg > 0 only events whose peak heading error exceeds it
// count as events and as samples to find, and samples of the smaller events count neither
// way (a flag there is neither a hit nor a false alarm); nor do unlabelled samples where the
// place's own field puts the compass off by more than the label threshold (environment_off).
// A false alarm is a flagged run that touches no labelled run (major or not) and no such
// sample, within 0.5 s after it.
struct DetectionCounts {
  double true_positives = 0, false_positives = 0, false_negatives = 0;  // samples
  int events = 0, events_found = 0;
  std::vector<double> latencies_s;  // per event found: its start to the first flag (s)
  int false_alarms = 0;
  double minutes = 0.0;             // length of the recording (min)
};
// threshold: flagged when the score exceeds it; none: the detector's own flags.
DetectionCounts detection_counts(const std::vector<DisturbanceLabel>& labels, const std::vector<estimator::Detection>& detections,
                                 std::optional<double> threshold, double major_deg = 0.0);

// detection_precision, detection_recall, detection_f1, detection_events,
// detection_events_found, detection_latency_s, detection_false_alarms_per_min.
// `threshold` re-thresholds the scores (1 = the detector's own flags).
Metrics detection_metrics(const std::vector<DisturbanceLabel>& labels, const std::vector<estimator::Detection>& detections,
                          double threshold = 1.0);

// (recall, precision) at score thresholds 0.25, 0.5, ..., 4: the curve over the threshold.
std::vector<std::pair<double, double>> precision_recall_curve(const std::vector<DisturbanceLabel>& labels,
                                                              const std::vector<estimator::Detection>& detections);

}  // namespace navbench::bench

#pragma once
// Scoring magnetic-disturbance detectors against the answer key (disturbance.csv).
// Per sample (each detection matched to the nearest labelled sample): precision, recall,
// F1. Per event (a run of disturbed samples): found when a flag falls inside it or within
// 0.5 s after it; latency from its start to the first flag; false alarms are flagged runs
// that touch no event, per minute of recording.
#include <filesystem>
#include <utility>
#include <vector>

#include "bench/metrics.h"
#include "estimator/estimator.h"

namespace navbench::bench {

struct DisturbanceLabel {
  TimeNs t_ns = 0;
  double heading_error_deg = 0.0;
  bool disturbed = false;
};

std::vector<DisturbanceLabel> read_disturbance_key(const std::filesystem::path& path);
void write_detections(const std::filesystem::path& path, const std::vector<estimator::Detection>& detections);
std::vector<estimator::Detection> read_detections(const std::filesystem::path& path);

// detection_precision, detection_recall, detection_f1, detection_events,
// detection_events_found, detection_latency_s, detection_false_alarms_per_min.
// `threshold` re-thresholds the scores (1 = the detector's own flags).
Metrics detection_metrics(const std::vector<DisturbanceLabel>& labels, const std::vector<estimator::Detection>& detections,
                          double threshold = 1.0);

// (recall, precision) at score thresholds 0.25, 0.5, ..., 4: the curve over the threshold.
std::vector<std::pair<double, double>> precision_recall_curve(const std::vector<DisturbanceLabel>& labels,
                                                              const std::vector<estimator::Detection>& detections);

}  // namespace navbench::bench

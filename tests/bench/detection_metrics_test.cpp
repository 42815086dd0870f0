#include "bench/detection_metrics.h"

#include <cmath>

#include <gtest/gtest.h>

namespace navbench::bench {
namespace {

double metric(const Metrics& m, const std::string& name) {
  for (const auto& [n, v] : m)
    if (n == name) return v;
  return -1;
}

// Hand-computed: truth   0 0 1 1 1 0 0 0 1 0   (two events)
//                flags   0 1 1 1 0 0 0 0 0 0   (one alarm run, starting before event 1)
// TP 2, FP 1, FN 2: precision 2/3, recall 1/2, F1 4/7; event 1 found with latency 0,
// event 2 missed; no false-alarm run.
TEST(DetectionMetrics, HandComputedCase) {
  const bool truth[10] = {0, 0, 1, 1, 1, 0, 0, 0, 1, 0}, flag[10] = {0, 1, 1, 1, 0, 0, 0, 0, 0, 0};
  std::vector<DisturbanceLabel> labels;
  std::vector<estimator::Detection> detections;
  for (int i = 0; i < 10; ++i) {
    labels.push_back({from_seconds(i), 0.0, truth[i]});
    detections.push_back({from_seconds(i + 0.01), flag[i] ? 2.0 : 0.5, flag[i]});
  }
  const Metrics m = detection_metrics(labels, detections);
  EXPECT_NEAR(metric(m, "detection_precision"), 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(metric(m, "detection_recall"), 0.5, 1e-12);
  EXPECT_NEAR(metric(m, "detection_f1"), 4.0 / 7.0, 1e-12);
  EXPECT_EQ(metric(m, "detection_events"), 2);
  EXPECT_EQ(metric(m, "detection_events_found"), 1);
  EXPECT_NEAR(metric(m, "detection_latency_s"), 0.0, 1e-12);
  EXPECT_NEAR(metric(m, "detection_false_alarms_per_min"), 0.0, 1e-12);
  // re-thresholded at 3: nothing flagged, recall 0
  EXPECT_NEAR(metric(detection_metrics(labels, detections, 3.0), "detection_recall"), 0.0, 1e-12);
}

TEST(DetectionMetrics, FalseAlarmsPerMinuteWithoutDisturbances) {
  std::vector<DisturbanceLabel> labels;
  std::vector<estimator::Detection> detections;
  for (int i = 0; i <= 600; ++i) {  // 60 s at 10 Hz, two alarm runs
    labels.push_back({from_seconds(i * 0.1), 0.0, false});
    const bool f = (i >= 100 && i < 105) || (i >= 400 && i < 402);
    detections.push_back({from_seconds(i * 0.1), f ? 2.0 : 0.0, f});
  }
  const Metrics m = detection_metrics(labels, detections);
  EXPECT_NEAR(metric(m, "detection_false_alarms_per_min"), 2.0, 1e-9);
  EXPECT_TRUE(std::isnan(metric(m, "detection_recall")));
  EXPECT_EQ(metric(m, "detection_events"), 0);
}

}  // namespace
}  // namespace navbench::bench

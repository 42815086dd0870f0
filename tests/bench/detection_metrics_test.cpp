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

// Hand-computed, samples 1 s apart:
//   heading  0 3 3 0 0 8 8 8 0 0 0 0   (a 3 deg event, an 8 deg event; labels over 2 deg)
//   env off  0 0 0 0 0 0 0 0 0 1 1 0   (the place's own field puts the compass off)
//   flags    0 1 0 0 0 0 1 1 0 1 0 0
// With major_deg 5 the 3 deg event counts neither way (its flag is no hit and no false alarm)
// and the flag on the place that is off neither: TP 2 and FN 1 from the 8 deg event, no FP,
// one event found 1 s after it began, no false alarm.
TEST(DetectionMetrics, SmallEventsAndAnOffPlaceCountNeitherWay) {
  const double heading[12] = {0, 3, 3, 0, 0, 8, 8, 8, 0, 0, 0, 0};
  const bool env[12] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 0}, flag[12] = {0, 1, 0, 0, 0, 0, 1, 1, 0, 1, 0, 0};
  std::vector<DisturbanceLabel> labels;
  std::vector<estimator::Detection> detections;
  for (int i = 0; i < 12; ++i) {
    labels.push_back({from_seconds(i), heading[i], heading[i] > 2.0, env[i]});
    detections.push_back({from_seconds(i), flag[i] ? 2.0 : 0.5, flag[i]});
  }
  const DetectionCounts major = detection_counts(labels, detections, std::nullopt, 5.0);
  EXPECT_EQ(major.true_positives, 2);
  EXPECT_EQ(major.false_negatives, 1);
  EXPECT_EQ(major.false_positives, 0);
  EXPECT_EQ(major.events, 1);
  EXPECT_EQ(major.events_found, 1);
  ASSERT_EQ(major.latencies_s.size(), 1u);
  EXPECT_NEAR(major.latencies_s[0], 1.0, 1e-9);
  EXPECT_EQ(major.false_alarms, 0);
  // every event counted: the 3 deg one is found at once, with one of its two samples missed
  const DetectionCounts all = detection_counts(labels, detections, std::nullopt, 0.0);
  EXPECT_EQ(all.true_positives, 3);
  EXPECT_EQ(all.false_negatives, 2);
  EXPECT_EQ(all.events, 2);
  // a threshold over every score flags nothing: the off place is still no false alarm
  EXPECT_EQ(detection_counts(labels, detections, 3.0, 5.0).true_positives, 0);
  // without the off-place column the flag at 9 s is a false alarm
  for (auto& l : labels) l.environment_off = false;
  EXPECT_EQ(detection_counts(labels, detections, std::nullopt, 5.0).false_alarms, 1);
}

}  // namespace
}  // namespace navbench::bench

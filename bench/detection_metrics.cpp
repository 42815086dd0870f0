#include "bench/detection_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/atomic_file.h"
#include "common/csv.h"

namespace navbench::bench {
namespace {

constexpr TimeNs kEventGrace_ns = 500'000'000;  // a flag up to 0.5 s after an event still finds it

struct Event {
  TimeNs start, end;
};

std::vector<Event> runs_of(const std::vector<TimeNs>& t, const std::vector<bool>& on) {
  std::vector<Event> events;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!on[i]) continue;
    if (i == 0 || !on[i - 1]) events.push_back({t[i], t[i]});
    events.back().end = t[i];
  }
  return events;
}

}  // namespace

std::vector<DisturbanceLabel> read_disturbance_key(const std::filesystem::path& path) {
  const CsvTable table = read_csv(path);
  const int t = table.column("t_s"), h = table.column("heading_error_deg"), d = table.column("disturbed");
  const int env = table.has_column("environment_off") ? table.column("environment_off") : -1;  // older keys have none
  std::vector<DisturbanceLabel> labels;
  for (const auto& row : table.rows)
    labels.push_back({from_seconds(row[static_cast<std::size_t>(t)]), row[static_cast<std::size_t>(h)], row[static_cast<std::size_t>(d)] != 0,
                      env >= 0 && row[static_cast<std::size_t>(env)] != 0});
  return labels;
}

void write_detections(const std::filesystem::path& path, const std::vector<estimator::Detection>& detections) {
  std::string text = csv_line({"t_s", "score", "flagged"});
  for (const auto& d : detections) text += csv_line({csv_number(to_seconds(d.t_ns)), csv_number(d.score), d.flagged ? "1" : "0"});
  write_file_atomic(path, text);
}

std::vector<estimator::Detection> read_detections(const std::filesystem::path& path) {
  const CsvTable table = read_csv(path);
  const int t = table.column("t_s"), s = table.column("score"), f = table.column("flagged");
  std::vector<estimator::Detection> out;
  for (const auto& row : table.rows)
    out.push_back({from_seconds(row[static_cast<std::size_t>(t)]), row[static_cast<std::size_t>(s)], row[static_cast<std::size_t>(f)] != 0});
  return out;
}

DetectionCounts detection_counts(const std::vector<DisturbanceLabel>& labels, const std::vector<estimator::Detection>& detections,
                                 std::optional<double> threshold, double major_deg) {
  DetectionCounts c;
  if (labels.empty() || detections.empty()) return c;
  // label of the nearest labelled sample, for each detection (both in time order)
  std::vector<TimeNs> t;
  std::vector<bool> truth, flag, environment_off;
  std::vector<double> heading;
  std::size_t j = 0;
  for (const auto& d : detections) {
    while (j + 1 < labels.size() && std::llabs(labels[j + 1].t_ns - d.t_ns) <= std::llabs(labels[j].t_ns - d.t_ns)) ++j;
    t.push_back(d.t_ns);
    truth.push_back(labels[j].disturbed);
    heading.push_back(std::abs(labels[j].heading_error_deg));
    environment_off.push_back(labels[j].environment_off && !labels[j].disturbed);
    flag.push_back(threshold ? d.score > *threshold : d.flagged);
  }
  // what a flag may touch without being a false alarm: a labelled run, or where the place's
  // own field has the compass off
  std::vector<bool> excused(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) excused[i] = truth[i] || environment_off[i];
  const auto labelled = runs_of(t, excused), alarms = runs_of(t, flag);
  // which labelled samples belong to a major event
  std::vector<bool> major(t.size(), major_deg <= 0);
  if (major_deg > 0) {
    for (std::size_t i = 0; i < t.size();) {
      if (!truth[i]) { ++i; continue; }
      std::size_t e = i;
      double peak = 0;
      while (e < t.size() && truth[e]) peak = std::max(peak, heading[e++]);
      for (std::size_t k = i; k < e; ++k) major[k] = peak > major_deg;
      i = e;
    }
  }
  std::vector<bool> major_truth(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    major_truth[i] = truth[i] && major[i];
    if ((truth[i] && !major[i]) || environment_off[i]) continue;  // a smaller event's or an off place's sample: neither way
    c.true_positives += truth[i] && flag[i];
    c.false_positives += !truth[i] && flag[i];
    c.false_negatives += truth[i] && !flag[i];
  }
  auto touches = [](const Event& a, const Event& e) { return a.end >= e.start && a.start <= e.end + kEventGrace_ns; };
  for (const auto& e : runs_of(t, major_truth)) {
    ++c.events;
    const auto first = std::find_if(alarms.begin(), alarms.end(), [&](const Event& a) { return touches(a, e); });
    if (first == alarms.end()) continue;
    ++c.events_found;
    c.latencies_s.push_back(to_seconds(std::max<TimeNs>(0, first->start - e.start)));
  }
  for (const auto& a : alarms)
    c.false_alarms += std::none_of(labelled.begin(), labelled.end(), [&](const Event& e) { return touches(a, e); });
  c.minutes = to_seconds(t.back() - t.front()) / 60.0;
  return c;
}

Metrics detection_metrics(const std::vector<DisturbanceLabel>& labels, const std::vector<estimator::Detection>& detections,
                          double threshold) {
  if (labels.empty() || detections.empty()) return {};
  const DetectionCounts c = detection_counts(labels, detections, threshold == 1.0 ? std::nullopt : std::optional<double>(threshold));
  const double tp = c.true_positives, fp = c.false_positives, fn = c.false_negatives;
  const double precision = tp + fp > 0 ? tp / (tp + fp) : kNaN;
  const double recall = tp + fn > 0 ? tp / (tp + fn) : kNaN;
  const double f1 = precision + recall > 0 ? 2 * precision * recall / (precision + recall) : (std::isnan(precision + recall) ? kNaN : 0.0);
  double latency_sum = 0;
  for (double l : c.latencies_s) latency_sum += l;
  return {{"detection_precision", precision},
          {"detection_recall", recall},
          {"detection_f1", f1},
          {"detection_events", static_cast<double>(c.events)},
          {"detection_events_found", static_cast<double>(c.events_found)},
          {"detection_latency_s", c.events_found > 0 ? latency_sum / c.events_found : kNaN},
          {"detection_false_alarms_per_min", c.minutes > 0 ? c.false_alarms / c.minutes : kNaN}};
}

std::vector<std::pair<double, double>> precision_recall_curve(const std::vector<DisturbanceLabel>& labels,
                                                              const std::vector<estimator::Detection>& detections) {
  std::vector<std::pair<double, double>> curve;
  for (int k = 1; k <= 16; ++k) {
    const Metrics m = detection_metrics(labels, detections, 0.25 * k + 1e-12);
    if (m.empty() || std::isnan(m[0].second) || std::isnan(m[1].second)) continue;
    curve.emplace_back(m[1].second, m[0].second);
  }
  return curve;
}

}  // namespace navbench::bench

#include "bench/detection_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/atomic_file.h"
#include "common/csv.h"

namespace navbench::bench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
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
  std::vector<DisturbanceLabel> labels;
  for (const auto& row : table.rows)
    labels.push_back({from_seconds(row[static_cast<std::size_t>(t)]), row[static_cast<std::size_t>(h)], row[static_cast<std::size_t>(d)] != 0});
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

Metrics detection_metrics(const std::vector<DisturbanceLabel>& labels, const std::vector<estimator::Detection>& detections,
                          double threshold) {
  if (labels.empty() || detections.empty()) return {};
  // label of the nearest labelled sample, for each detection (both in time order)
  std::vector<TimeNs> t;
  std::vector<bool> truth, flag;
  std::size_t j = 0;
  for (const auto& d : detections) {
    while (j + 1 < labels.size() && std::llabs(labels[j + 1].t_ns - d.t_ns) <= std::llabs(labels[j].t_ns - d.t_ns)) ++j;
    t.push_back(d.t_ns);
    truth.push_back(labels[j].disturbed);
    flag.push_back(threshold == 1.0 ? d.flagged : d.score > threshold);
  }
  double tp = 0, fp = 0, fn = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    tp += truth[i] && flag[i];
    fp += !truth[i] && flag[i];
    fn += truth[i] && !flag[i];
  }
  const double precision = tp + fp > 0 ? tp / (tp + fp) : kNaN;
  const double recall = tp + fn > 0 ? tp / (tp + fn) : kNaN;
  const double f1 = precision + recall > 0 ? 2 * precision * recall / (precision + recall) : (std::isnan(precision + recall) ? kNaN : 0.0);
  const auto events = runs_of(t, truth), alarms = runs_of(t, flag);
  double found = 0, latency_sum = 0;
  for (const auto& e : events) {
    const auto first = std::find_if(alarms.begin(), alarms.end(), [&](const Event& a) { return a.end >= e.start && a.start <= e.end + kEventGrace_ns; });
    if (first == alarms.end()) continue;
    ++found;
    latency_sum += to_seconds(std::max<TimeNs>(0, first->start - e.start));
  }
  double false_alarms = 0;
  for (const auto& a : alarms)
    false_alarms += std::none_of(events.begin(), events.end(), [&](const Event& e) { return a.end >= e.start && a.start <= e.end + kEventGrace_ns; });
  const double minutes = to_seconds(t.back() - t.front()) / 60.0;
  return {{"detection_precision", precision},
          {"detection_recall", recall},
          {"detection_f1", f1},
          {"detection_events", static_cast<double>(events.size())},
          {"detection_events_found", found},
          {"detection_latency_s", found > 0 ? latency_sum / found : kNaN},
          {"detection_false_alarms_per_min", minutes > 0 ? false_alarms / minutes : kNaN}};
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

#include "bench/headline.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "bench/gate.h"
#include "bench/scoreboard.h"
#include "bench/text_table.h"

namespace navbench::bench {
namespace {

// The seed's methods: its interpolations and the gyro test it proposed (sec 4.5.6).
bool is_seed_method(const std::string& label) {
  return label.rfind("thesis-", 0) == 0 || label.rfind("gyro-mag-consistency", 0) == 0;
}

std::string value_text(const std::string& metric, double v) {
  if (metric == "detection_f1") return fmt::format("{:.2f}", v);
  if (metric == "outage_drift_pct") return fmt::format("{:.1f} %", v);
  return fmt::format("{:.2f} m", v);
}

std::vector<std::vector<std::string>> cells(const std::vector<HeadlineRow>& rows) {
  std::vector<std::vector<std::string>> out;
  for (const auto& r : rows) {
    const std::string best = r.best.empty() ? "-" : fmt::format("{} {}", r.best, value_text(r.metric, r.best_value));
    const std::string seed = r.seed_best.empty() ? "-" : r.seed_best == r.best ? "(the same)"
                                                                               : fmt::format("{} {}", r.seed_best, value_text(r.metric, r.seed_value));
    std::string failure = r.failed == 0 ? "" : fmt::format("{} x: {}", r.common_failure_count, r.common_failure);
    if (failure.size() > 90) failure = failure.substr(0, 87) + "...";
    out.push_back({r.scenario, r.metric, best, seed, fmt::format("{}/{}", r.failed, r.runs), failure});
  }
  return out;
}

const std::vector<std::string> kHeader = {"scenario", "judged on", "best (median over seeds)", "seed's best method", "failed",
                                          "most common failure"};

}  // namespace

std::string failure_reason(const std::string& message) {
  std::string out;
  for (std::size_t i = 0; i < message.size(); ++i) {
    if (std::isdigit(static_cast<unsigned char>(message[i]))) {
      while (i + 1 < message.size() && (std::isdigit(static_cast<unsigned char>(message[i + 1])) || message[i + 1] == '.')) ++i;
      out += '#';
    } else {
      out += message[i];
    }
  }
  return out;
}

std::string headline_metric(const SuiteResult& result, const std::string& scenario) {
  bool f1 = false, drift = false;
  for (const auto& r : result.runs) {
    if (r.scenario != scenario) continue;
    for (const auto& [name, value] : r.metrics) {
      if (std::isnan(value)) continue;
      f1 |= name == "detection_f1";
      drift |= name == "outage_drift_pct";
    }
  }
  return f1 ? "detection_f1" : drift ? "outage_drift_pct" : "max_error_m";
}

std::vector<HeadlineRow> headline_rows(const SuiteResult& result) {
  const auto med = medians(result);
  std::vector<HeadlineRow> rows;
  for (const auto& scenario : scenario_names(result.plan)) {
    HeadlineRow row;
    row.scenario = scenario;
    row.metric = headline_metric(result, scenario);
    const bool higher = higher_is_better(row.metric);
    auto better = [&](double a, double b) { return higher ? a > b : a < b; };
    std::map<std::string, std::pair<int, std::string>> reasons;
    for (const auto& r : result.runs) {
      if (r.scenario != scenario) continue;
      ++row.runs;
      if (r.error.empty()) continue;
      ++row.failed;
      auto& [count, example] = reasons[failure_reason(r.error)];
      if (count++ == 0) example = r.error;
    }
    for (const auto& [reason, entry] : reasons)
      if (entry.first > row.common_failure_count) row.common_failure_count = entry.first, row.common_failure = entry.second;
    // only estimators that solved at least half the seeds are ranked: a median of the one
    // lucky seed is not a result
    std::map<std::string, std::pair<int, int>> solved;  // label -> (solved, runs)
    for (const auto& r : result.runs)
      if (r.scenario == scenario) ++solved[r.label()].second, solved[r.label()].first += r.error.empty();
    for (const auto& [key, metrics] : med) {
      if (key.rfind(scenario + "/", 0) != 0 || !metrics.count(row.metric) || std::isnan(metrics.at(row.metric))) continue;
      const std::string label = key.substr(scenario.size() + 1);
      if (2 * solved[label].first < solved[label].second) continue;
      const double v = metrics.at(row.metric);
      if (row.best.empty() || better(v, row.best_value)) row.best = label, row.best_value = v;
      if (is_seed_method(label) && (row.seed_best.empty() || better(v, row.seed_value))) row.seed_best = label, row.seed_value = v;
    }
    rows.push_back(row);
  }
  return rows;
}

std::string headline_text(const std::vector<HeadlineRow>& rows) { return aligned_table(kHeader, cells(rows)); }

std::string headline_markdown(const std::vector<HeadlineRow>& rows) { return markdown_table(kHeader, cells(rows), kHeader.size()); }

}  // namespace navbench::bench

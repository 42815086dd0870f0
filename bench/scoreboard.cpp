#include "bench/scoreboard.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "bench/headline.h"
#include "bench/text_table.h"

namespace navbench::bench {

double percentile(std::vector<double> values, double pct) {
  std::sort(values.begin(), values.end());
  if (pct == 50.0 && values.size() % 2 == 0) {
    const std::size_t h = values.size() / 2;
    return 0.5 * (values[h - 1] + values[h]);
  }
  const auto rank = static_cast<std::size_t>(std::ceil(pct / 100.0 * static_cast<double>(values.size())));
  return values[std::clamp<std::size_t>(rank, 1, values.size()) - 1];
}

const std::vector<std::string>& headline_metrics() {
  static const std::vector<std::string> names = {
      "ate_rmse_m",      "max_error_m",      "final_error_m",     "max_excursion_x_m", "ape_aligned_rmse_m",
      "rpe_truth_5m_rmse_m",   "vertical_rmse_m",  "floor_correct_pct",  "outage_drift_pct",  "attitude_rmse_deg", "heading_rmse_deg",
      "detection_f1",    "detection_latency_s", "detection_false_alarms_per_min"};
  return names;
}

ScoreTable score_table(const SuiteResult& result) {
  // group by (scenario, estimator) in first-appearance order
  std::vector<std::pair<std::string, std::string>> keys;
  std::map<std::pair<std::string, std::string>, std::vector<const RunResult*>> groups;
  std::vector<std::string> metric_names;
  for (const auto& r : result.runs) {
    const auto key = std::make_pair(r.scenario, r.label());
    if (!groups.count(key)) keys.push_back(key);
    groups[key].push_back(&r);
  }
  for (const auto& name : headline_metrics())
    for (const auto& r : result.runs)
      if (std::any_of(r.metrics.begin(), r.metrics.end(), [&](const auto& m) { return m.first == name; })) {
        metric_names.push_back(name);
        break;
      }
  ScoreTable table;
  // unconverged: runs whose solver stopped at its step limit (their scores are the last step's)
  table.header = {"scenario", "estimator", "seeds", "failed", "unconverged"};
  table.header.insert(table.header.end(), metric_names.begin(), metric_names.end());
  for (const auto& key : keys) {
    const auto& runs = groups[key];
    std::size_t failed = 0, unconverged = 0;
    std::vector<std::vector<double>> values(metric_names.size());
    for (const RunResult* r : runs) {
      if (!r->error.empty()) {
        ++failed;
        continue;
      }
      for (const auto& [name, value] : r->metrics) {
        if (name == "solver_converged" && value == 0.0) ++unconverged;
        const auto i = static_cast<std::size_t>(std::find(metric_names.begin(), metric_names.end(), name) - metric_names.begin());
        if (i < metric_names.size() && !std::isnan(value)) values[i].push_back(value);  // undefined: left out
      }
    }
    std::vector<std::string> row = {key.first, key.second, std::to_string(runs.size()), std::to_string(failed),
                                    std::to_string(unconverged)};
    for (const auto& v : values) {
      if (v.empty())
        row.push_back("-");
      else if (v.size() == 1)
        row.push_back(fmt::format("{:.3f}", v[0]));
      else
        row.push_back(fmt::format("{:.3f} (p90 {:.3f})", percentile(v, 50), percentile(v, 90)));
    }
    table.rows.push_back(std::move(row));
  }
  for (const auto& r : result.runs)
    if (!r.error.empty()) table.failures.push_back(fmt::format("{} / {} / seed {}: {}", r.scenario, r.label(), r.seed, r.error));
  return table;
}

namespace {

// One table per scenario with the columns any of its rows has; a row whose numbers all equal
// an earlier row's (a -gnss variant on a scenario without GNSS) is marked, not repeated.
std::string scenario_tables(const ScoreTable& table) {
  std::string md;
  std::vector<std::string> scenarios;
  for (const auto& row : table.rows)
    if (std::find(scenarios.begin(), scenarios.end(), row[0]) == scenarios.end()) scenarios.push_back(row[0]);
  for (const auto& scenario : scenarios) {
    std::vector<const std::vector<std::string>*> rows;
    for (const auto& row : table.rows)
      if (row[0] == scenario) rows.push_back(&row);
    std::vector<std::size_t> columns = {1, 2, 3, 4};
    for (std::size_t c = 5; c < table.header.size(); ++c)
      if (std::any_of(rows.begin(), rows.end(), [&](const auto* r) { return (*r)[c] != "-"; })) columns.push_back(c);
    std::vector<std::string> header;
    for (auto c : columns) header.push_back(table.header[c]);
    std::vector<std::vector<std::string>> body;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      std::string same_as;
      const bool has_numbers = std::any_of(columns.begin() + 4, columns.end(), [&](std::size_t c) { return (*rows[i])[c] != "-"; });
      for (std::size_t j = 0; j < i && same_as.empty() && has_numbers; ++j) {
        bool same = true;
        for (std::size_t c = 2; c < rows[i]->size() && same; ++c) same = (*rows[i])[c] == (*rows[j])[c];
        if (same) same_as = (*rows[j])[1];
      }
      if (!same_as.empty()) {
        body.push_back({(*rows[i])[1] + " (the same numbers as " + same_as + ")"});
        body.back().resize(columns.size(), "");
        continue;
      }
      std::vector<std::string> cells;
      for (auto c : columns) cells.push_back((*rows[i])[c]);
      body.push_back(cells);
    }
    md += "\n## " + scenario + "\n\n" + markdown_table(header, body, 1);
  }
  return md;
}

// Failures grouped by scenario, estimator and reason, the seeds listed once.
std::string grouped_failures(const SuiteResult& result) {
  std::vector<std::string> order;
  std::map<std::string, std::vector<std::uint64_t>> seeds;
  std::map<std::string, std::string> example;
  for (const auto& r : result.runs) {
    if (r.error.empty()) continue;
    const std::string key = r.scenario + " / " + r.label() + ": " + failure_reason(r.error);
    if (!seeds.count(key)) order.push_back(key), example[key] = r.scenario + " / " + r.label() + ": " + r.error;
    seeds[key].push_back(r.seed);
  }
  if (order.empty()) return "";
  std::string md = "\n## Failed runs\n\n";
  for (const auto& key : order) {
    std::string list;
    for (auto s : seeds[key]) list += (list.empty() ? "" : ", ") + std::to_string(s);
    md += fmt::format("- {} (seed{} {})\n", example[key], seeds[key].size() > 1 ? "s" : "", list);
  }
  return md;
}

}  // namespace

std::string scoreboard_markdown(const SuiteResult& result) {
  const ScoreTable table = score_table(result);
  return "## Headline\n\n" + headline_markdown(headline_rows(result)) + scenario_tables(table) + grouped_failures(result);
}

}  // namespace navbench::bench

#include "bench/compare.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>

#include <fmt/format.h>

#include "bench/gate.h"
#include "bench/scoreboard.h"
#include "bench/text_table.h"

namespace navbench::bench {
namespace {

// Values of every metric per (scenario/label), over seeds; failures counted.
struct Collected {
  std::map<std::string, std::map<std::string, std::vector<double>>> values;
  std::map<std::string, std::map<std::string, std::map<std::uint64_t, double>>> by_seed;  // the same, keyed by seed
  std::map<std::string, int> failed;
  std::vector<std::string> rows;  // first-appearance order
};

Collected collect(const SuiteResult& r) {
  Collected c;
  for (const auto& run : r.runs) {
    const std::string key = run.scenario + " / " + run.label();
    if (!c.failed.count(key)) c.rows.push_back(key), c.failed[key] = 0;
    if (!run.error.empty()) ++c.failed[key];
    for (const auto& [name, value] : run.metrics)
      if (std::isfinite(value)) c.values[key][name].push_back(value), c.by_seed[key][name][run.seed] = value;
  }
  return c;
}

// Standard error of the median from the interquartile range (normal: sigma = IQR / 1.349,
// SE = 1.2533 sigma / sqrt(n)).
double median_standard_error(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double iqr = percentile(v, 75) - percentile(v, 25);
  return 1.2533 * (iqr / 1.349) / std::sqrt(static_cast<double>(v.size()));
}

// after - before of the seeds both runs scored.
std::vector<double> paired_differences(const std::map<std::uint64_t, double>& before, const std::map<std::uint64_t, double>& after) {
  std::vector<double> d;
  for (const auto& [seed, value] : after)
    if (const auto it = before.find(seed); it != before.end()) d.push_back(value - it->second);
  return d;
}

std::string number(double v) { return fmt::format("{:.4g}", v); }

}  // namespace

Comparison compare_results(const SuiteResult& before, const SuiteResult& after) {
  Comparison c;
  if (before.plan.seeds != after.plan.seeds)
    c.warnings.push_back(fmt::format("the runs have {} and {} seeds per scenario: medians over other seeds differ by chance", before.plan.seeds,
                                     after.plan.seeds));
  if (before.plan.first_seed != after.plan.first_seed)
    c.warnings.push_back("the runs started their seeds differently (--first-seed): seeds they do not share are compared by their medians");
  if (before.plan.turn_deg != after.plan.turn_deg || before.plan.move_to != after.plan.move_to)
    c.warnings.push_back("the runs turned or moved their scenarios differently (--turn-deg, --move-to)");
  const Collected b = collect(before), a = collect(after);
  const auto& gated = gated_metrics();
  for (const auto& key : b.rows)
    if (!a.failed.count(key)) c.only_before.push_back(key);
  for (const auto& key : a.rows) {
    if (!b.failed.count(key)) {
      c.only_after.push_back(key);
      continue;
    }
    const auto slash = key.find(" / ");
    const std::string scenario = key.substr(0, slash), label = key.substr(slash + 3);
    if (a.failed.at(key) != b.failed.at(key)) {
      MetricChange m{scenario, label, "failed_runs", static_cast<double>(b.failed.at(key)), static_cast<double>(a.failed.at(key))};
      m.better = m.after < m.before;
      m.before_p10 = m.before_p90 = m.before, m.after_p10 = m.after_p90 = m.after;
      m.shift = m.after - m.before;
      c.changes.push_back(m);
    }
    for (const auto& metric : gated) {
      if (metric == "failed_runs" || !a.values.count(key) || !b.values.count(key)) continue;
      const auto ia = a.values.at(key).find(metric), ib = b.values.at(key).find(metric);
      if (ia == a.values.at(key).end() || ib == b.values.at(key).end()) continue;
      ++c.compared;
      const auto& va = ia->second;
      const auto& vb = ib->second;
      MetricChange m{scenario, label, metric, percentile(vb, 50), percentile(va, 50)};
      m.before_p10 = percentile(vb, 10), m.before_p90 = percentile(vb, 90), m.after_p10 = percentile(va, 10), m.after_p90 = percentile(va, 90);
      // The same seeds in both runs are the same boards, walks and noise: their differences
      // are free of the spread between seeds, so a change several times smaller than that
      // spread still shows (a seed's own change, not the medians', is what is tested)
      const std::vector<double> d = paired_differences(b.by_seed.at(key).at(metric), a.by_seed.at(key).at(metric));
      const double least = std::max(0.01 * std::abs(m.before), 1e-9);
      double shift = m.after - m.before;
      if (d.size() >= kMinPairedSeeds) {
        m.paired_seeds = d.size();
        ++c.paired;
        shift = percentile(d, 50);
        m.noise = std::max(2.0 * median_standard_error(d), least);
      } else {
        m.noise = std::max(2.0 * std::hypot(median_standard_error(va), median_standard_error(vb)), least);
      }
      m.shift = shift;
      if (std::abs(shift) <= m.noise) continue;
      m.better = higher_is_better(metric) ? shift > 0 : shift < 0;
      c.changes.push_back(m);
    }
  }
  return c;
}

std::string comparison_text(const Comparison& c, bool markdown) {
  std::string out;
  for (const auto& w : c.warnings) out += (markdown ? "> **warning:** " : "warning: ") + w + "\n";
  const std::size_t worse = static_cast<std::size_t>(std::count_if(c.changes.begin(), c.changes.end(), [](const auto& m) { return !m.better; }));
  out += fmt::format("{}{} metric medians compared ({} seed by seed): {} changed beyond chance, {} for the better, {} for the worse{}\n",
                     markdown ? "**navbench compare**: " : "", c.compared, c.paired, c.changes.size(), c.changes.size() - worse, worse,
                     markdown ? "." : "");
  if (!c.changes.empty()) {
    // "change": the median of the seeds' own changes where the seeds were paired, else the medians' change
    const std::vector<std::string> header = {"scenario", "estimator", "metric", "before [p10, p90]", "after [p10, p90]", "change", ""};
    std::vector<std::vector<std::string>> rows;
    for (const auto& m : c.changes)
      rows.push_back({m.scenario, m.estimator, m.metric, fmt::format("{} [{}, {}]", number(m.before), number(m.before_p10), number(m.before_p90)),
                      fmt::format("{} [{}, {}]", number(m.after), number(m.after_p10), number(m.after_p90)),
                      m.before != 0 ? fmt::format("{:+.1f} %", 100.0 * m.shift / std::abs(m.before)) : fmt::format("{:+.4g}", m.shift),
                      m.better ? "better" : "worse"});
    if (markdown) out += '\n';
    out += markdown ? markdown_table(header, rows, 3) : aligned_table(header, rows);
  }
  for (const auto& r : c.only_before) out += (markdown ? "- only before: " : "only before: ") + r + "\n";
  for (const auto& r : c.only_after) out += (markdown ? "- only after: " : "only after: ") + r + "\n";
  return out;
}

}  // namespace navbench::bench

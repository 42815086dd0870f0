#pragma once
// The scoreboard: one row per scenario and estimator, each metric's median over seeds and,
// with more than one seed, its 90th percentile. Rendered as Markdown and in the report.
#include <string>
#include <vector>

#include "bench/suite_runner.h"

namespace navbench::bench {

struct ScoreTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> failures;  // one line per failed run
};

// The scoreboard's columns, in this order, where any run has them; results.json and the
// report's per-scenario tables carry every metric.
const std::vector<std::string>& headline_metrics();

ScoreTable score_table(const SuiteResult& result);
std::string scoreboard_markdown(const SuiteResult& result);

// Nearest-rank percentile (0..100) of a non-empty sample; the median of an even count is
// the mean of the two middle values.
double percentile(std::vector<double> values, double pct);

}  // namespace navbench::bench

#pragma once
// The headline: one row per scenario, what a person reads first (terminal, scoreboard.md,
// the report's first screen). Each scenario is judged on the metric it is about: detection
// F1 where it has disturbances, the drift through a GNSS outage where it has one, else the
// largest position error; the best estimator on it (median over seeds), the seed's best
// method beside it, the failed runs counted and their most common reason once.
#include <string>
#include <vector>

#include "bench/suite_runner.h"

namespace navbench::bench {

struct HeadlineRow {
  std::string scenario, metric;
  std::string best, seed_best;       // labels; empty when no run has the metric
  double best_value = 0, seed_value = 0;
  int runs = 0, failed = 0;
  std::string common_failure;        // the most common failure message (one example of it)
  int common_failure_count = 0;
};

// The metric a scenario is judged on, from the metrics its runs produced.
std::string headline_metric(const SuiteResult& result, const std::string& scenario);
std::vector<HeadlineRow> headline_rows(const SuiteResult& result);

// A failure message with its numbers replaced by '#': messages that differ only in numbers
// (the seed's misfit, a sample index) are one reason.
std::string failure_reason(const std::string& message);

std::string headline_text(const std::vector<HeadlineRow>& rows);      // fixed-width, for a terminal
std::string headline_markdown(const std::vector<HeadlineRow>& rows);

}  // namespace navbench::bench

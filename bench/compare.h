#pragma once
// What a change did: two runs' results.json side by side, the gated metrics whose median
// over seeds moved by more than the seeds' own spread allows (twice the standard error of
// the median, from the interquartile range of both runs' seeds, and at least 1 % of the
// value), the failed-run counts that changed, and the rows only one run has. Ready for a
// pull-request comment (docs/ci.md).
#include <string>
#include <vector>

#include "bench/suite_runner.h"

namespace navbench::bench {

struct MetricChange {
  std::string scenario, estimator, metric;
  double before = 0, after = 0;        // medians over seeds
  double before_p10 = 0, before_p90 = 0, after_p10 = 0, after_p90 = 0;  // the seed spread
  double noise = 0;                    // the smallest change counted (same unit)
  bool better = false;                 // the change improves the metric
};

struct Comparison {
  std::vector<MetricChange> changes;
  std::vector<std::string> only_before, only_after;  // "scenario / estimator" rows one run lacks
  std::vector<std::string> warnings;                 // different plans (seeds, turns)
  std::size_t compared = 0;                          // metric medians compared
};

Comparison compare_results(const SuiteResult& before, const SuiteResult& after);
std::string comparison_text(const Comparison& c, bool markdown);

}  // namespace navbench::bench

#pragma once
// What a change did: two runs' results.json side by side, the gated metrics that moved by
// more than chance allows, the failed-run counts that changed, and the rows only one run has.
// Ready for a pull-request comment (docs/ci.md).
//
// Where both runs scored the same seeds (at least kMinPairedSeeds), a metric has changed when
// the median of its per-seed differences is more than twice that median's standard error
// (from the differences' interquartile range) and at least 1 % of the value: a seed is the
// same board, path and noise in both runs, so the spread between seeds cancels. Otherwise,
// when the median over seeds moved by more than twice the standard error of the two medians
// (from the interquartile range of each run's seeds), and at least 1 %.
#include <string>
#include <vector>

#include "bench/suite_runner.h"

namespace navbench::bench {

struct MetricChange {
  std::string scenario, estimator, metric;
  double before = 0, after = 0;        // medians over seeds
  double before_p10 = 0, before_p90 = 0, after_p10 = 0, after_p90 = 0;  // the seed spread
  double shift = 0;                    // the change tested: the median of the seeds' own changes where paired, else after - before (same unit)
  double noise = 0;                    // the smallest change counted (same unit)
  bool better = false;                 // the change improves the metric
  std::size_t paired_seeds = 0;        // seeds both runs scored, when their differences were tested (0: the medians were)
};

// The fewest seeds both runs must share for their per-seed differences to be tested.
constexpr std::size_t kMinPairedSeeds = 5;

struct Comparison {
  std::vector<MetricChange> changes;
  std::vector<std::string> only_before, only_after;  // "scenario / estimator" rows one run lacks
  std::vector<std::string> warnings;                 // different plans (seeds, turns)
  std::size_t compared = 0;                          // metric medians compared
  std::size_t paired = 0;                            // of which by their seeds' differences
};

Comparison compare_results(const SuiteResult& before, const SuiteResult& after);
std::string comparison_text(const Comparison& c, bool markdown);

}  // namespace navbench::bench

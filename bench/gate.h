#pragma once
// The CI gate. A run regresses when a metric's median over seeds exceeds
//  - the scenario's `expect:` limit for that estimator and metric, or
//  - the baseline (bench/baseline.json) by more than its tolerance:
//    now > baseline * (1 + tolerance_rel) + tolerance_abs_m,
// or when an estimator fails, or an expect: names a metric the run does not produce. The
// baseline holds the error metrics (lower is better); the excursion figures are descriptive.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "bench/suite_runner.h"

namespace navbench::bench {

struct Baseline {
  double tolerance_rel = 0.10;    // allowed relative growth (1)
  double tolerance_abs_m = 0.02;  // allowed absolute growth on top (m)
  int seeds = 0;                  // seeds per scenario the medians were made with
  // "scenario/estimator" -> metric -> median over seeds
  std::map<std::string, std::map<std::string, double>> medians;
};

struct Regression {
  std::string scenario, estimator, metric;
  double reference = 0.0, now = 0.0, allowed = 0.0;
  std::string source;  // "baseline", "expect", or the failure message
};

const std::vector<std::string>& gated_metrics();
// Metrics where higher is better (detection quality): a drop beyond the tolerance regresses,
// and an expect: key "min_NAME" is a lower limit.
bool higher_is_better(const std::string& metric);

std::filesystem::path default_baseline_path();
Baseline read_baseline(const std::filesystem::path& path);
std::string baseline_json(const SuiteResult& result, const Baseline& tolerances);

// Medians over seeds per (scenario, estimator) of every metric.
std::map<std::string, std::map<std::string, double>> medians(const SuiteResult& result);

std::vector<Regression> find_regressions(const SuiteResult& result, const Baseline* baseline);
std::string describe_regressions(const std::vector<Regression>& regressions);

}  // namespace navbench::bench

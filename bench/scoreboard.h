#pragma once
// The scoreboard: one row per scenario and estimator, each metric's median over seeds and,
// with more than one seed, its 90th percentile.
#include <string>

#include "bench/suite_runner.h"

namespace navbench::bench {

std::string scoreboard_markdown(const SuiteResult& result);

// Nearest-rank percentile (0..100) of a non-empty sample.
double percentile(std::vector<double> values, double pct);

}  // namespace navbench::bench

#pragma once
// Runs scenarios x seeds x estimators: each (scenario, seed) is simulated once and every
// estimator runs on that recording. Jobs run in parallel; results are collected by job
// index, so the files are identical whatever the thread count.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/metrics.h"

namespace navbench::bench {

struct SuiteOptions {
  std::vector<std::string> scenarios;
  std::vector<std::string> estimators;
  int seeds = 1;                 // seeds per scenario: scenario seed, seed + 1, ...
  std::filesystem::path out = "results";
  int threads = 0;               // 0: all cores
  bool quiet = false;            // no progress line
};

struct RunResult {
  std::string scenario, estimator;
  std::uint64_t seed = 0;
  Metrics metrics;
  std::string error;  // set when the estimator failed; metrics then empty
  double estimate_s = 0.0;
};

struct JobTiming {
  std::string scenario;
  std::uint64_t seed = 0;
  double physics_s = 0, sensors_s = 0, write_s = 0, estimate_s = 0, score_s = 0;
  long samples = 0;
};

struct SuiteResult {
  std::vector<RunResult> runs;      // scenario-major, then seed, then estimator
  std::vector<JobTiming> timings;
  double wall_s = 0.0;
};

SuiteResult run_suite(const SuiteOptions& options);

// results.json: runs with metrics, nothing that varies between identical runs.
std::string results_json(const SuiteResult& result);
std::string timing_json(const SuiteResult& result, int threads);

}  // namespace navbench::bench

#pragma once
// Runs scenarios x seeds x estimators: each (scenario, seed) job is simulated once and every
// estimator runs on that recording. Jobs run in parallel; results are collected by job
// index, so the files are identical whatever the thread count. --shard K/N keeps the jobs
// whose index is K-1 modulo N; merging the shards' results gives the unsharded file.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bench/external_estimator.h"
#include "bench/metrics.h"

namespace navbench::bench {

// What a run covers; stored in results.json so shards can be merged and checked.
struct RunPlan {
  std::vector<std::string> scenarios;
  std::vector<std::string> estimators;  // built-in names and the external estimator's name
  int seeds = 1;                        // seeds per scenario: scenario seed, seed + 1, ...
  // 0: each scenario's own seed first; else every scenario's seeds are first_seed,
  // first_seed + 1, ...: seeds the estimators were not tuned on, without copying scenarios
  std::uint64_t first_seed = 0;
  // Every scenario turned by this much about its start (deg, counter-clockwise) and, when
  // set, moved to this (latitude, longitude) (deg): the metamorphic check of an estimator,
  // gated against the unturned baseline (scenario_transform.h). Recorded in results.json.
  double turn_deg = 0.0;
  std::optional<std::pair<double, double>> move_to;
};

struct SuiteOptions {
  RunPlan plan;
  std::optional<ExternalEstimator> external;  // scored under its name, like a built-in one
  int shard_index = 1, shard_count = 1;       // this is shard K of N (1-based)
  std::filesystem::path out = "results";
  int threads = 0;    // 0: all cores
  bool quiet = false;  // no progress bar
  // Keep the jobs an interrupted run of the same plan finished (their job.json) and run
  // only the others: the results are those of an uninterrupted run, byte for byte.
  bool resume = false;
};

struct RunResult {
  std::string scenario, estimator;
  std::uint64_t seed = 0;
  Metrics metrics;
  std::string error;  // set when the estimator failed; metrics then empty
  std::string track = "smoothed";  // which of the estimate's tracks: smoothed | causal
  // The name the scoreboard, the gate and the baseline know the run by: the estimator's, with
  // ":causal" for its causal track.
  std::string label() const { return track == "causal" ? estimator + ":causal" : estimator; }
};

struct JobTiming {
  std::string scenario;
  std::uint64_t seed = 0;
  double duration_s = 0;  // simulated time (s)
  double physics_s = 0, sensors_s = 0, write_s = 0, estimate_s = 0, score_s = 0;
  long samples = 0;
};

struct SuiteResult {
  RunPlan plan;
  std::vector<RunResult> runs;  // scenario-major, then seed, then estimator (plan order)
  std::vector<JobTiming> timings;
  double wall_s = 0.0;
  long peak_memory_kb = 0;
};

// Throws Interrupted (bench/interrupt.h) when SIGINT or SIGTERM stopped it: the finished
// jobs' job.json files stay for a resume.
SuiteResult run_suite(const SuiteOptions& options);

// The scenarios' names (as runs and directories carry them) for the plan's entries, which
// may be names or files.
std::vector<std::string> scenario_names(const RunPlan& plan);

// Joins shard results (same plan) into the order an unsharded run gives.
SuiteResult merge_results(const std::vector<SuiteResult>& shards);

// Where the time went, for --timing.
std::string timing_table(const SuiteResult& result);

}  // namespace navbench::bench

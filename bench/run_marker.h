#pragma once
// A run's folder says it is incomplete until its last output is in place: `run` writes
// OUT/run-incomplete.json before the first job (with everything needed to finish the run)
// and removes it after results.json, scoreboard.md, timing.json and report.html are written.
// Outputs of an earlier run in the folder are removed first, so what sits beside the marker
// is never mistaken for a finished run. `navbench run --resume OUT` reads the marker back.
#include <filesystem>
#include <optional>
#include <string>
#include <utility>

#include "bench/external_estimator.h"
#include "bench/suite_runner.h"

namespace navbench::bench {

struct RunMarker {
  RunPlan plan;
  std::optional<ExternalEstimator> external;
  std::pair<int, int> shard{1, 1};  // K of N
  bool check = false, update_baseline = false;
  std::string baseline;   // as given; empty: the default baseline
  std::string real_data;  // as given; empty: no real-data suites after the synthetic one
  std::string disturbance_study;  // a suite: the disturbance study runs after, into OUT/disturbance-study; empty: none
  std::filesystem::path cwd;  // relative scenario files and paths are read from here
};

std::filesystem::path run_marker_path(const std::filesystem::path& out);

// Removes the previous run's outputs and writes the marker.
void begin_run(const std::filesystem::path& out, const RunMarker& marker);
// Removes the marker: the run is complete.
void finish_run(const std::filesystem::path& out);
// The marker of the interrupted run in out; errors name the file and field, or say that the
// run finished or that out holds no run.
RunMarker read_run_marker(const std::filesystem::path& out);

}  // namespace navbench::bench

#pragma once
// What `navbench run` and `navbench merge` write and check after the runs are done:
// results.json, scoreboard.md, timing.json (run only), report.html, and the CI gate.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bench/suite_runner.h"

namespace navbench::bench {

struct OutputOptions {
  std::filesystem::path out;
  bool check = false;             // gate on expect: limits and the baseline; exit code 1 on regressions
  bool update_baseline = false;   // rewrite the baseline from this run's medians
  std::filesystem::path baseline;  // default: bench/baseline.json
  bool timing = false;            // print where the time went
  int threads = 0;
  bool with_timing_file = true;   // merge has no timings
  std::vector<std::string> extra_sections;  // HTML appended to the report (the real-data suites)
};

// Writes the outputs, prints the scoreboard (and the check), returns the exit code.
int write_outputs(const SuiteResult& result, const OutputOptions& options);

}  // namespace navbench::bench

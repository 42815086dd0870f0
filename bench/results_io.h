#pragma once
// What a run writes as JSON and reads back: results.json (the plan and every run's metrics),
// timing.json, and each finished job's job.json (its runs and timing, for --resume).
// nlohmann writes doubles in their shortest round-trip form, so a run read back equals the
// run, and a resumed results.json is the uninterrupted one byte for byte.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "bench/suite_runner.h"

namespace navbench::bench {

nlohmann::ordered_json plan_to_json(const RunPlan& plan);
RunPlan plan_from_json(const nlohmann::ordered_json& plan);

// results.json: the plan and the runs with their metrics; nothing that varies between
// identical runs (wall times go to timing.json).
std::string results_json(const SuiteResult& result);
SuiteResult read_results_json(const std::filesystem::path& path);

std::string timing_json(const SuiteResult& result, int threads);

// A finished job's results, written last in its folder (dir/job.json). It names the plan it
// belongs to: read_job_file gives nothing for a job of another plan, a damaged file (the
// disk filled while it was written) or none, and the job is then run again.
struct FinishedJob {
  std::vector<RunResult> runs;
  JobTiming timing;
};
void write_job_file(const std::filesystem::path& dir, const RunPlan& plan, const std::string& scenario, std::uint64_t seed,
                    const FinishedJob& job);
std::optional<FinishedJob> read_job_file(const std::filesystem::path& dir, const RunPlan& plan, const std::string& scenario,
                                         std::uint64_t seed);

}  // namespace navbench::bench

#include "bench/results_io.h"

#include <fstream>
#include <limits>

#include <nlohmann/json.hpp>

#include "bench/pipeline.h"
#include "common/atomic_file.h"
#include "common/error.h"

namespace navbench::bench {
namespace {

nlohmann::ordered_json run_json(const RunResult& r) {
  nlohmann::ordered_json j = {{"scenario", r.scenario}, {"estimator", r.estimator}, {"seed", r.seed}, {"track", r.track}};
  if (r.error.empty())
    j["metrics"] = metrics_json(r.metrics);  // NaN (undefined metric) is written as null
  else
    j["error"] = r.error;
  return j;
}

RunResult run_from_json(const nlohmann::ordered_json& r) {
  RunResult run{r.at("scenario").get<std::string>(), r.at("estimator").get<std::string>(),
                r.at("seed").get<std::uint64_t>(), {}, r.value("error", std::string()), r.value("track", std::string("smoothed"))};
  if (r.contains("metrics"))
    for (const auto& [name, value] : r.at("metrics").items())
      run.metrics.emplace_back(name, value.is_null() ? std::numeric_limits<double>::quiet_NaN() : value.get<double>());
  return run;
}

nlohmann::ordered_json timing_of_job_json(const JobTiming& t) {
  return {{"scenario", t.scenario}, {"seed", t.seed}, {"samples", t.samples}, {"simulated_s", t.duration_s},
          {"physics_s", t.physics_s}, {"sensors_s", t.sensors_s}, {"write_s", t.write_s},
          {"estimate_s", t.estimate_s}, {"score_s", t.score_s}};
}

JobTiming job_timing_from_json(const nlohmann::ordered_json& j) {
  return {j.at("scenario").get<std::string>(), j.at("seed").get<std::uint64_t>(), j.at("simulated_s").get<double>(),
          j.at("physics_s").get<double>(), j.at("sensors_s").get<double>(), j.at("write_s").get<double>(),
          j.at("estimate_s").get<double>(), j.at("score_s").get<double>(), j.at("samples").get<long>()};
}

}  // namespace

nlohmann::ordered_json plan_to_json(const RunPlan& plan) {
  nlohmann::ordered_json j = {{"scenarios", plan.scenarios}, {"estimators", plan.estimators}, {"seeds", plan.seeds}};
  if (plan.first_seed) j["first_seed"] = plan.first_seed;     // only when set, as the transforms below
  if (plan.turn_deg != 0.0) j["turn_deg"] = plan.turn_deg;  // only when set: untransformed runs' files stay as they were
  if (plan.move_to) j["move_to"] = {plan.move_to->first, plan.move_to->second};
  return j;
}

RunPlan plan_from_json(const nlohmann::ordered_json& plan) {
  RunPlan p;
  p.scenarios = plan.at("scenarios").get<std::vector<std::string>>();
  p.estimators = plan.at("estimators").get<std::vector<std::string>>();
  p.seeds = plan.at("seeds").get<int>();
  p.first_seed = plan.value("first_seed", std::uint64_t{0});
  p.turn_deg = plan.value("turn_deg", 0.0);
  if (plan.contains("move_to")) p.move_to = std::pair{plan.at("move_to").at(0).get<double>(), plan.at("move_to").at(1).get<double>()};
  return p;
}

std::string results_json(const SuiteResult& result) {
  nlohmann::ordered_json runs = nlohmann::ordered_json::array();
  for (const auto& r : result.runs) runs.push_back(run_json(r));
  return nlohmann::ordered_json{{"plan", plan_to_json(result.plan)}, {"runs", runs}}.dump(2) + "\n";
}

SuiteResult read_results_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), 0, "", "cannot open");
  SuiteResult result;
  try {
    const auto j = nlohmann::ordered_json::parse(in);  // ordered: metrics keep their order
    result.plan = plan_from_json(j.at("plan"));
    for (const auto& r : j.at("runs")) result.runs.push_back(run_from_json(r));
  } catch (const nlohmann::ordered_json::exception& e) {
    throw InputError(path.string(), 0, "", std::string("not a navbench results file: ") + e.what());
  }
  return result;
}

std::string timing_json(const SuiteResult& result, int threads) {
  nlohmann::ordered_json jobs = nlohmann::ordered_json::array();
  for (const auto& t : result.timings) jobs.push_back(timing_of_job_json(t));
  return nlohmann::ordered_json{{"wall_s", result.wall_s}, {"threads", threads}, {"peak_memory_kb", result.peak_memory_kb},
                                {"jobs", jobs}}
             .dump(2) + "\n";
}

void write_job_file(const std::filesystem::path& dir, const RunPlan& plan, const std::string& scenario, std::uint64_t seed,
                    const FinishedJob& job) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const auto& r : job.runs) list.push_back(run_json(r));
  const nlohmann::ordered_json j = {{"plan", plan_to_json(plan)}, {"scenario", scenario}, {"seed", seed},
                                    {"runs", list}, {"timing", timing_of_job_json(job.timing)}};
  write_file_atomic(dir / "job.json", j.dump(1) + "\n");
}

std::optional<FinishedJob> read_job_file(const std::filesystem::path& dir, const RunPlan& plan, const std::string& scenario,
                                         std::uint64_t seed) {
  std::ifstream in(dir / "job.json");
  if (!in) return std::nullopt;
  try {
    const auto j = nlohmann::ordered_json::parse(in);
    if (j.at("plan") != plan_to_json(plan) || j.at("scenario") != scenario || j.at("seed") != seed) return std::nullopt;
    FinishedJob job;
    for (const auto& r : j.at("runs")) job.runs.push_back(run_from_json(r));
    job.timing = job_timing_from_json(j.at("timing"));
    return job;
  } catch (const nlohmann::ordered_json::exception&) {
    return std::nullopt;
  }
}

}  // namespace navbench::bench

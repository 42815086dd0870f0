#include "bench/suite_runner.h"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "bench/pipeline.h"
#include "common/error.h"
#include "sim/scenario.h"

namespace navbench::bench {
namespace {

struct Job {
  sim::ScenarioSpec scenario;
  std::uint64_t seed = 0;
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

class Progress {
 public:
  Progress(std::size_t total, bool quiet) : total_(total), enabled_(!quiet && ::isatty(STDERR_FILENO)) {}
  void done(const Job& job) {
    const std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
    if (enabled_) {
      std::fprintf(stderr, "\r[%zu/%zu] %s seed %llu          ", done_, total_, job.scenario.name.c_str(),
                   static_cast<unsigned long long>(job.seed));
      if (done_ == total_) std::fprintf(stderr, "\n");
      std::fflush(stderr);
    }
  }

 private:
  std::mutex mutex_;
  std::size_t total_, done_ = 0;
  bool enabled_;
};

void run_job(const Job& job, const SuiteOptions& options, std::vector<RunResult>& runs, JobTiming& timing) {
  const auto dir = options.out / "runs" / job.scenario.name / fmt::format("seed{}", job.seed);
  const auto recording = dir / "recording";
  const SimulateResult sim = simulate_to_dir(job.scenario, job.seed, recording);
  timing = {job.scenario.name, job.seed, sim.physics_s, sim.sensors_s, sim.write_s, 0, 0, sim.samples};
  for (const auto& name : options.estimators) {
    RunResult run{job.scenario.name, name, job.seed, {}, {}, 0.0};
    try {
      const auto out = dir / name;
      const EstimateResult est = estimate_dir(name, recording, out);
      run.estimate_s = est.wall_s;
      timing.estimate_s += est.wall_s;
      const auto start = std::chrono::steady_clock::now();
      run.metrics = score_dirs(recording, out);
      timing.score_s += seconds_since(start);
    } catch (const std::exception& e) {
      run.error = e.what();
    }
    runs.push_back(std::move(run));
  }
}

}  // namespace

SuiteResult run_suite(const SuiteOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<Job> jobs;
  for (const auto& name : options.scenarios) {
    const sim::ScenarioSpec scenario = sim::load_scenario(name);
    for (int i = 0; i < options.seeds; ++i) jobs.push_back({scenario, scenario.seed + static_cast<std::uint64_t>(i)});
  }
  std::vector<std::vector<RunResult>> runs(jobs.size());
  std::vector<JobTiming> timings(jobs.size());
  std::vector<std::string> failures(jobs.size());
  Progress progress(jobs.size(), options.quiet);
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t j; (j = next++) < jobs.size();) {
      try {
        run_job(jobs[j], options, runs[j], timings[j]);
      } catch (const std::exception& e) {
        failures[j] = fmt::format("{} seed {}: {}", jobs[j].scenario.name, jobs[j].seed, e.what());
      }
      progress.done(jobs[j]);
    }
  };
  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  const auto threads = static_cast<std::size_t>(options.threads > 0 ? static_cast<unsigned>(options.threads) : hardware);
  std::vector<std::thread> pool;
  for (std::size_t t = 0; t < std::min(threads, jobs.size()); ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  for (const auto& f : failures)
    if (!f.empty()) throw std::runtime_error(f);  // a scenario that cannot be simulated is a bench error

  SuiteResult result;
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    for (auto& r : runs[j]) result.runs.push_back(std::move(r));
    result.timings.push_back(timings[j]);
  }
  result.wall_s = seconds_since(start);
  return result;
}

std::string results_json(const SuiteResult& result) {
  nlohmann::ordered_json runs = nlohmann::ordered_json::array();
  for (const auto& r : result.runs) {
    nlohmann::ordered_json j = {{"scenario", r.scenario}, {"estimator", r.estimator}, {"seed", r.seed}, {"track", "offline"}};
    if (r.error.empty())
      j["metrics"] = metrics_json(r.metrics);
    else
      j["error"] = r.error;
    runs.push_back(std::move(j));
  }
  return nlohmann::ordered_json{{"runs", runs}}.dump(2) + "\n";
}

std::string timing_json(const SuiteResult& result, int threads) {
  nlohmann::ordered_json jobs = nlohmann::ordered_json::array();
  for (const auto& t : result.timings)
    jobs.push_back({{"scenario", t.scenario}, {"seed", t.seed}, {"samples", t.samples}, {"physics_s", t.physics_s},
                    {"sensors_s", t.sensors_s}, {"write_s", t.write_s}, {"estimate_s", t.estimate_s}, {"score_s", t.score_s}});
  return nlohmann::ordered_json{{"wall_s", result.wall_s}, {"threads", threads}, {"jobs", jobs}}.dump(2) + "\n";
}

}  // namespace navbench::bench

#include "bench/suite_runner.h"

#include <algorithm>
#include <cctype>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <mutex>
#include <set>
#include <thread>
#include <tuple>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <tbb/global_control.h>
#include <sys/resource.h>
#include <unistd.h>

#include "bench/interrupt.h"
#include "bench/pipeline.h"
#include "bench/progress_bar.h"
#include "bench/results_io.h"
#include "bench/stopwatch.h"
#include "common/atomic_file.h"
#include "bench/scenario_transform.h"
#include "common/error.h"
#include "bench/scenario.h"

namespace navbench::bench {
namespace {

struct SuiteJob {
  bench::Scenario scenario;
  std::uint64_t seed = 0;
};

std::filesystem::path job_dir(const SuiteOptions& options, const SuiteJob& job) {
  return options.out / "runs" / job.scenario.name / fmt::format("seed{}", job.seed);
}

void run_job(const SuiteJob& job, const SuiteOptions& options, std::vector<RunResult>& runs, JobTiming& timing) {
  const auto dir = job_dir(options, job);
  const auto [recording, answer] = simulation_dirs(dir);
  const SimulateResult sim = simulate_to_dir(job.scenario, job.seed, dir);
  timing = {job.scenario.name, job.seed, job.scenario.duration_s, sim.physics_s, sim.sensors_s, sim.write_s, 0, 0, sim.samples};
  std::optional<LoadedAnswer> loaded;  // the answer folder, read at the first estimate scored
  for (const auto& name : options.plan.estimators) {
    throw_if_interrupted();
    RunResult run{job.scenario.name, name, job.seed, {}, {}};
    std::vector<TrackScore> scores;
    try {
      const auto out = dir / name;
      auto start = std::chrono::steady_clock::now();
      if (options.external && name == options.external->name)
        run_external_estimator(*options.external, recording, out);
      else
        estimate_dir(name, recording, out);
      timing.estimate_s += seconds_since(start);
      start = std::chrono::steady_clock::now();
      if (!loaded) loaded = load_answer(answer);  // once per recording, for every estimator
      scores = score_estimate(answer, out, &*loaded);
      timing.score_s += seconds_since(start);
    } catch (const Interrupted&) {
      throw;  // the run stops; not the estimator's failure
    } catch (const std::exception& e) {
      run.error = e.what();
    }
    if (scores.empty()) {
      runs.push_back(std::move(run));
      continue;
    }
    for (auto& score : scores) {  // one result per track, the primary first
      RunResult scored = run;
      scored.track = estimator::track_kind_name(score.kind);
      scored.metrics = std::move(score.metrics);
      runs.push_back(std::move(scored));
    }
  }
  write_job_file(dir, options.plan, job.scenario.name, job.seed, {runs, timing});  // last: the job is done
}

// The job's results when an earlier, interrupted run of the same plan finished it.
bool read_finished_job(const SuiteOptions& options, const SuiteJob& job, std::vector<RunResult>& runs, JobTiming& timing) {
  auto finished = read_job_file(job_dir(options, job), options.plan, job.scenario.name, job.seed);
  if (!finished) return false;
  runs = std::move(finished->runs);
  timing = finished->timing;
  return true;
}

// A name that becomes a folder of the run: letters, digits, '.', '_', '-', not "." or "..".
bool safe_path_component(const std::string& name) {
  if (name.empty() || name == "." || name == "..") return false;
  return std::all_of(name.begin(), name.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-'; });
}

// Runs are kept and scored by scenario and estimator name: both must be unique in the plan
// and safe as folder names (a name like ../../x would write outside --out).
void check_plan_names(const RunPlan& plan, const std::vector<bench::Scenario>& scenarios) {
  std::map<std::string, std::string> scenario_files;
  for (const auto& s : scenarios) {
    if (!safe_path_component(s.name))
      throw InputError(s.file, 0, "name", "'" + s.name + "' cannot name the run's folder (letters, digits, '.', '_', '-')");
    if (const auto [it, fresh] = scenario_files.emplace(s.name, s.file); !fresh)
      throw InputError(s.file, 0, "name", fmt::format("scenario '{}' is in the plan twice (also {}): runs are kept by name", s.name, it->second));
  }
  std::set<std::string> estimators;
  for (const auto& e : plan.estimators) {
    if (!safe_path_component(e))
      throw InputError(fmt::format("estimator name '{}' cannot name the run's folder (letters, digits, '.', '_', '-')", e));
    if (!estimators.insert(e).second)
      throw InputError(fmt::format("estimator '{}' is in the plan twice (an external --estimator-name must differ from the built-in ones)", e));
  }
}

std::vector<SuiteJob> plan_jobs(const RunPlan& plan) {
  std::vector<SuiteJob> jobs;
  std::vector<bench::Scenario> loaded;
  for (const auto& name : plan.scenarios) loaded.push_back(bench::load_scenario(name));
  check_plan_names(plan, loaded);
  for (bench::Scenario scenario : loaded) {
    if (plan.move_to) scenario = moved(std::move(scenario), plan.move_to->first, plan.move_to->second);
    if (plan.turn_deg != 0.0) scenario = turned(std::move(scenario), plan.turn_deg);
    const std::uint64_t first = plan.first_seed ? plan.first_seed : scenario.seed;
    for (int i = 0; i < plan.seeds; ++i) jobs.push_back({scenario, first + static_cast<std::uint64_t>(i)});
  }
  return jobs;
}

long peak_memory_kb() {
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

}  // namespace

std::vector<std::string> scenario_names(const RunPlan& plan) {
  std::vector<std::string> names;
  for (const auto& entry : plan.scenarios) names.push_back(bench::load_scenario(entry).name);
  return names;
}

SuiteResult run_suite(const SuiteOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (options.shard_count < 1 || options.shard_index < 1 || options.shard_index > options.shard_count)
    throw InputError(fmt::format("shard {}/{} does not exist", options.shard_index, options.shard_count));
  std::vector<SuiteJob> jobs;
  const std::vector<SuiteJob> all = plan_jobs(options.plan);
  for (std::size_t j = 0; j < all.size(); ++j)
    if (static_cast<int>(j % static_cast<std::size_t>(options.shard_count)) == options.shard_index - 1) jobs.push_back(all[j]);

  std::vector<std::vector<RunResult>> runs(jobs.size());
  std::vector<JobTiming> timings(jobs.size());
  std::vector<std::string> failures(jobs.size());
  std::vector<char> finished(jobs.size(), 0);
  if (std::filesystem::exists(options.out)) remove_stale_temporaries(options.out);  // a killed run's debris
  ProgressBar progress(jobs.size(), options.quiet);
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t j; !interrupt_requested() && (j = next++) < jobs.size();) {
      try {
        if (!(options.resume && read_finished_job(options, jobs[j], runs[j], timings[j])))
          run_job(jobs[j], options, runs[j], timings[j]);
        finished[j] = 1;
      } catch (const Interrupted&) {
        break;
      } catch (const std::exception& e) {
        failures[j] = fmt::format("{} seed {}: {}", jobs[j].scenario.name, jobs[j].seed, e.what());
      }
      progress.done(fmt::format("{} seed {}", jobs[j].scenario.name, jobs[j].seed));
    }
  };
  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  const auto threads = static_cast<std::size_t>(options.threads > 0 ? static_cast<unsigned>(options.threads) : hardware);
  // the estimators' passes over long recordings run on TBB's threads: --threads bounds them
  // too (the numbers do not change with it; only the machine's share does)
  const tbb::global_control tbb_threads(tbb::global_control::max_allowed_parallelism, threads);
  std::vector<std::thread> pool;
  for (std::size_t t = 0; t < std::min(threads, jobs.size()); ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (interrupt_requested()) {
    const auto done = std::count(finished.begin(), finished.end(), 1);
    throw Interrupted(fmt::format("{} of {} jobs finished and kept in {}", done, jobs.size(), options.out.string()));
  }
  for (const auto& f : failures)
    if (!f.empty()) throw std::runtime_error(f);  // a scenario that cannot be simulated is a bench error

  SuiteResult result;
  result.plan = options.plan;
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    for (auto& r : runs[j]) result.runs.push_back(std::move(r));
    result.timings.push_back(timings[j]);
  }
  result.wall_s = seconds_since(start);
  result.peak_memory_kb = peak_memory_kb();
  return result;
}

SuiteResult merge_results(const std::vector<SuiteResult>& shards) {
  if (shards.empty()) throw InputError("merge: no results to merge");
  const RunPlan& plan = shards.front().plan;
  auto same_plan = [&](const RunPlan& p) {
    return p.scenarios == plan.scenarios && p.estimators == plan.estimators && p.seeds == plan.seeds &&
           p.first_seed == plan.first_seed && p.turn_deg == plan.turn_deg && p.move_to == plan.move_to;
  };
  std::map<std::tuple<std::size_t, std::uint64_t, std::size_t, std::string>, RunResult> ordered;
  auto index_of = [](const std::vector<std::string>& list, const std::string& name) {
    return static_cast<std::size_t>(std::find(list.begin(), list.end(), name) - list.begin());
  };
  const std::vector<std::string> names = scenario_names(plan);
  for (const auto& shard : shards) {
    if (!same_plan(shard.plan)) throw InputError("merge: the results come from different plans (scenarios, estimators, seeds)");
    for (const auto& r : shard.runs) {
      // a smoothed track (key "") sorts before the causal one beside it
      const auto key = std::make_tuple(index_of(names, r.scenario), r.seed, index_of(plan.estimators, r.estimator),
                                       r.track == "smoothed" ? std::string() : r.track);
      if (!ordered.emplace(key, r).second)
        throw InputError(fmt::format("merge: {} / {} / seed {} appears in two shards", r.scenario, r.label(), r.seed));
    }
  }
  // every scenario x seed x estimator of the plan must be there: merging some of the shards
  // would otherwise write a smaller run that looks whole
  std::map<std::pair<std::size_t, std::size_t>, std::set<std::uint64_t>> seeds_of;  // (scenario, estimator) -> seeds
  for (const auto& [key, run] : ordered) seeds_of[{std::get<0>(key), std::get<2>(key)}].insert(run.seed);
  std::size_t missing = 0;
  std::string example;
  for (std::size_t sc = 0; sc < names.size(); ++sc)
    for (std::size_t e = 0; e < plan.estimators.size(); ++e) {
      const std::size_t have = seeds_of.count({sc, e}) ? seeds_of[{sc, e}].size() : 0;
      if (have < static_cast<std::size_t>(plan.seeds)) {
        missing += static_cast<std::size_t>(plan.seeds) - have;
        if (example.empty()) example = fmt::format("{} / {} has {} of {} seeds", names[sc], plan.estimators[e], have, plan.seeds);
      }
    }
  if (missing > 0)
    throw InputError(fmt::format("merge: {} of the plan's {} runs are missing ({}): give every shard's results", missing,
                                 names.size() * plan.estimators.size() * static_cast<std::size_t>(plan.seeds), example));
  SuiteResult merged;
  merged.plan = plan;
  for (auto& [key, run] : ordered) merged.runs.push_back(run);
  return merged;
}

std::string timing_table(const SuiteResult& result) {
  JobTiming total;
  for (const auto& t : result.timings) {
    total.duration_s += t.duration_s;
    total.physics_s += t.physics_s;
    total.sensors_s += t.sensors_s;
    total.write_s += t.write_s;
    total.estimate_s += t.estimate_s;
    total.score_s += t.score_s;
    total.samples += t.samples;
  }
  const double busy = total.physics_s + total.sensors_s + total.write_s + total.estimate_s + total.score_s;
  auto row = [&](const char* stage, double s) {
    return fmt::format("| {} | {:.3f} | {:.1f} % |\n", stage, s, busy > 0 ? 100.0 * s / busy : 0.0);
  };
  std::string t = "| stage | thread time (s) | share |\n|---|---:|---:|\n";
  t += row("physics (MuJoCo)", total.physics_s) + row("sensor model", total.sensors_s) + row("writing files", total.write_s) +
       row("estimators", total.estimate_s) + row("scoring", total.score_s);
  t += fmt::format("\n{} jobs, {:.0f} s simulated, {} board samples; wall {:.2f} s ({:.0f} x real time), peak memory {:.1f} MB\n",
                   result.timings.size(), total.duration_s, total.samples, result.wall_s,
                   result.wall_s > 0 ? total.duration_s / result.wall_s : 0.0, static_cast<double>(result.peak_memory_kb) / 1024.0);
  return t;
}

}  // namespace navbench::bench

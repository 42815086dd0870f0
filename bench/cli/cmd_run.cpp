#include <csignal>
#include <iostream>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>
#include <utility>

#include <fmt/format.h>

#include "bench/cli/commands.h"
#include "common/data_paths.h"
#include "common/error.h"
#include "bench/disturbance_study.h"
#include "bench/disturbance_study_report.h"
#include "bench/gate.h"
#include "bench/interrupt.h"
#include "bench/results_io.h"
#include "bench/run_marker.h"
#include "bench/outputs.h"
#include "bench/suite_runner.h"
#include "estimator/registry.h"
#include "bench/scenario.h"
#include "bench/realdata/real_suite.h"

namespace navbench::cli {
namespace {

std::pair<int, int> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  try {
    if (slash != std::string::npos) {
      const int k = std::stoi(text.substr(0, slash)), n = std::stoi(text.substr(slash + 1));
      if (n >= 1 && k >= 1 && k <= n) return {k, n};
    }
  } catch (const std::exception&) {
  }
  throw CLI::ValidationError("--shard", "expected K/N with 1 <= K <= N, got '" + text + "'");
}

std::filesystem::path default_real_data() { return project_root().parent_path() / "shared" / "data"; }

template <class Options>
realdata::RealSuiteResult run_real_suite_into(const Options& opt, const std::string& suite, const std::filesystem::path& out) {
  realdata::RealSuiteOptions ro;
  ro.data_dir = opt.real_data.empty() ? default_real_data() : std::filesystem::path(opt.real_data);
  ro.out = out;
  ro.threads = opt.threads;
  ro.quiet = opt.quiet;
  if (!opt.estimators.empty()) ro.estimators = split_list(opt.estimators);
  auto result = realdata::run_real_suite(suite, ro);
  realdata::write_real_outputs(result, out);
  return result;
}

// --suite broad|xio: the real recordings alone; --check fails when a self-check fails.
template <class Options>
int run_real_data_suite(const Options& opt, const std::string& suite) {
  const auto result = run_real_suite_into(opt, suite, opt.out);
  std::cout << realdata::real_suite_table(result, true);
  std::cout << fmt::format("\nresults: {}, table: {}, report: {}\n", (std::filesystem::path(opt.out) / "results.json").string(),
                           (std::filesystem::path(opt.out) / "table.md").string(), (std::filesystem::path(opt.out) / "report.html").string());
  return opt.check && !result.problems.empty() ? 1 : 0;
}

constexpr const char* kStudyFolder = "disturbance-study";

// The disturbance study after a run (--disturbance-study SUITE): the run's seeds, threads and
// real data (BROAD's disturbed trials), into OUT/disturbance-study.
nlohmann::ordered_json run_disturbance_study_into(const bench::RunMarker& run, const bench::SuiteOptions& so) {
  bench::DisturbanceStudyOptions o;
  o.suite = run.disturbance_study;
  o.seeds = run.plan.seeds;
  o.first_seed = run.plan.first_seed;
  o.turn_deg = run.plan.turn_deg;
  o.move_to = run.plan.move_to;
  o.real_data = run.real_data;
  o.out = so.out / kStudyFolder;
  o.threads = so.threads;
  o.quiet = so.quiet;
  return bench::run_disturbance_study(o);
}

std::string read_text_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Runs the plan into out (marked incomplete until its last output is in place), then the
// real-data suites and the disturbance study when asked; SIGINT/SIGTERM stop it with the finished jobs kept.
template <class Options>
int execute_run(const bench::RunMarker& run, const std::filesystem::path& out, const Options& opt, bool resuming) {
  bench::SuiteOptions so;
  so.plan = run.plan;
  so.external = run.external;
  so.out = out;
  so.threads = opt.threads;
  so.quiet = opt.quiet;
  so.shard_index = run.shard.first;
  so.shard_count = run.shard.second;
  so.resume = resuming;
  bench::install_interrupt_handlers();
  if (!resuming) bench::begin_run(out, run);
  try {
    const auto result = bench::run_suite(so);
    std::vector<realdata::RealSuiteResult> real;
    Options with_real = opt;
    with_real.real_data = run.real_data;
    if (!run.real_data.empty())
      for (const auto& suite_name : realdata::real_suites()) {
        bench::throw_if_interrupted();
        real.push_back(run_real_suite_into(with_real, suite_name, so.out / suite_name));
      }
    bench::throw_if_interrupted();
    bench::OutputOptions oo{so.out, run.check, run.update_baseline, run.baseline, opt.timing, so.threads, true, {}};
    for (const auto& r : real) oo.extra_sections.push_back(realdata::real_report_page(r));
    std::optional<nlohmann::ordered_json> study;
    if (!run.disturbance_study.empty()) {
      bench::throw_if_interrupted();
      study = run_disturbance_study_into(run, so);
      oo.extra_sections.push_back(bench::disturbance_study_html(*study, read_text_file(so.out / kStudyFolder / "study.svg")));
    }
    int code = bench::write_outputs(result, oo);
    bench::finish_run(out);
    for (const auto& r : real) {
      std::cout << realdata::real_suite_table(r, true);
      if (run.check && !r.problems.empty()) code = 1;
    }
    if (study)
      std::cout << fmt::format("\ndisturbance study: {}\ntables: {}, report: {}\n", bench::disturbance_study_winner_line(*study),
                               (so.out / kStudyFolder / "study.md").string(), (so.out / kStudyFolder / "report.html").string());
    return code;
  } catch (const bench::Interrupted& e) {
    std::cerr << fmt::format("\nnavbench: interrupted ({}): {}.\nThe run is incomplete ({}); complete it with:\n  navbench run --resume {}\n",
                             bench::interrupt_signal() == SIGTERM ? "SIGTERM" : "SIGINT", e.what(),
                             bench::run_marker_path(out).string(), out.string());
    return 128 + (bench::interrupt_signal() > 0 ? bench::interrupt_signal() : SIGINT);
  }
}

// --resume OUT: the plan and options from OUT's marker, read from the folder the run started in.
template <class Options>
int resume_run(const Options& opt) {
  const auto out = std::filesystem::absolute(opt.resume);
  const bench::RunMarker run = bench::read_run_marker(out);
  std::error_code ec;
  std::filesystem::current_path(run.cwd, ec);
  if (ec)
    throw InputError(bench::run_marker_path(out).string(), 0, "cwd",
                     fmt::format("the run started in {}, which cannot be entered: {}", run.cwd.string(), ec.message()));
  return execute_run(run, out, opt, true);
}

}  // namespace

void add_run(CLI::App& app, Action& action) {
  struct Options {
    std::string suite, scenarios, estimators, out = "results", shard, estimator_cmd, estimator_name = "external", baseline;
    int seeds = 1, threads = 0;
    std::uint64_t first_seed = 0;
    double turn_deg = 0.0;
    std::string move_to, real_data, resume, disturbance_study;
    double estimator_timeout_s = 300;
    bool quiet = false, check = false, update_baseline = false, timing = false, seeds_mismatch_ok = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("run", "Simulate, estimate and score scenarios x seeds x estimators; write results.json, "
                                            "scoreboard.md, timing.json, report.html");
  auto* suite = sub->add_option("--suite", opt->suite,
                                "suite name (scenarios/suites/NAME.yaml) or file (default: standard); the real-data suites: broad, xio");
  sub->add_option("--real-data", opt->real_data,
                  "folder of the real recordings (holds broad/ and xio-gait/): the data of --suite broad|xio (default: ../shared/data "
                  "beside the source tree); with a synthetic suite, both real suites run after it into OUT/broad and OUT/xio and "
                  "join the report");
  auto* scenarios = sub->add_option("--scenarios", opt->scenarios, "comma-separated scenario names (instead of --suite)")->excludes(suite);
  sub->add_option("--estimators", opt->estimators, "comma-separated built-in estimators (default: the default estimators)");
  sub->add_option("--estimator-cmd", opt->estimator_cmd, "also score an external program: 'PROGRAM {in} {out}'");
  sub->add_option("--estimator-name", opt->estimator_name, "scoreboard name of the external program");
  sub->add_option("--estimator-timeout", opt->estimator_timeout_s, "time limit of the external program per run (s)")
      ->check(positive_number());
  auto* seeds = sub->add_option("--seeds", opt->seeds, "seeds per scenario (with --check: the baseline's count unless given)")
                    ->check(CLI::Range(1, 100000));
  sub->add_option("--first-seed", opt->first_seed,
                  "every scenario's first seed (default: its own, 1 in the shipped scenarios), e.g. 1001 for seeds the estimators "
                  "were not tuned on; the disturbance study (--disturbance-study) takes it too")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1} << 62));
  sub->add_flag("--seeds-mismatch-ok", opt->seeds_mismatch_ok,
                "with --check, gate even when --seeds differs from the baseline's seed count (medians over other seeds differ by chance)");
  sub->add_option("--threads", opt->threads, "worker threads, and the most threads an estimator's pass uses (default: all cores)")->check(CLI::Range(0, 1024));
  sub->add_option("--shard", opt->shard, "run only shard K of N (K/N), for job arrays; join with navbench merge");
  sub->add_option("--out", opt->out, "output directory");
  sub->add_flag("--check", opt->check, "gate: exit 1 when a metric regresses against expect: limits or the baseline");
  sub->add_flag("--update-baseline", opt->update_baseline, "rewrite the baseline from this run");
  sub->add_option("--baseline", opt->baseline, "baseline file (default: bench/baseline.json)");
  sub->add_flag("--timing", opt->timing, "print where the time went");
  sub->add_flag("--quiet", opt->quiet, "no progress bar");
  sub->add_option("--turn-deg", opt->turn_deg,
                  "turn every scenario by this much about its start (deg, counter-clockwise): with --check, an estimator must "
                  "score as it does unturned")
      ->check(CLI::Range(-360.0, 360.0));
  sub->add_option("--move-to", opt->move_to, "move every scenario's origin to LAT,LON (deg), e.g. 60.17,24.94");
  sub->add_option("--disturbance-study", opt->disturbance_study,
                  "after the run, the magnetic-disturbance study on this suite (e.g. disturbance) with the run's seeds and real "
                  "data, into OUT/disturbance-study; its tables and plot join the report");
  auto* resume = sub->add_option("--resume", opt->resume,
                                 "complete the interrupted run in this folder (its plan and options come from the folder's "
                                 "run-incomplete.json; finished jobs are kept)")
                     ->excludes(suite)
                     ->excludes(scenarios);
  for (const char* plan_option : {"--estimators", "--estimator-cmd", "--estimator-name", "--estimator-timeout", "--seeds", "--first-seed", "--shard",
                                  "--out", "--check", "--update-baseline", "--baseline", "--turn-deg", "--move-to", "--real-data",
                                  "--seeds-mismatch-ok", "--disturbance-study"})
    resume->excludes(sub->get_option(plan_option));
  sub->callback([opt, &action, scenarios, seeds, resume] {
    if (resume->count() > 0) {
      action = [opt] { return resume_run(*opt); };
      return;
    }
    const auto [shard_k, shard_n] = opt->shard.empty() ? std::pair{1, 1} : parse_shard(opt->shard);
    const std::optional<std::pair<double, double>> move_to =
        opt->move_to.empty() ? std::nullopt : std::optional(parse_lat_lon(opt->move_to));
    const bool scenarios_given = scenarios->count() > 0, seeds_given = seeds->count() > 0;
    action = [opt, shard_k = shard_k, shard_n = shard_n, move_to, scenarios_given, seeds_given] {
      if (realdata::is_real_suite(opt->suite)) return run_real_data_suite(*opt, opt->suite);
      bench::RunMarker run;
      if (scenarios_given && split_list(opt->scenarios).empty())
        throw InputError("--scenarios names no scenario (give NAME[,NAME...], or --suite)");
      run.plan.scenarios = scenarios_given ? split_list(opt->scenarios) : bench::load_suite(opt->suite.empty() ? "standard" : opt->suite);
      const bool builtin_default = opt->estimators.empty() && opt->estimator_cmd.empty();
      run.plan.estimators = builtin_default ? estimator::default_estimators() : split_list(opt->estimators);
      for (const auto& e : run.plan.estimators) estimator::make_estimator(e);  // unknown names fail before any work
      if (!opt->estimator_cmd.empty()) {
        for (const auto& builtin : estimator::list_estimators())
          if (builtin.name == opt->estimator_name)
            throw InputError("--estimator-name '" + opt->estimator_name +
                             "' is a built-in estimator's name: the external program's results would pass for its");
        run.external = bench::ExternalEstimator{opt->estimator_name, opt->estimator_cmd, opt->estimator_timeout_s};
        run.plan.estimators.push_back(opt->estimator_name);
      }
      for (const auto& s : run.plan.scenarios) bench::load_scenario(s);  // bad scenario files fail before any work
      run.plan.seeds = opt->seeds;
      if (opt->check && !opt->update_baseline) {
        // the baseline is read before any work: a bad file, or medians over another number
        // of seeds (which differ by chance), is said at once, not after the whole run
        const auto path = opt->baseline.empty() ? bench::default_baseline_path() : std::filesystem::path(opt->baseline);
        const bench::Baseline baseline = bench::read_baseline(path);
        if (!seeds_given && baseline.seeds > 0) run.plan.seeds = baseline.seeds;
        if (seeds_given && baseline.seeds > 0 && baseline.seeds != opt->seeds && !opt->seeds_mismatch_ok)
          throw InputError(path.string(), 0, "seeds",
                           fmt::format("the baseline's medians are over {} seeds and --seeds is {}: medians over another number "
                                       "of seeds differ by chance. Leave --seeds out (the baseline's count is used), give --seeds {}, "
                                       "or --seeds-mismatch-ok to gate anyway",
                                       baseline.seeds, opt->seeds, baseline.seeds));
      }
      if (opt->first_seed && opt->update_baseline)
        throw InputError("--first-seed with --update-baseline: the baseline holds the scenarios' own seeds, which --check runs");
      if (opt->first_seed && opt->check && !opt->seeds_mismatch_ok)
        throw InputError(fmt::format("--first-seed {} with --check: the baseline's medians are over the scenarios' own seeds, and medians "
                                     "over other seeds differ by chance. Add --seeds-mismatch-ok to gate anyway",
                                     opt->first_seed));
      run.plan.first_seed = opt->first_seed;
      run.plan.turn_deg = opt->turn_deg;
      run.plan.move_to = move_to;
      run.shard = {shard_k, shard_n};
      run.check = opt->check;
      run.update_baseline = opt->update_baseline;
      run.baseline = opt->baseline;
      run.real_data = opt->real_data;
      run.disturbance_study = opt->disturbance_study;
      if (!run.disturbance_study.empty()) bench::load_suite(run.disturbance_study);  // a bad suite fails before any work
      run.cwd = std::filesystem::current_path();
      return execute_run(run, opt->out, *opt, false);
    };
  });
}

void add_merge(CLI::App& app, Action& action) {
  struct Options {
    std::vector<std::string> inputs;
    std::string out, baseline;
    bool check = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("merge", "Join the results.json of shards (--shard K/N) into one, as an unsharded run writes it");
  sub->add_option("inputs", opt->inputs, "shard output directories or results.json files")->required()->check(CLI::ExistingPath);
  sub->add_option("--out", opt->out, "output directory")->required();
  sub->add_flag("--check", opt->check, "gate the merged results (exit 1 on regressions)");
  sub->add_option("--baseline", opt->baseline, "baseline file (default: bench/baseline.json)");
  sub->callback([opt, &action] {
    action = [opt] {
      std::vector<bench::SuiteResult> shards;
      for (const auto& input : opt->inputs) {
        const std::filesystem::path p(input);
        shards.push_back(bench::read_results_json(std::filesystem::is_directory(p) ? p / "results.json" : p));
      }
      return bench::write_outputs(bench::merge_results(shards), {opt->out, opt->check, false, opt->baseline, false, 0, false, {}});
    };
  });
}

}  // namespace navbench::cli

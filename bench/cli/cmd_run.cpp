#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "bench/cli/commands.h"
#include "bench/scoreboard.h"
#include "bench/suite_runner.h"
#include "common/atomic_file.h"
#include "estimator/registry.h"
#include "sim/scenario.h"

namespace navbench::cli {

void add_run(CLI::App& app, Action& action) {
  struct Options {
    std::string suite, scenarios, estimators, out = "results";
    int seeds = 1, threads = 0;
    bool quiet = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("run", "Simulate, estimate and score scenarios x estimators x seeds; write results.json, scoreboard.md");
  auto* suite = sub->add_option("--suite", opt->suite, "suite name (scenarios/suites/NAME.yaml) or file");
  sub->add_option("--scenarios", opt->scenarios, "comma-separated scenario names (instead of --suite)")->excludes(suite);
  sub->add_option("--estimators", opt->estimators, "comma-separated estimator names (default: the default estimators)");
  sub->add_option("--seeds", opt->seeds, "seeds per scenario")->check(CLI::Range(1, 100000));
  sub->add_option("--threads", opt->threads, "worker threads (default: all cores)")->check(CLI::Range(0, 1024));
  sub->add_option("--out", opt->out, "output directory");
  sub->add_flag("--quiet", opt->quiet, "no progress line");
  sub->callback([opt, &action] {
    action = [opt] {
      bench::SuiteOptions so;
      so.scenarios = !opt->scenarios.empty() ? split_list(opt->scenarios) : sim::load_suite(opt->suite.empty() ? "standard" : opt->suite);
      so.estimators = !opt->estimators.empty() ? split_list(opt->estimators) : estimator::default_estimators();
      for (const auto& e : so.estimators) estimator::make_estimator(e);  // unknown names fail before any work
      so.seeds = opt->seeds;
      so.out = opt->out;
      so.threads = opt->threads;
      so.quiet = opt->quiet;
      const auto result = bench::run_suite(so);
      const std::string board = bench::scoreboard_markdown(result);
      write_file_atomic(so.out / "results.json", bench::results_json(result));
      write_file_atomic(so.out / "scoreboard.md", "# navbench scoreboard\n\n" + board + "\n");
      write_file_atomic(so.out / "timing.json", bench::timing_json(result, so.threads));
      std::cout << board << "\n"
                << fmt::format("\n{} runs in {:.2f} s; results: {}/results.json, scoreboard: {}/scoreboard.md\n",
                               result.runs.size(), result.wall_s, so.out.string(), so.out.string());
      return 0;
    };
  });
}

}  // namespace navbench::cli

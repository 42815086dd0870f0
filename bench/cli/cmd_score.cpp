#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "bench/cli/commands.h"
#include "bench/pipeline.h"
#include "common/atomic_file.h"

namespace navbench::cli {

void add_score(CLI::App& app, Action& action) {
  struct Options {
    std::string in, estimate, json;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("score", "Score an estimate against the recording's truth");
  sub->add_option("--in", opt->in, "a simulation's output, or its answer/ folder (truth.csv, meta.json)")->required();
  sub->add_option("--estimate", opt->estimate, "estimate directory (estimate.csv or estimate.tum)")->required();
  sub->add_option("--json", opt->json, "also write the metrics to this JSON file");
  sub->callback([opt, &action] {
    action = [opt] {
      const auto metrics = bench::score_dirs(bench::resolve_answer_dir(opt->in), opt->estimate);
      for (const auto& [name, value] : metrics) std::cout << fmt::format("{:<26} {:.4f}\n", name, value);
      if (!opt->json.empty()) write_file_atomic(opt->json, bench::metrics_json(metrics).dump(2) + "\n");
      return 0;
    };
  });
}

}  // namespace navbench::cli

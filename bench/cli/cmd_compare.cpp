#include <filesystem>
#include <iostream>
#include <memory>

#include "bench/cli/commands.h"
#include "bench/compare.h"
#include "bench/results_io.h"

namespace navbench::cli {

void add_compare(CLI::App& app, Action& action) {
  struct Options {
    std::string before, after;
    bool markdown = false, fail_on_worse = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("compare", "What a change did: the metrics that moved beyond chance between two runs (results.json "
                                                "or their folders), seed by seed where both scored the same seeds");
  sub->add_option("before", opt->before, "the run before the change: its folder or results.json")->required()->check(CLI::ExistingPath);
  sub->add_option("after", opt->after, "the run after the change")->required()->check(CLI::ExistingPath);
  sub->add_flag("--markdown", opt->markdown, "print Markdown, for a pull-request comment");
  sub->add_flag("--fail-on-worse", opt->fail_on_worse, "exit 1 when any metric changed for the worse");
  sub->callback([opt, &action] {
    action = [opt] {
      auto read = [](const std::filesystem::path& p) {
        return bench::read_results_json(std::filesystem::is_directory(p) ? p / "results.json" : p);
      };
      const bench::Comparison c = bench::compare_results(read(opt->before), read(opt->after));
      std::cout << bench::comparison_text(c, opt->markdown);
      const bool worse = std::any_of(c.changes.begin(), c.changes.end(), [](const auto& m) { return !m.better; });
      return opt->fail_on_worse && worse ? 1 : 0;
    };
  });
}

}  // namespace navbench::cli

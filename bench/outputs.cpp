#include "bench/outputs.h"

#include <iostream>
#include <optional>

#include <fmt/format.h>

#include "bench/gate.h"
#include "bench/headline.h"
#include "bench/report.h"
#include "bench/results_io.h"
#include "bench/scoreboard.h"
#include "common/atomic_file.h"

namespace navbench::bench {

int write_outputs(const SuiteResult& result, const OutputOptions& o) {
  const std::string board = scoreboard_markdown(result);
  write_file_atomic(o.out / "results.json", results_json(result));
  const auto baseline_path = o.baseline.empty() ? default_baseline_path() : o.baseline;
  if (o.update_baseline)
    write_file_atomic(baseline_path, baseline_json(result, std::filesystem::exists(baseline_path) ? read_baseline(baseline_path) : Baseline{}));
  // the gate's verdict before the report, which shows it first
  std::optional<std::vector<Regression>> regressions;
  std::optional<Baseline> baseline;
  if (o.check) {
    baseline = read_baseline(baseline_path);
    regressions = find_regressions(result, &*baseline);
  }
  write_file_atomic(o.out / "scoreboard.md", "# navbench scoreboard\n\n" + board + "\n");
  if (o.with_timing_file) write_file_atomic(o.out / "timing.json", timing_json(result, o.threads));
  write_file_atomic(o.out / "report.html", report_html(result, o.out, o.extra_sections, regressions));
  std::cout << headline_text(headline_rows(result));
  if (o.timing) std::cout << "\n" << timing_table(result);
  std::cout << fmt::format("\n{} runs; every table and failure: {}; results: {}; report: {}\n", result.runs.size(),
                           (o.out / "scoreboard.md").string(), (o.out / "results.json").string(),
                           (o.out / "report.html").string());
  if (o.update_baseline) std::cout << "baseline written: " << baseline_path.string() << "\n";
  if (!o.check) return 0;
  if (baseline->seeds != result.plan.seeds)
    std::cout << fmt::format("\nwarning: the baseline was made with {} seeds, this run has {}: medians may differ by chance\n",
                             baseline->seeds, result.plan.seeds);
  if (result.plan.first_seed)
    std::cout << fmt::format("\nwarning: this run's seeds start at {}, the baseline's at the scenarios' own: medians may differ by chance\n",
                             result.plan.first_seed);
  std::cout << "\n" << describe_regressions(*regressions);
  return regressions->empty() ? 0 : 1;
}

}  // namespace navbench::bench

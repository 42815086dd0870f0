#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include <fmt/format.h>
#include <unistd.h>

#include "bench/cli/commands.h"
#include "bench/imu_pipeline.h"
#include "common/error.h"
#include "bench/pipeline.h"

namespace navbench::cli {
namespace {

// "reading board.log  42 %" on one terminal line, redrawn as the run goes; nothing when
// stderr is not a terminal (CI logs, pipes)
estimator::ProgressReport terminal_progress() {
  if (!::isatty(STDERR_FILENO)) return {};
  return [last = std::string(), last_pct = -1](std::string_view stage, double fraction) mutable {
    const int pct = static_cast<int>(100.0 * fraction);
    if (stage == last && pct == last_pct) return;
    if (!last.empty() && stage != last) std::fprintf(stderr, "\n");
    last = std::string(stage);
    last_pct = pct;
    std::fprintf(stderr, "\r%s %3d %%", last.c_str(), pct);
    if (stage == "writing" && fraction >= 1.0) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  };
}

}  // namespace

void add_estimate(CLI::App& app, Action& action) {
  struct Options {
    std::string in, estimator, out, options, calibration_in, calibration_out;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("estimate", "Run an estimator on a recording: estimate.csv, estimate.tum (and estimate_causal.* beside a smoothed track), estimate.json");
  sub->add_option("--in", opt->in,
                  "recording folder (board.log, recording.json, ...), or a simulation's output (its recording/ is used), or an imported "
                  "recording (imu.csv and imu_session.json from `navbench import`, for the estimators of SI recordings)")
      ->required();
  sub->add_option("--estimator", opt->estimator, "estimator name (navbench list estimators)")->required();
  sub->add_option("--out", opt->out, "output directory")->required();
  sub->add_option("--options", opt->options, "YAML file with the estimator's options");
  sub->add_option("--calibration-in", opt->calibration_in,
                  "start from the calibration an earlier recording left (calibration.json: biases, scales, hard iron, step length; eskf)");
  sub->add_option("--calibration-out", opt->calibration_out, "write the calibration this recording leaves, for the next one (eskf)");
  sub->callback([opt, &action] {
    action = [opt] {
      if (const auto imported = bench::imu_recording_dir(opt->in)) {
        if (!opt->calibration_in.empty() || !opt->calibration_out.empty())
          throw InputError(imported->string(), 0, "--calibration-in/--calibration-out", "carried calibrations are for board logs (eskf)");
        const auto r = bench::estimate_imu_dir(opt->estimator, *imported, opt->out, opt->options);
        std::cout << fmt::format("{}: {} samples -> {} ({:.3f} s)\n", opt->estimator, r.samples, opt->out, r.wall_s);
        return 0;
      }
      const std::string in = bench::resolve_recording_dir(opt->in).string();
      const auto r = bench::estimate_dir(opt->estimator, in, opt->out, opt->options, terminal_progress(),
                                         {opt->calibration_in, opt->calibration_out});
      if (r.log_report.damaged > 0)
        std::cerr << fmt::format("{}/board.log: {} damaged lines skipped (time slots kept):\n{}", in, r.log_report.damaged,
                                 describe_damage(in + "/board.log", r.log_report));
      if (r.gnss_damaged > 0)
        std::cerr << fmt::format("{}/gnss.nmea: {} sentences skipped (damaged, or fixes outside the recording):\n{}", in, r.gnss_damaged, r.gnss_damage);
      if (!r.solver_warning.empty()) std::cerr << r.solver_warning << "\n";
      std::cout << fmt::format("{}: {} samples, {} GNSS fixes -> {} ({:.3f} s)\n", opt->estimator, r.log_report.samples,
                               r.gnss_fixes, opt->out, r.wall_s);
      return 0;
    };
  });
}

}  // namespace navbench::cli

// navbench realism: how untidy a simulated recording is, beside real data and published
// ranges (bench/realism.h).
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "bench/cli/commands.h"
#include "bench/pipeline.h"
#include "bench/realism.h"
#include "common/atomic_file.h"
#include "common/data_paths.h"
#include "common/json_file.h"

namespace navbench::cli {

void add_realism(CLI::App& app, Action& action) {
  struct Options {
    std::string in, other, out, real_data;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("realism", "A recording's gait, stairs, magnetic field and noise statistics beside real data "
                                                "(BROAD) and published ranges");
  sub->add_option("--in", opt->in, "simulation folder (recording/ and answer/)")->required()->check(CLI::ExistingDirectory);
  sub->add_option("--other", opt->other, "a second simulation folder: the noise correlation between the two recordings")
      ->check(CLI::ExistingDirectory);
  sub->add_option("--out", opt->out, "also write the statistics as JSON to this file");
  sub->add_option("--real-data", opt->real_data, "folder holding broad/ (default: ../shared/data beside the source tree)");
  sub->callback([opt, &action] {
    action = [opt] {
      const std::filesystem::path real = opt->real_data.empty() ? project_root().parent_path() / "shared" / "data" : std::filesystem::path(opt->real_data);
      const auto stats = bench::realism_stats(opt->in, opt->other);
      const auto broad = bench::broad_undisturbed_field_ranges(real / "broad");
      const auto meta = read_json_file(bench::resolve_answer_dir(opt->in) / "meta.json");
      const std::string environment = meta.contains("magnetic_environment") ? meta["magnetic_environment"].value("kind", "") : "";
      std::cout << fmt::format("{} ({}, {:.0f} s, magnetic environment '{}')\n\n", opt->in, meta.value("scenario", "?"), stats.duration_s,
                               environment);
      std::cout << bench::realism_table(stats, broad, environment);
      if (broad.empty()) std::cout << fmt::format("\n(no BROAD trials found in {}: the real-data rows are left out)\n", (real / "broad").string());
      std::cout << "\nSources: cadence, stairs and the home survey as cited in docs/realism.md; BROAD: Laidig et al., Data 6(7):72, 2021.\n";
      if (!opt->out.empty()) write_file_atomic(opt->out, bench::realism_json(stats, broad, environment).dump(2) + "\n");
      return 0;
    };
  });
}

}  // namespace navbench::cli

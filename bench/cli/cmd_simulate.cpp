#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "bench/cli/commands.h"
#include "bench/pipeline.h"
#include "bench/scenario.h"

namespace navbench::cli {

void add_simulate(CLI::App& app, Action& action) {
  struct Options {
    std::string scenario, out;
    std::optional<std::uint64_t> seed;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("simulate", "Simulate a scenario: OUT/recording (board.log, imu.csv, recording.json, reference_points.csv, gnss.nmea) and OUT/answer (truth.csv, truth.tum, meta.json, disturbance.csv)");
  sub->add_option("--scenario", opt->scenario, "scenario name (scenarios/NAME.yaml) or YAML file")->required();
  sub->add_option("--seed", opt->seed, "seed of every random stream (default: the scenario's)")->check(seed_validator());
  sub->add_option("--out", opt->out, "output directory: recording/ and answer/ are written inside it")->required();
  sub->callback([opt, &action] {
    action = [opt] {
      const auto scenario = bench::load_scenario(opt->scenario);
      const std::uint64_t seed = opt->seed.value_or(scenario.seed);
      const auto r = bench::simulate_to_dir(scenario, seed, opt->out);
      std::cout << fmt::format("{}: {} samples, seed {} -> {} (physics {:.3f} s, sensors {:.3f} s, files {:.3f} s)\n",
                               scenario.name, r.samples, seed, opt->out, r.physics_s, r.sensors_s, r.write_s);
      return 0;
    };
  });
}

}  // namespace navbench::cli

#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "bench/cli/commands.h"
#include "common/yaml_options.h"
#include "estimator/imu_registry.h"
#include "estimator/registry.h"
#include "sensormodel/board_preset.h"
#include "bench/scenario.h"

namespace navbench::cli {

void add_list(CLI::App& app, Action& action) {
  auto what = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand("list", "List scenarios, estimators or board presets");
  sub->add_option("what", *what, "scenarios | estimators | boards | scenario-keys (every key of a scenario file, as the table in docs/scenarios.md)")
      ->required()
      ->check(CLI::IsMember({"scenarios", "estimators", "boards", "scenario-keys"}));
  sub->callback([what, &action] {
    action = [what] {
      if (*what == "scenarios") {
        for (const auto& name : bench::list_scenarios()) {
          const auto s = bench::load_scenario(name);
          std::cout << fmt::format("{:<24} {}\n", name, s.description);
        }
      } else if (*what == "scenario-keys") {
        std::cout << describe_options_markdown(bench::Scenario{});
      } else if (*what == "estimators") {
        for (const auto& e : estimator::list_estimators()) std::cout << fmt::format("{:<24} {}\n", e.name, e.description);
        std::cout << "\non SI recordings (imu.csv: imported data sets, run --suite broad|xio):\n";
        for (const auto& e : estimator::list_imu_estimators()) std::cout << fmt::format("{:<24} {}\n", e.name, e.description);
      } else {
        for (const auto& name : sensormodel::list_board_presets()) {
          const auto p = sensormodel::load_board_preset_by_name(name);
          std::cout << fmt::format("{:<24} {}\n", name, p.description);
        }
      }
      return 0;
    };
  });
}

}  // namespace navbench::cli

// navbench: simulate board logs, run estimators on them, score against truth.
#include <iostream>

#include "bench/cli/commands.h"

namespace {

// The first line of a subcommand's help: "Usage: navbench simulate [OPTIONS]".
std::string usage_line(const CLI::App& app) {
  const CLI::App* target = &app;
  for (const CLI::App* sub : app.get_subcommands())
    if (sub->parsed()) target = sub;
  const std::string help = target->help();
  const auto start = help.find("Usage:");
  if (start == std::string::npos) return "usage: navbench --help";
  return help.substr(start, help.find('\n', start) - start);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"navbench: simulation and validation bench for inertial navigation with low-cost boards", "navbench"};
  app.require_subcommand(1);
  navbench::cli::Action action;
  navbench::cli::add_simulate(app, action);
  navbench::cli::add_estimate(app, action);
  navbench::cli::add_score(app, action);
  navbench::cli::add_run(app, action);
  navbench::cli::add_merge(app, action);
  navbench::cli::add_list(app, action);
  navbench::cli::add_interpolate(app, action);
  navbench::cli::add_convert_wmm(app, action);
  navbench::cli::add_plot(app, action);
  navbench::cli::add_calibrate(app, action);
  navbench::cli::add_allan(app, action);
  navbench::cli::add_study(app, action);
  navbench::cli::add_import(app, action);
  navbench::cli::add_compare(app, action);
  navbench::cli::add_realism(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "navbench: " << e.what() << "\n" << usage_line(app) << "\nRun with --help for more information.\n";
    return 2;
  }
  try {
    return action();
  } catch (const std::exception& e) {
    std::cerr << "navbench: error: " << e.what() << "\n";
    return 1;
  }
}

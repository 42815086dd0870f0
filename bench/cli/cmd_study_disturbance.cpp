// navbench study disturbance: which magnetic-disturbance detector to trust (issue 17).
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "bench/cli/commands.h"
#include "bench/disturbance_study.h"
#include "bench/disturbance_study_report.h"

namespace navbench::cli {
namespace {

std::string cell(const nlohmann::ordered_json& j, const char* key, const char* format) {
  return j.contains(key) && j.at(key).is_number() ? fmt::format(fmt::runtime(format), j.at(key).get<double>()) : std::string("-");
}

void print_summary(const nlohmann::ordered_json& study) {
  std::cout << fmt::format("{:<22} {:>9} {:>9} {:>9} {:>9} {:>10} {:>12}\n", "detector", "threshold", "precision", "recall", "F1",
                           "latency s", "FA/min max");
  for (const auto& d : study.at("detectors")) {
    const nlohmann::ordered_json* best = bench::best_threshold_within_limit(d, 1.0);
    if (!best) {
      std::cout << fmt::format("{:<22} (no threshold within 1 false alarm per minute)\n", d.at("detector").get<std::string>());
      continue;
    }
    const auto& w = best->at("worst_board");
    std::cout << fmt::format("{:<22} {:>9} {:>9} {:>9} {:>9} {:>10} {:>12}\n", d.at("detector").get<std::string>(),
                             cell(*best, "threshold", "{:.2f}"), cell(w, "precision", "{:.3f}"), cell(w, "recall", "{:.3f}"),
                             cell(w, "f1", "{:.3f}"), cell(w, "latency_s", "{:.2f}"), cell(w, "false_alarms_per_min_max", "{:.2f}"));
  }
  const auto& win = study.at("winner");
  std::cout << fmt::format("\nwinner: {} at threshold {:g} (F1 {}, latency {} s, false alarms per minute at most {}){}\n",
                           win.at("detector").get<std::string>(), win.at("threshold").get<double>(), cell(win, "f1", "{:.3f}"),
                           cell(win, "latency_s", "{:.2f}"), cell(win, "false_alarms_per_min_max", "{:.2f}"),
                           win.at("within_false_alarm_limit").get<bool>() ? "" : "  -- none within the false-alarm limit");
  if (win.contains("by_environment"))
    for (const auto& [environment, e] : win.at("by_environment").items())
      std::cout << fmt::format("  walks in the place's {} field: F1 {} (precision {}, recall {}){}\n", environment, cell(e.at("worst_board"), "f1", "{:.3f}"),
                               cell(e.at("worst_board"), "precision", "{:.3f}"), cell(e.at("worst_board"), "recall", "{:.3f}"),
                               e.contains("best_here") ? fmt::format("; best there alone: {} at {:g} (F1 {})", e.at("best_here").at("detector").get<std::string>(),
                                                                     e.at("best_here").at("threshold").get<double>(), cell(e.at("best_here"), "f1", "{:.3f}"))
                                                       : std::string());
  std::cout << "\nheading RMSE of the attitude core by gate (deg, medians: while disturbed and 10 s after / whole walks with sources / control walks):\n";
  for (const auto& [board, gates] : study.at("gating").items()) {
    std::cout << fmt::format("  {}:", board);
    for (const auto& [gate, g] : gates.items())
      std::cout << fmt::format("  {} {}/{}/{}", gate, cell(g, "heading_rmse_deg_while_disturbed", "{:.1f}"),
                               cell(g, "heading_rmse_deg_disturbed_walks", "{:.1f}"), cell(g, "heading_rmse_deg_control_walks", "{:.1f}"));
    std::cout << "\n";
  }
  if (study.contains("broad_disturbed")) {
    const auto& b = study.at("broad_disturbed");
    std::cout << "\nBROAD's disturbed trials: heading RMSE of the attitude core (deg) by gate, published Madgwick beside\n";
    for (const auto& [trial, t] : b.at("trials").items()) {
      std::cout << fmt::format("  {:<36} Madgwick {}", trial, cell(t, "madgwick_published_heading_rmse_deg", "{:.2f}"));
      for (const auto& [gate, v] : t.at("heading_rmse_deg").items()) std::cout << fmt::format("  {} {}", gate, v.is_number() ? fmt::format("{:.2f}", v.get<double>()) : "-");
      std::cout << "\n";
    }
    std::cout << "  below the published Madgwick:";
    for (const auto& [gate, n] : b.at("below_published_madgwick").items()) std::cout << fmt::format("  {} {}/{}", gate, n.get<int>(), b.at("trial_count").get<int>());
    std::cout << "\n";
  }
  std::cout << "(worst of the boards; F1 and recall over events above " << study.at("major_deg").get<double>()
            << " deg of heading effect; false alarms on the control walks)\n";
}

}  // namespace

void add_disturbance_study(CLI::App& study_command, Action& action) {
  auto opt = std::make_shared<bench::DisturbanceStudyOptions>();
  auto boards = std::make_shared<std::string>("thesis2006,modern-mems");
  auto detectors = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>("study-disturbance");
  auto options_file = std::make_shared<std::string>();
  auto move_to = std::make_shared<std::string>();
  CLI::App* sub = study_command.add_subcommand("disturbance", "Magnetic-disturbance detectors: threshold sweep, winner, what gating buys (issue 17)");
  sub->add_option("--suite", opt->suite, "suite of walks with and without magnetic sources (scenarios/suites/NAME.yaml or a file)");
  sub->add_option("--seeds", opt->seeds, "seeds per scenario and board")->check(CLI::Range(1, 1000));
  sub->add_option("--first-seed", opt->first_seed,
                  "first seed of every scenario (default: each scenario's own seed); e.g. 101 for seeds the detectors' settings were not chosen on")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1} << 62));
  sub->add_option("--boards", *boards, "board presets, comma-separated");
  sub->add_option("--detectors", *detectors, "detectors, comma-separated (default: every test and gyro-mag-consistency)");
  sub->add_option("--major-deg", opt->major_deg, "events above this heading effect are scored (deg)")->check(non_negative_number());
  sub->add_option("--threads", opt->threads, "worker threads (0: all cores)")->check(CLI::Range(0, 1024));
  sub->add_option("--options", *options_file, "YAML file: detector name -> its options (the gates use the same)")->check(CLI::ExistingFile);
  sub->add_option("--turn-deg", opt->turn_deg, "turn every scenario by this much about its start (deg, counter-clockwise)")
      ->check(CLI::Range(-360.0, 360.0));
  sub->add_option("--move-to", *move_to, "move every scenario's origin to LAT,LON (deg), e.g. 60.17,24.94");
  sub->add_option("--real-data", opt->real_data, "folder holding broad/ (../shared/data): its disturbed trials too");
  sub->add_option("--out", *out, "output directory (study.json, study.svg)");
  sub->add_flag("--keep-recordings", opt->keep_recordings, "keep the simulated recordings under OUT/runs");
  sub->add_flag("--quiet", opt->quiet, "no progress bar");
  sub->callback([opt, boards, detectors, out, options_file, move_to, &action] {
    if (!move_to->empty()) opt->move_to = parse_lat_lon(*move_to);  // a bad place is refused before anything runs
    action = [opt, boards, detectors, out, options_file] {
      opt->options_file = *options_file;
      opt->boards = split_list(*boards);
      opt->detectors = split_list(*detectors);
      opt->out = *out;
      const auto study = bench::run_disturbance_study(*opt);
      print_summary(study);
      std::cout << fmt::format("written: {}, {}\n", (opt->out / "study.json").string(), (opt->out / "study.svg").string());
      return 0;
    };
  });
}

}  // namespace navbench::cli

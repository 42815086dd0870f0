#pragma once
// navbench study disturbance (issue 17): which magnetic-disturbance test to trust, at what
// threshold, and what gating the heading correction with it buys. Every scenario of a suite is
// simulated for each board preset and seed; every detector's scores are thresholded at each
// value of the sweep and counted against the answer key's labels (bench/detection_metrics.h);
// the attitude core runs with its heading correction gated by each test, and without a gate,
// and its heading is scored against the truth. Scenarios without a magnetic source are the
// controls, on which every flag is a false alarm. The study reads the answer key: it is a
// study of the methods, and the detectors themselves see only the recording.
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace navbench::bench {

struct DisturbanceStudyOptions {
  std::string suite = "disturbance";                       // scenarios/suites/NAME.yaml or a file
  int seeds = 10;                                           // seeds per scenario and board: first_seed, first_seed + 1, ...
  std::uint64_t first_seed = 0;                             // 0: each scenario's own seed; else this one for every scenario (seeds the settings were not chosen on)
  std::vector<std::string> boards = {"thesis2006", "modern-mems"};
  std::vector<std::string> detectors;                       // empty: the five tests and the seed's gyro-mag-consistency
  std::vector<double> thresholds = {0.25, 0.35, 0.5, 0.7, 1.0, 1.4, 2.0, 2.8, 4.0};  // multiples of each test's own gate
  double turn_deg = 0.0;                                    // every scenario turned by this about its start (deg, counter-clockwise; bench/scenario_transform.h)
  std::optional<std::pair<double, double>> move_to;         // every scenario's origin moved to (lat, lon) (deg)
  double major_deg = 5.0;                                   // events above this heading effect are the ones scored (deg)
  double max_false_alarms_per_min = 1.0;                    // the winner's limit on every control walk (1/min)
  std::filesystem::path options_file;                       // YAML: detector name -> its options (estimator/disturbance/disturbance_detector.h); the gates use the same
  std::filesystem::path real_data;                          // holds broad/ (../shared/data): its disturbed trials too; empty: none
  std::filesystem::path out = "study-disturbance";
  int threads = 0;                                          // 0: all cores
  bool quiet = false;                                       // no progress bar
  bool keep_recordings = false;                             // keep out/runs (else removed as each job ends)
};

// Runs the study; writes out/study.json and out/study.svg (precision against recall per board)
// and returns study.json's content.
nlohmann::ordered_json run_disturbance_study(const DisturbanceStudyOptions& options);

}  // namespace navbench::bench

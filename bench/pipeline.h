#pragma once
// The three steps the command line and the suite runner share: simulate a scenario into a
// recording directory, run an estimator on a recording, score an estimate against truth.
#include <cstdint>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "bench/detection_metrics.h"
#include "bench/metrics.h"
#include "common/truth.h"
#include "common/board_log.h"
#include "estimator/estimate.h"
#include "estimator/recording_driver.h"
#include "bench/scenario.h"

namespace navbench::bench {

struct SimulateResult {
  double physics_s = 0.0, sensors_s = 0.0, write_s = 0.0;  // wall time per stage (s)
  long samples = 0;
};

// The two sibling folders a simulation writes: `recording/` holds what a user has (board.log,
// imu.csv, recording.json, reference_points.csv, gnss.nmea) and is all an estimator is given;
// `answer/` holds the truth and the answer key (truth.csv, truth.tum, meta.json,
// disturbance.csv) and is read only by scoring.
struct SimulationDirs {
  std::filesystem::path recording, answer;
};
SimulationDirs simulation_dirs(const std::filesystem::path& dir);

// The recording folder a user names: DIR itself, or DIR/recording when DIR is a simulation's
// output. The answer folder likewise: DIR/answer, DIR itself (it holds truth.csv), or the
// sibling of a recording folder. Errors name the folder and what is missing.
std::filesystem::path resolve_recording_dir(const std::filesystem::path& dir);
std::filesystem::path resolve_answer_dir(const std::filesystem::path& dir);

// Simulates the scenario into simulation_dirs(dir).
SimulateResult simulate_to_dir(const bench::Scenario& scenario, std::uint64_t seed, const std::filesystem::path& dir);

struct EstimateResult {
  double wall_s = 0.0;
  BoardLogReport log_report;
  long gnss_fixes = 0, gnss_damaged = 0;
  std::string gnss_damage;
  std::string solver_warning;  // the estimator's solver stopped at its step limit: what that means
};

// GNSS outages of a recording, from its meta.json (none when absent).
std::vector<Interval> read_outages(const std::filesystem::path& meta_file);

// Where an estimator's carried calibration comes from and goes (estimator/carried_calibration.h);
// empty paths: none.
struct CalibrationFiles {
  std::filesystem::path in, out;
};

// Runs a built-in estimator on a recording; writes its estimate (write_estimate).
// progress: the driver's stages, then "writing" (0 as it starts, 1 when the files are in place).
EstimateResult estimate_dir(const std::string& estimator, const std::filesystem::path& recording_dir,
                            const std::filesystem::path& out_dir, const std::filesystem::path& options_file = {},
                            const estimator::ProgressReport& progress = {}, const CalibrationFiles& calibration = {});

// Scores the estimate in `estimate_dir` (estimate.csv, else estimate.tum) against the answer
// folder's truth.csv (and the outages and answer key in its meta.json).
Metrics score_dirs(const std::filesystem::path& answer_dir, const std::filesystem::path& estimate_dir);

// The scores of every track an estimate holds: the primary track (estimate.csv or .tum, with
// the calibration, solver and detection scores) first, then the causal track
// (estimate_causal.*) when both are given. Without estimate.json the track counts as smoothed.
struct TrackScore {
  estimator::TrackKind kind = estimator::TrackKind::kSmoothed;
  Metrics metrics;
};
// An answer folder read once, for scoring many estimates of one recording (the suite runner):
// its truth.csv parsed, its disturbance key. Without it every track parses truth.csv again
// in one streaming pass (no whole truth in memory: a 10-hour log's truth is gigabytes).
struct LoadedAnswer {
  Truth truth;                               // truth.csv
  std::vector<DisturbanceLabel> disturbance;  // disturbance.csv (empty when there is none)
  bool has_disturbance_key = false;
};
LoadedAnswer load_answer(const std::filesystem::path& answer_dir);

std::vector<TrackScore> score_estimate(const std::filesystem::path& answer_dir, const std::filesystem::path& estimate_dir,
                                       const LoadedAnswer* loaded = nullptr);

// Writes an estimate: estimate.csv and estimate.tum (the primary track), estimate_causal.*
// (the causal track beside a smoothed one), detections.csv, estimate.json.
void write_estimate(const std::filesystem::path& out_dir, const estimator::Estimate& estimate);

nlohmann::ordered_json metrics_json(const Metrics& metrics);

}  // namespace navbench::bench

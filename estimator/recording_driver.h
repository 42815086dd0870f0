#pragma once
// Feeds a recording directory (board.log, reference_points.csv, recording.json, and
// gnss.nmea when present) to an
// estimator in time order, streaming the log, and reports damaged lines.
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

#include "common/board_log.h"
#include "estimator/estimator.h"

namespace navbench::estimator {

struct DriverResult {
  Estimate estimate;
  BoardLogReport log_report;
  long gnss_fixes = 0, gnss_damaged = 0;
  std::string gnss_damage;  // one line per reported damaged sentence
};

// Told what the run is doing and how far it is (0..1) within that stage: "reading board.log"
// (by bytes, about every 65,536 lines and at its end) and "estimating" (the estimator's
// finish, 0 as it starts).
using ProgressReport = std::function<void(std::string_view stage, double fraction)>;

// How far the log's rate (samples over the stated duration) may be from the datasheet's (1).
constexpr double kSampleRateTolerance = 0.02;

DriverResult run_on_recording(Estimator& estimator, const std::filesystem::path& recording_dir,
                              const ProgressReport& progress = {});

}  // namespace navbench::estimator

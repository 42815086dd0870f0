#pragma once
// Feeds a recording directory (board.log, reference_points.csv, recording.json, and
// gnss.nmea when present) to an
// estimator in time order, streaming the log, and reports damaged lines.
#include <filesystem>
#include <string>

#include "common/board_log.h"
#include "estimator/estimator.h"

namespace navbench::estimator {

struct DriverResult {
  Estimate estimate;
  BoardLogReport log_report;
  long gnss_fixes = 0, gnss_damaged = 0;
  std::string gnss_damage;  // one line per reported damaged sentence
};

DriverResult run_on_recording(Estimator& estimator, const std::filesystem::path& recording_dir);

}  // namespace navbench::estimator

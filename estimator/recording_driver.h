#pragma once
// Feeds a recording directory (board.log, reference_points.csv, recording.json) to an
// estimator in time order, streaming the log, and reports damaged lines.
#include <filesystem>
#include <string>

#include "common/board_log.h"
#include "estimator/estimator.h"

namespace navbench::estimator {

struct DriverResult {
  Estimate estimate;
  BoardLogReport log_report;
};

DriverResult run_on_recording(Estimator& estimator, const std::filesystem::path& recording_dir);

}  // namespace navbench::estimator

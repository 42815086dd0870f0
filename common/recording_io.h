#pragma once
// The recording files an estimator reads: board.log (board_log.h), reference_points.csv
// and recording.json (what the user knows: board preset, duration, start velocity).
#include <filesystem>
#include <vector>

#include "common/recording.h"

namespace navbench {

void write_reference_points(const std::filesystem::path& path, const std::vector<ReferencePoint>& points);
std::vector<ReferencePoint> read_reference_points(const std::filesystem::path& path);

void write_session_info(const std::filesystem::path& path, const SessionInfo& info);
SessionInfo read_session_info(const std::filesystem::path& path);

}  // namespace navbench

#pragma once
// imu.csv (SI samples, docs/formats.md) and imu_session.json, read and written. The reader
// takes the board's own imu.csv too (its temperature column is ignored); magnetometer
// columns are optional. Errors name the file, line and column.
#include <filesystem>

#include "common/imu_recording.h"

namespace navbench {

void write_imu_csv(const std::filesystem::path& path, const ImuRecording& recording, const std::string& comment);
// Reads samples; rows must have strictly increasing, finite times.
std::vector<ImuSample> read_imu_csv(const std::filesystem::path& path);

void write_imu_session(const std::filesystem::path& path, const ImuSession& session);
ImuSession read_imu_session(const std::filesystem::path& path);

// DIR/imu.csv with DIR/imu_session.json.
ImuRecording read_imu_recording(const std::filesystem::path& dir);

}  // namespace navbench

#pragma once
// x-io Technologies' gait-tracking example recordings (MIT licence): a foot-mounted NGIMU,
// about 400 Hz, columns "Time (s)", "Gyroscope X/Y/Z (deg/s)", "Accelerometer X/Y/Z (g)".
// No magnetometer. Rows that repeat the previous row exactly (the logger wrote the same
// sample twice; 205 in short_walk.csv) are dropped and counted. The answer key is the
// closed loop: the foot ends where it started.
#include <filesystem>

#include "common/imu_recording.h"

namespace navbench::realdata {

inline constexpr const char* kXioCitation = "x-io Technologies, Gait-Tracking-With-x-IMU example data (MIT licence)";
inline constexpr double kStandardGravity_mps2 = 9.80665;  // the NGIMU reports acceleration in g

struct XioWalk {
  ImuRecording recording;
  long repeated_rows = 0;  // rows dropped because they repeat the previous one
};

XioWalk read_xio_walk(const std::filesystem::path& csv_file);

}  // namespace navbench::realdata

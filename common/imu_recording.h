#pragma once
// A recording in SI units: what an IMU driver delivers (gyro, accelerometer, optionally a
// magnetometer) with timestamps. The board's imu.csv (its log through the datasheet) and
// recordings imported from other people's data sets (bench/realdata) share this form, so
// the orientation filters and the foot-mounted INS run on both.
#include <optional>
#include <string>
#include <vector>

#include "common/frames.h"
#include "common/time.h"

namespace navbench {

struct ImuSample {
  TimeNs t_ns = 0;
  Vec3 omega_b_rads = Vec3::Zero();  // angular rate, sensor frame (rad/s)
  Vec3 f_b_mps2 = Vec3::Zero();      // specific force, sensor frame (m/s^2): +g up at rest
  std::optional<Vec3> b_b_uT;        // magnetic field, sensor frame (uT), when the sensor has one
  bool valid = true;                 // false: the line was damaged; skip it
};

// What the recording's user knows about it (imu_session.json).
struct ImuSession {
  std::string source;           // where it came from ("navbench board", "BROAD", "x-io gait")
  std::string citation;         // whom to cite when results on it are shown
  double sample_rate_hz = 0.0;  // nominal rate (Hz)
  bool has_magnetometer = false;
};

struct ImuRecording {
  ImuSession session;
  std::vector<ImuSample> samples;  // strictly increasing t_ns
};

}  // namespace navbench

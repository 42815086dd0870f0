#pragma once
// What a real board and its user have: the board log (counts), reference points, GNSS
// fixes and what the user knows about the session (duration, start velocity). This is all
// an estimator may read, together with the board's datasheet.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "common/frames.h"
#include "common/time.h"

namespace navbench {

// The 12 channels of the seed's board log, in file order (BOARD.md sec 1).
enum class LogColumn : int {
  kTemperature = 0,
  kAccelY,
  kAccelX,
  kAccelZ,
  kGyroY,
  kGyroX,
  kGyroZ,
  kGas1,
  kGas2,
  kMagX,
  kMagZ,
  kMagY,
};
constexpr int kLogColumns = 12;
const char* log_column_name(int column);

// One line of the board log: raw 12-bit ADC codes.
struct BoardSample {
  std::array<std::uint16_t, kLogColumns> counts{};

  std::uint16_t& operator[](LogColumn c) { return counts[static_cast<int>(c)]; }
  std::uint16_t operator[](LogColumn c) const { return counts[static_cast<int>(c)]; }
};

// A known position at a known time (the seed's start, end and reference points).
struct ReferencePoint {
  TimeNs t_ns = 0;
  Vec3 p_n = Vec3::Zero();  // ENU (m)
  double sigma_m = 0.0;     // standard deviation of each coordinate (m)
};

// What carries the board, as its user knows (recording.json "carrier").
enum class Carrier {
  kUnstated,        // "" or absent
  kPedestrian,      // "pedestrian": held by someone walking or running, facing the way they go
  kPedestrianFree,  // "pedestrian-free": held as a phone is looked at, turned and tilted freely: its axes do not say the way
  kWheeled,         // "wheeled": a trolley, a car: no sideways sliding
};
const char* carrier_name(Carrier carrier);  // "", "pedestrian", "pedestrian-free", "wheeled"
inline bool is_pedestrian(Carrier c) { return c == Carrier::kPedestrian || c == Carrier::kPedestrianFree; }

// What the user of the board knows about the session (recording.json).
struct SessionInfo {
  std::string board;         // board preset name (its datasheet is public)
  double duration_s = 0.0;   // length of the recording (s); the log has no timestamps
  Vec3 v0_n = Vec3::Zero();  // velocity at the start (m/s), the seed's v0
  // where the ENU frame is (the start's geodetic position) and when t = 0 was, for GNSS
  bool has_origin = false;
  double origin_lat_deg = 0.0, origin_lon_deg = 0.0, origin_height_m = 0.0;
  double start_utc_s = 0.0;  // UTC time of day at t = 0 (s)
  double date_year = 2026.0; // decimal year of the session (yr): with the origin, the magnetic model's field there
  Carrier carrier = Carrier::kUnstated;
};

}  // namespace navbench

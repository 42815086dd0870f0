#pragma once
// Truth -> what the board and its user record: the board log in ADC codes, reference
// points, session facts, and the answer key (the realised true errors, for scoring only).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/recording.h"
#include "common/truth.h"
#include "sensormodel/board_preset.h"
#include "sensormodel/gnss_receiver.h"
#include "sensormodel/magnetic_disturbance.h"
#include "sensormodel/triad.h"
#include "common/user_facts.h"
#include "sensormodel/sensor_spec.h"

namespace navbench::sensormodel {

struct AnswerKey {
  TriadTruth accel, gyro, mag;
  double sample_rate_hz = 0.0;         // true sample rate (Hz)
  double gravity_mps2 = 0.0;           // local gravity used by the physics (m/s^2)
  Vec3 earth_field_n_uT = Vec3::Zero();  // undisturbed field, ENU (uT)
  double temperature_counts = 0.0;     // noise-free temperature reading at the start (counts)
  double clock_ppm = 0.0;              // realised sample-rate error (ppm)
  std::vector<long> damaged_lines;     // board.log line numbers (1-based) the recorder garbled
};

struct SensorRecording {
  std::vector<BoardSample> samples;  // complete lines, sample k at (k + 0.5) / rate
  std::string head_fragment;         // the cut first line the recorder leaves
  std::string tail_fragment;         // the cut last line
  std::vector<ReferencePoint> reference_points;
  GnssRecord gnss;                   // empty when the scenario has no receiver
  std::vector<DisturbanceSample> disturbance;  // per board sample (all undisturbed without dipoles)
  SessionInfo session;
  AnswerKey key;
  std::map<std::size_t, std::string> damaged;  // sample index -> the garbled line written instead
  std::optional<BoardDatasheet> imu_csv_sheet;  // write imu.csv through this datasheet
};

// The recording of `truth` (which says how long and where) by the board and receiver of
// `sensors`, with the user's facts; every random draw from streams named by source, of the
// recording's seed or (the board's manufacturing errors) the unit's.
SensorRecording record(const SensorSpec& sensors, const UserFacts& user, const Truth& truth, const BoardPreset& preset,
                       const RecordingSeeds& seeds);

// Writes board.log, reference_points.csv, recording.json, (with GNSS) gnss.nmea and (when
// asked) imu.csv into `dir`.
void write_recording(const std::string& dir, const SensorRecording& recording);
// The disturbance answer key (disturbance.csv), for scoring only.
void write_disturbance_key(const std::string& dir, const SensorRecording& recording);

}  // namespace navbench::sensormodel

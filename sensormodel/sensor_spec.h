#pragma once
// A scenario's sensor settings, owned by the sensor model: which board records, the GNSS
// receiver, the magnetic environment and the recorder. The scenario loader (bench/scenario.h)
// reads them from the same file as the physics; every key is declared once in a visit() with
// its unit.
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "common/frames.h"
#include "sensormodel/magnetic_environment.h"

namespace navbench::sensormodel {

struct OutageSpec {
  double start_s = 0.0;  // first second without GNSS (s)
  double end_s = 0.0;    // GNSS back (s)
  template <class V> void visit(V& v) {
    v("start_s", start_s, "start of the outage (s)", 0.0, 1e7);
    v("end_s", end_s, "end of the outage (s)", 0.0, 1e7);
  }
};

// A GNSS receiver: fixes at a fixed rate with white and time-correlated (first-order
// Gauss-Markov) position errors, none during outages; written as NMEA GGA + RMC.
struct GnssSpec {
  bool enabled = false;
  double rate_hz = 1.0;                // fix rate (Hz)
  double white_sigma_h_m = 0.5;        // white error per horizontal axis, 1 sigma (m)
  double white_sigma_v_m = 1.0;        // white vertical error, 1 sigma (m)
  double correlated_sigma_h_m = 1.5;   // Gauss-Markov error per horizontal axis, steady-state 1 sigma (m)
  double correlated_sigma_v_m = 3.0;   // Gauss-Markov vertical error, steady-state 1 sigma (m)
  double correlation_time_s = 60.0;    // Gauss-Markov correlation time (s)
  double start_utc_s = 36000.0;        // UTC time of day at t = 0 (s)
  std::vector<OutageSpec> outages;     // intervals without fixes (tunnel, indoors)
  double latency_s = 0.0;              // a fix tagged t gives the position at t - latency (s)
  // Doppler velocity error per horizontal axis: u-blox's M8 datasheet states 0.05 m/s in the
  // open; a hand-held patch antenna near a body sees about twice that
  double velocity_sigma_mps = 0.1;     // white, 1 sigma (m/s)
  template <class V> void visit(V& v) {
    v("enabled", enabled, "the scenario has a GNSS receiver");
    v("latency_s", latency_s, "a fix tagged t gives the position at t - latency (s)", 0.0, 10.0);
    v("rate_hz", rate_hz, "fix rate (Hz)", 0.01, 100.0);
    v("white_sigma_h_m", white_sigma_h_m, "white error per horizontal axis, 1 sigma (m)", 0.0, 100.0);
    v("white_sigma_v_m", white_sigma_v_m, "white vertical error, 1 sigma (m)", 0.0, 100.0);
    v("correlated_sigma_h_m", correlated_sigma_h_m, "Gauss-Markov error per horizontal axis, 1 sigma (m)", 0.0, 100.0);
    v("correlated_sigma_v_m", correlated_sigma_v_m, "Gauss-Markov vertical error, 1 sigma (m)", 0.0, 100.0);
    v("correlation_time_s", correlation_time_s, "Gauss-Markov correlation time (s)", 0.1, 1e6);
    v("start_utc_s", start_utc_s, "UTC time of day at t = 0 (s)", 0.0, 86399.0);
    v("velocity_sigma_mps", velocity_sigma_mps, "white error of the Doppler velocity (RMC speed and course) per horizontal axis, 1 sigma (m/s)", 0.0, 100.0);
    v("outages", outages, "intervals without fixes");
  }
};

// A static magnetic dipole near the path (a parked car, a steel door frame, a lamp post).
struct DipoleSpec {
  Vec3 position_m = Vec3::Zero();  // ENU (m)
  Vec3 moment_Am2 = Vec3::Zero();  // magnetic moment, ENU (A m^2)
  template <class V> void visit(V& v) {
    v("position_m", position_m, "dipole position, ENU (m)");
    v("moment_Am2", moment_Am2, "magnetic moment, ENU (A m^2)");
  }
};

// An extended steel structure (a beam, rebar in a floor, a rail): dipoles spaced along a
// line, each with the same moment per metre, so the field is smooth along the structure.
struct LineSourceSpec {
  Vec3 from_m = Vec3::Zero();            // one end, ENU (m)
  Vec3 to_m = Vec3::Zero();              // the other end, ENU (m)
  Vec3 moment_per_m_Am = Vec3::Zero();   // magnetisation per metre of length, ENU (A m^2 / m)
  double spacing_m = 0.2;                // distance between the dipoles that make it up (m)
  template <class V> void visit(V& v) {
    v("from_m", from_m, "one end of the structure, ENU (m)");
    v("to_m", to_m, "the other end, ENU (m)");
    v("moment_per_m_Am", moment_per_m_Am, "magnetic moment per metre of length, ENU (A m^2 per m)");
    v("spacing_m", spacing_m, "spacing of the dipoles that make it up (m)", 0.01, 10.0);
  }
};

// A moving source: a dipole that travels from `from_m` to `to_m` between start_s and end_s
// (a passing tram or car, an elevator cabin) and stays at the ends otherwise; with
// repeat_s > 0 it goes back and forth with that period (the elevator).
struct MovingDipoleSpec {
  Vec3 from_m = Vec3::Zero();            // position before start_s, ENU (m)
  Vec3 to_m = Vec3::Zero();              // position after end_s, ENU (m)
  Vec3 moment_Am2 = Vec3::Zero();        // magnetic moment, ENU (A m^2)
  double start_s = 0.0;                  // departs (s)
  double end_s = 10.0;                   // arrives (s)
  double repeat_s = 0.0;                 // period of a back-and-forth motion (s); 0 = once
  template <class V> void visit(V& v) {
    v("from_m", from_m, "position before start_s, ENU (m)");
    v("to_m", to_m, "position after end_s, ENU (m)");
    v("moment_Am2", moment_Am2, "magnetic moment, ENU (A m^2)");
    v("start_s", start_s, "time it departs (s)", 0.0, 1e7);
    v("end_s", end_s, "time it arrives (s)", 0.0, 1e7);
    v("repeat_s", repeat_s, "period of a back-and-forth motion (s); 0 = once", 0.0, 1e7);
  }
};

// A magnet carried on the board (a phone case clasp, a loudspeaker) between start_s and
// end_s: a dipole fixed in the board frame, which the magnetometer reads as a constant
// board-frame offset that turns with the board.
struct BoardMagnetSpec {
  Vec3 offset_b_m = Vec3(0.03, 0, 0);    // position relative to the magnetometer, board frame (m)
  Vec3 moment_b_Am2 = Vec3::Zero();      // magnetic moment, board frame (A m^2)
  double start_s = 0.0;                  // attached (s)
  double end_s = 1e7;                    // removed (s)
  template <class V> void visit(V& v) {
    v("offset_b_m", offset_b_m, "position relative to the magnetometer, board frame (m)");
    v("moment_b_Am2", moment_b_Am2, "magnetic moment, board frame (A m^2)");
    v("start_s", start_s, "time it is attached (s)", 0.0, 1e7);
    v("end_s", end_s, "time it is removed (s)", 0.0, 1e7);
  }
};

struct MagneticSpec {
  EnvironmentSpec environment;  // the place's own perturbation of the Earth field (unlabelled)
  std::vector<DipoleSpec> dipoles;
  std::vector<LineSourceSpec> structures;
  std::vector<MovingDipoleSpec> moving;
  std::vector<BoardMagnetSpec> board_magnets;
  double label_threshold_deg = 2.0;  // a sample is "disturbed" when the heading error exceeds this (deg)
  template <class V> void visit(V& v) {
    v("environment", environment, "the place's perturbation of the Earth field: none, outdoor, indoor, industrial, or {kind, ...}");
    v("dipoles", dipoles, "static dipoles (closed-form dipole field)");
    v("structures", structures, "extended steel structures (lines of dipoles)");
    v("moving", moving, "moving sources (passing tram, elevator)");
    v("board_magnets", board_magnets, "magnets carried on the board");
    v("label_threshold_deg", label_threshold_deg, "heading error that labels a sample disturbed (deg)", 0.01, 180.0);
  }
};

// The recorder that writes the board's lines (the seed's Palm over a serial link).
struct RecorderSpec {
  double damaged_line_rate = 0.0;  // fraction of lines garbled on the way (1): truncated, a bad digit, a lost field
  bool imu_csv = true;             // also write imu.csv: the log in SI units through the datasheet
  template <class V> void visit(V& v) {
    v("damaged_line_rate", damaged_line_rate, "fraction of lines garbled on the way (1)", 0.0, 0.5);
    v("imu_csv", imu_csv, "also write imu.csv (the log in SI units, through the datasheet)");
  }
};

// Which board records: a preset, and optionally the physical unit. Recordings that name the
// same unit (and seed) are made with one board: its manufacturing errors are the same, its
// turn-on bias is drawn anew at each power-up (common/random_stream.h, RecordingSeeds).
// `board: NAME` is short for `board: {preset: NAME}`, a board of the recording's own.
struct BoardSetting {
  std::string preset = "thesis2006";  // board preset (sensormodel/boards/NAME.yaml)
  std::string unit;                   // physical board shared with other recordings; empty: this recording's own
  void from_scalar(const std::string& name) { preset = name; }
  template <class V> void visit(V& v) {
    v("preset", preset, "board preset (sensormodel/boards/NAME.yaml)");
    v("unit", unit, "name of the physical board, shared by recordings that give the same name; empty: the recording's own");
  }
};

struct SensorSpec {
  BoardSetting board;                // board preset and unit
  double date_year = 2026.0;         // decimal year of the recording, for the magnetic model (yr)
  GnssSpec gnss;
  MagneticSpec magnetic;
  RecorderSpec recorder;
  template <class V> void visit(V& v) {
    v("board", board, "the board: a preset name, or {preset, unit}");
    v("date_year", date_year, "decimal year of the recording, for WMM2025 (valid 2025-2030)", 2025.0, 2030.0);
    v("gnss", gnss, "GNSS receiver");
    v("magnetic", magnetic, "magnetic disturbances");
    v("recorder", recorder, "the recorder: damaged lines, SI CSV");
  }
};

// Checks what the declaration's ranges cannot (outage times); errors name the file, line and
// key. root: the scenario file's YAML.
void validate_sensors(const SensorSpec& sensors, const YAML::Node& root, const std::string& file);

}  // namespace navbench::sensormodel

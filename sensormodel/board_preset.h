#pragma once
// A board preset file (sensormodel/boards/NAME.yaml): the datasheet an estimator may read,
// and the distributions of the board's true errors, which only the sensor model sees.
#include <filesystem>
#include <string>
#include <vector>

#include "common/board_datasheet.h"

namespace navbench::sensormodel {

// A triad's true imperfections. "input units" are the sensor's: g (accelerometer), deg/s
// (gyro), uT (magnetometer). Every term defaults to 0 (absent); the realised values of a run
// go into the answer key.
struct TriadErrors {
  double noise_sigma_counts = 0.0;         // white noise per sample, 1 sigma (counts)
  double turn_on_bias_sigma_counts = 0.0;  // offset drawn per power-up, 1 sigma (counts)
  double scale_error_sigma = 0.0;          // relative sensitivity error per axis, 1 sigma (1)
  double noise_density = 0.0;              // white noise density (input units per sqrt(Hz)): Allan N
  double bias_instability = 0.0;           // flicker bias, Allan floor / 0.664 (input units): Allan B
  double random_walk = 0.0;                // bias random walk (input units per sqrt(s)): Allan K
  double misalignment_sigma_rad = 0.0;     // axis misalignment / cross-axis sensitivity, per element (rad)
  double nonlinearity_rel = 0.0;           // quadratic deviation at full scale, fraction of range (1)
  double g_sensitivity = 0.0;              // gyro: rate per specific force, per element (deg/s per g)
  double bandwidth_hz = 0.0;               // first-order low-pass corner of the sensor (Hz); 0 = none
  double bias_temp_coeff = 0.0;            // bias change per degC, 1 sigma per axis (input units per degC)
  double scale_temp_coeff = 0.0;           // sensitivity change per degC, 1 sigma per axis (1 per degC)
  double scale_temp_coeff_mean = 0.0;      // sensitivity change per degC common to all parts (1 per degC)
  double temp_coeff_rel_sigma = 0.0;       // eq 4.7 coefficient of a board around the datasheet's, 1 sigma per axis (1)
  double temp_ref_degC = 25.0;             // temperature the two coefficients refer to (degC)
  double hard_iron_sigma = 0.0;            // magnetometer: board-fixed field offset per axis, 1 sigma (uT)
  double soft_iron_sigma = 0.0;            // magnetometer: symmetric soft-iron matrix, per element (1)
  template <class V> void visit(V& v) {
    v("noise_sigma_counts", noise_sigma_counts, "white noise per sample, 1 sigma (counts)", 0.0, 1e4);
    v("turn_on_bias_sigma_counts", turn_on_bias_sigma_counts, "offset drawn per power-up, 1 sigma (counts)", 0.0, 1e4);
    v("scale_error_sigma", scale_error_sigma, "relative sensitivity error per axis, 1 sigma (1)", 0.0, 1.0);
    v("noise_density", noise_density, "white noise density (input units per sqrt(Hz))", 0.0, 1e3);
    v("bias_instability", bias_instability, "flicker bias instability, Allan floor / 0.664 (input units)", 0.0, 1e3);
    v("random_walk", random_walk, "bias random walk (input units per sqrt(s))", 0.0, 1e3);
    v("misalignment_sigma_rad", misalignment_sigma_rad, "axis misalignment and cross-axis sensitivity per element (rad)", 0.0, 0.5);
    v("nonlinearity_rel", nonlinearity_rel, "quadratic deviation at full scale, fraction of the range (1)", 0.0, 0.5);
    v("g_sensitivity", g_sensitivity, "gyro rate per specific force, per element (deg/s per g)", 0.0, 100.0);
    v("bandwidth_hz", bandwidth_hz, "first-order low-pass corner (Hz); 0 = none", 0.0, 1e5);
    v("bias_temp_coeff", bias_temp_coeff, "bias change per degC, 1 sigma per axis (input units per degC)", 0.0, 1e3);
    v("scale_temp_coeff", scale_temp_coeff, "sensitivity change per degC, 1 sigma per axis (1/degC)", 0.0, 1.0);
    v("scale_temp_coeff_mean", scale_temp_coeff_mean, "sensitivity change per degC common to all parts of the type (1/degC)", -1.0, 1.0);
    v("temp_coeff_rel_sigma", temp_coeff_rel_sigma, "eq 4.7 coefficient of a board around the datasheet's, 1 sigma per axis (1)", 0.0, 1.0);
    v("temp_ref_degC", temp_ref_degC, "temperature of zero temperature error (degC)", -100.0, 200.0);
    v("hard_iron_sigma", hard_iron_sigma, "magnetometer: board-fixed field offset per axis (uT)", 0.0, 1e4);
    v("soft_iron_sigma", soft_iron_sigma, "magnetometer: symmetric soft-iron matrix per element (1)", 0.0, 0.5);
  }
};

struct TemperatureErrors {
  double noise_sigma_counts = 0.0;  // white noise of the temperature channel (counts)
  template <class V> void visit(V& v) {
    v("noise_sigma_counts", noise_sigma_counts, "white noise per sample, 1 sigma (counts)", 0.0, 1e4);
  }
};

struct GasChannels {
  std::vector<double> mean_counts{548, 617};  // mean reading of gas sensors 1 and 2 (counts)
  double noise_sigma_counts = 3.0;            // white noise (counts)
  template <class V> void visit(V& v) {
    v("mean_counts", mean_counts, "mean reading of gas sensors 1 and 2 (counts)");
    v("noise_sigma_counts", noise_sigma_counts, "white noise per sample, 1 sigma (counts)", 0.0, 1e4);
  }
};

// The board's sample clock: its rate is off by a drawn ppm error, and each sample is taken
// with a little timing jitter.
struct ClockErrors {
  double rate_ppm_sigma = 0.0;  // sample-rate error drawn per power-up, 1 sigma (ppm)
  double jitter_s = 0.0;        // sampling-instant jitter, 1 sigma (s)
  template <class V> void visit(V& v) {
    v("rate_ppm_sigma", rate_ppm_sigma, "sample-rate error drawn per power-up, 1 sigma (ppm)", 0.0, 1e5);
    v("jitter_s", jitter_s, "sampling-instant jitter, 1 sigma (s)", 0.0, 0.1);
  }
};

struct BoardErrors {
  TriadErrors accel, gyro, mag;
  ClockErrors clock;
  TemperatureErrors temperature;
  GasChannels gas;
  template <class V> void visit(V& v) {
    v("accel", accel, "accelerometer errors");
    v("gyro", gyro, "gyro errors");
    v("mag", mag, "magnetometer errors");
    v("temperature", temperature, "temperature channel errors");
    v("gas", gas, "gas sensor channels (not used for navigation)");
    v("clock", clock, "sample clock");
  }
};

struct BoardPreset {
  std::string name;
  std::string description;
  BoardDatasheet datasheet;
  BoardErrors errors;
  template <class V> void visit(V& v) {
    v("name", name, "preset name");
    v("description", description, "what board this is");
    v("datasheet", datasheet, "nominal values an estimator may use");
    v("errors", errors, "distributions of the true errors");
  }
};

BoardPreset load_board_preset(const std::filesystem::path& path);
BoardPreset load_board_preset_by_name(const std::string& name);
std::vector<std::string> list_board_presets();

}  // namespace navbench::sensormodel

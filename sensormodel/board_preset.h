#pragma once
// A board preset file (sensormodel/boards/NAME.yaml): the datasheet an estimator may read,
// and the distributions of the board's true errors, which only the sensor model sees.
#include <filesystem>
#include <string>
#include <vector>

#include "common/board_datasheet.h"

namespace navbench::sensormodel {

struct TriadErrors {
  double noise_sigma_counts = 0.0;         // white noise per sample, 1 sigma (counts)
  double turn_on_bias_sigma_counts = 0.0;  // offset drawn per power-up, 1 sigma (counts)
  double scale_error_sigma = 0.0;          // relative sensitivity error per axis, 1 sigma (1)
  template <class V> void visit(V& v) {
    v("noise_sigma_counts", noise_sigma_counts, "white noise per sample, 1 sigma (counts)", 0.0, 1e4);
    v("turn_on_bias_sigma_counts", turn_on_bias_sigma_counts, "offset drawn per power-up, 1 sigma (counts)", 0.0, 1e4);
    v("scale_error_sigma", scale_error_sigma, "relative sensitivity error per axis, 1 sigma (1)", 0.0, 1.0);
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

struct BoardErrors {
  TriadErrors accel, gyro, mag;
  TemperatureErrors temperature;
  GasChannels gas;
  template <class V> void visit(V& v) {
    v("accel", accel, "accelerometer errors");
    v("gyro", gyro, "gyro errors");
    v("mag", mag, "magnetometer errors");
    v("temperature", temperature, "temperature channel errors");
    v("gas", gas, "gas sensor channels (not used for navigation)");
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

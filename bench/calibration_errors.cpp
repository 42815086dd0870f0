#include "bench/calibration_errors.h"

#include "common/board_datasheet.h"
#include "common/frames.h"

namespace navbench::bench {
namespace {

// The true signal of a triad (the magnetometer's is not a mean-input datum).
Vec3 mean_input(const std::string& triad, const MeanInputs& truth) {
  return triad == "accel" ? truth.f_b_mps2 : triad == "gyro" ? truth.omega_b_rads : Vec3(Vec3::Zero());
}

// SI units in one of the answer key's "counts per unit" units: g, deg/s, uT.
double si_per_key_unit(const std::string& triad) {
  if (triad == "accel") return kStandardGravity_mps2;
  if (triad == "gyro") return kRadPerDeg;
  return 1.0;
}

}  // namespace

MeanInputs mean_inputs(const Truth& truth) {
  MeanInputs m;
  for (const auto& s : truth.samples) {
    m.f_b_mps2 += s.f_b;
    m.omega_b_rads += s.omega_b;
  }
  if (!truth.samples.empty()) {
    m.f_b_mps2 /= static_cast<double>(truth.samples.size());
    m.omega_b_rads /= static_cast<double>(truth.samples.size());
  }
  return m;
}

std::vector<AxisCalibrationError> calibration_errors(const estimator::Calibration& calibration, const nlohmann::json& meta,
                                                     const MeanInputs& truth) {
  std::vector<AxisCalibrationError> out;
  if (!meta.is_object() || !meta.contains("answer_key")) return out;
  const auto& key = meta["answer_key"];
  const std::pair<const char*, const std::optional<estimator::TriadCalibration>*> triads[] = {
      {"accel", &calibration.accel}, {"gyro", &calibration.gyro}, {"mag", &calibration.mag}};
  for (const auto& [name, estimated] : triads) {
    if (!*estimated || !key.contains(name)) continue;
    const estimator::TriadCalibration& c = **estimated;
    const Vec3 mean = c.datum == estimator::BiasDatum::kMeanInput ? mean_input(name, truth) : Vec3(Vec3::Zero());
    const double unit = si_per_key_unit(name);
    for (int a = 0; a < 3; ++a) {
      const double counts_per_key_unit = key[name]["counts_per_unit"][a].get<double>();
      AxisCalibrationError e;
      e.triad = name;
      e.axis = "xyz"[a];
      e.estimated_scale = c.scale_si_per_count[a];
      e.true_scale = unit / counts_per_key_unit;
      e.estimated_bias_counts = c.bias_counts[a];
      e.true_bias_counts = key[name]["zero_counts"][a].get<double>() + counts_per_key_unit * mean[a] / unit;
      e.scale_sigma = c.scale_sigma_si_per_count[a];
      e.bias_sigma_counts = c.bias_sigma_counts[a];
      out.push_back(e);
    }
  }
  return out;
}

}  // namespace navbench::bench

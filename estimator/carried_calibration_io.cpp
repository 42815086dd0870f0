#include "estimator/carried_calibration_io.h"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/json_file.h"

namespace navbench::estimator {
namespace {

nlohmann::ordered_json triple(const CarriedValue3& v) {
  return {{"value", {v.value.x(), v.value.y(), v.value.z()}}, {"sigma", {v.sigma.x(), v.sigma.y(), v.sigma.z()}}};
}

Vec3 read_vec(const nlohmann::json& j, const std::string& file, const std::string& field, bool non_negative) {
  if (!j.is_array() || j.size() != 3) throw InputError(file, 0, field, "expected [x, y, z]");
  Vec3 v;
  for (int i = 0; i < 3; ++i) {
    const auto& e = j[static_cast<std::size_t>(i)];
    if (!e.is_number() || !std::isfinite(e.get<double>())) throw InputError(file, 0, fmt::format("{}[{}]", field, i), "expected a finite number");
    v[i] = e.get<double>();
    if (non_negative && v[i] < 0) throw InputError(file, 0, fmt::format("{}[{}]", field, i), "a 1-sigma must be >= 0");
  }
  return v;
}

CarriedValue3 read_triple(const nlohmann::json& j, const char* key, const std::string& file) {
  if (!j.contains(key) || !j[key].is_object()) throw InputError(file, 0, key, "missing ({value: [x, y, z], sigma: [x, y, z]})");
  const auto& o = j[key];
  for (const char* part : {"value", "sigma"})
    if (!o.contains(part)) throw InputError(file, 0, fmt::format("{}.{}", key, part), "missing");
  return {read_vec(o["value"], file, std::string(key) + ".value", false), read_vec(o["sigma"], file, std::string(key) + ".sigma", true)};
}

double read_number(const nlohmann::json& j, const char* key, const std::string& file, double lo, double hi) {
  if (!j.contains(key) || !j[key].is_number()) throw InputError(file, 0, key, "expected a number");
  const double v = j[key].get<double>();
  if (!std::isfinite(v) || v < lo || v > hi) throw InputError(file, 0, key, fmt::format("{} is outside [{}, {}]", v, lo, hi));
  return v;
}

}  // namespace

void write_carried_calibration(const std::filesystem::path& path, const CarriedCalibration& c) {
  const nlohmann::ordered_json j = {{"board", c.board},
                                    {"recordings", c.recordings},
                                    {"accel_bias_mps2", triple(c.accel_bias_mps2)},
                                    {"accel_scale_error", triple(c.accel_scale_error)},
                                    {"gyro_bias_rads", triple(c.gyro_bias_rads)},
                                    {"gyro_scale_error", triple(c.gyro_scale_error)},
                                    {"mag_hard_iron_uT", triple(c.mag_hard_iron_uT)},
                                    {"mag_scale_error", triple(c.mag_scale_error)},
                                    {"step_length_m", c.step_length_m},
                                    {"step_length_sigma_m", c.step_length_sigma_m}};
  write_file_atomic(path, j.dump(2) + "\n");
}

CarriedCalibration read_carried_calibration(const std::filesystem::path& path) {
  const std::string file = path.string();
  const nlohmann::json j = read_json_file(path);
  if (!j.is_object()) throw InputError(file, 0, "", "expected a JSON object");
  CarriedCalibration c;
  if (!j.contains("board") || !j["board"].is_string()) throw InputError(file, 0, "board", "expected the board preset's name");
  c.board = j["board"].get<std::string>();
  c.recordings = static_cast<int>(read_number(j, "recordings", file, 1, 1e6));
  c.accel_bias_mps2 = read_triple(j, "accel_bias_mps2", file);
  c.accel_scale_error = read_triple(j, "accel_scale_error", file);
  c.gyro_bias_rads = read_triple(j, "gyro_bias_rads", file);
  c.gyro_scale_error = read_triple(j, "gyro_scale_error", file);
  c.mag_hard_iron_uT = read_triple(j, "mag_hard_iron_uT", file);
  if (j.contains("mag_scale_error")) c.mag_scale_error = read_triple(j, "mag_scale_error", file);
  c.step_length_m = read_number(j, "step_length_m", file, 0.0, 3.0);
  c.step_length_sigma_m = read_number(j, "step_length_sigma_m", file, 0.0, 3.0);
  return c;
}

}  // namespace navbench::estimator

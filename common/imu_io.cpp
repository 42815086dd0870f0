#include "common/imu_io.h"

#include <cmath>
#include <fstream>

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "common/csv.h"
#include "common/error.h"
#include "common/json_file.h"

namespace navbench {

void write_imu_csv(const std::filesystem::path& path, const ImuRecording& recording, const std::string& comment) {
  AtomicFileWriter out(path);
  std::string& text = out.buffer();
  text += "# " + comment + "\n";
  const bool mag = recording.session.has_magnetometer;
  text += mag ? csv_line({"t_s", "f_x_mps2", "f_y_mps2", "f_z_mps2", "omega_x_rads", "omega_y_rads", "omega_z_rads", "b_x_uT", "b_y_uT",
                          "b_z_uT", "valid"})
              : csv_line({"t_s", "f_x_mps2", "f_y_mps2", "f_z_mps2", "omega_x_rads", "omega_y_rads", "omega_z_rads", "valid"});
  for (const ImuSample& s : recording.samples) {
    auto add = [&](double v) {
      append_csv_number(text, v);
      text += ',';
    };
    add(to_seconds(s.t_ns));
    for (int i = 0; i < 3; ++i) add(s.f_b_mps2[i]);
    for (int i = 0; i < 3; ++i) add(s.omega_b_rads[i]);
    if (mag) {
      const Vec3 b = s.b_b_uT.value_or(Vec3::Constant(std::nan("")));
      for (int i = 0; i < 3; ++i) add(b[i]);
    }
    text += s.valid ? "1\n" : "0\n";
    out.flush_if_full();
  }
  out.commit();
}

std::vector<ImuSample> read_imu_csv(const std::filesystem::path& path) {
  const CsvTable table = read_csv(path);
  const int t = table.column("t_s");
  const int f[3] = {table.column("f_x_mps2"), table.column("f_y_mps2"), table.column("f_z_mps2")};
  const int w[3] = {table.column("omega_x_rads"), table.column("omega_y_rads"), table.column("omega_z_rads")};
  const bool has_mag = table.has_column("b_x_uT");
  const int b[3] = {has_mag ? table.column("b_x_uT") : -1, has_mag ? table.column("b_y_uT") : -1, has_mag ? table.column("b_z_uT") : -1};
  const int valid = table.has_column("valid") ? table.column("valid") : -1;
  std::vector<ImuSample> samples;
  samples.reserve(table.rows.size());
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    const long line = table.row_lines[r];
    auto at = [&](int c) { return row[static_cast<std::size_t>(c)]; };
    ImuSample s;
    if (!std::isfinite(at(t)) || at(t) < 0 || at(t) > 1e9) throw InputError(table.file, line, "t_s", "must be a finite time in [0, 1e9] s");
    s.t_ns = from_seconds(at(t));
    if (!samples.empty() && s.t_ns <= samples.back().t_ns)
      throw InputError(table.file, line, "t_s", fmt::format("time {} s does not follow the previous row's", at(t)));
    s.valid = valid < 0 || at(valid) != 0.0;
    for (int i = 0; i < 3; ++i) {
      s.f_b_mps2[i] = at(f[i]);
      s.omega_b_rads[i] = at(w[i]);
    }
    if (has_mag) s.b_b_uT = Vec3(at(b[0]), at(b[1]), at(b[2]));
    // a damaged line may hold anything; an undamaged one must be finite
    const bool finite = s.f_b_mps2.allFinite() && s.omega_b_rads.allFinite() && (!s.b_b_uT || s.b_b_uT->allFinite());
    if (s.valid && !finite) throw InputError(table.file, line, "", "a sample marked valid holds a value that is not finite");
    samples.push_back(s);
  }
  return samples;
}

void write_imu_session(const std::filesystem::path& path, const ImuSession& session) {
  const nlohmann::ordered_json j = {{"format", "navbench imu recording"},
                                    {"source", session.source},
                                    {"citation", session.citation},
                                    {"sample_rate_hz", session.sample_rate_hz},
                                    {"has_magnetometer", session.has_magnetometer}};
  write_file_atomic(path, j.dump(2) + "\n");
}

ImuSession read_imu_session(const std::filesystem::path& path) {
  const std::string file = path.string();
  const nlohmann::json j = read_json_file(path);
  if (!j.is_object()) throw InputError(file, 0, "", "expected a JSON object");
  auto string = [&](const char* key) {
    if (!j.contains(key) || !j[key].is_string()) throw InputError(file, 0, key, "expected a string");
    return j[key].get<std::string>();
  };
  ImuSession s;
  s.source = string("source");
  s.citation = string("citation");
  if (!j.contains("sample_rate_hz") || !j["sample_rate_hz"].is_number()) throw InputError(file, 0, "sample_rate_hz", "expected a number (Hz)");
  s.sample_rate_hz = j["sample_rate_hz"].get<double>();
  if (!std::isfinite(s.sample_rate_hz) || s.sample_rate_hz <= 0 || s.sample_rate_hz > 1e6)
    throw InputError(file, 0, "sample_rate_hz", "must be in (0, 1e6] Hz");
  if (!j.contains("has_magnetometer") || !j["has_magnetometer"].is_boolean()) throw InputError(file, 0, "has_magnetometer", "expected true or false");
  s.has_magnetometer = j["has_magnetometer"].get<bool>();
  return s;
}

ImuRecording read_imu_recording(const std::filesystem::path& dir) {
  ImuRecording rec;
  rec.session = read_imu_session(dir / "imu_session.json");
  rec.samples = read_imu_csv(dir / "imu.csv");
  if (rec.samples.size() < 2) throw InputError((dir / "imu.csv").string(), 0, "", "fewer than two samples");
  if (rec.session.has_magnetometer && !rec.samples.front().b_b_uT)
    throw InputError((dir / "imu.csv").string(), 1, "b_x_uT", "imu_session.json says the sensor has a magnetometer; its columns are missing");
  return rec;
}

}  // namespace navbench

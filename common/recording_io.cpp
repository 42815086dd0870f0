#include "common/recording_io.h"

#include <fstream>

#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "common/csv.h"
#include "common/error.h"

namespace navbench {

void write_reference_points(const std::filesystem::path& path, const std::vector<ReferencePoint>& points) {
  std::string text = csv_line({"t_s", "p_e_m", "p_n_m", "p_u_m", "sigma_m"});
  for (const auto& p : points)
    text += csv_line({csv_number(to_seconds(p.t_ns)), csv_number(p.p_n.x()), csv_number(p.p_n.y()),
                      csv_number(p.p_n.z()), csv_number(p.sigma_m)});
  write_file_atomic(path, text);
}

std::vector<ReferencePoint> read_reference_points(const std::filesystem::path& path) {
  const CsvTable table = read_csv(path);
  const int t = table.column("t_s"), e = table.column("p_e_m"), n = table.column("p_n_m"),
            u = table.column("p_u_m"), s = table.column("sigma_m");
  std::vector<ReferencePoint> points;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    auto at = [&](int c) { return row[static_cast<std::size_t>(c)]; };
    ReferencePoint p{from_seconds(at(t)), {at(e), at(n), at(u)}, at(s)};
    if (!(p.sigma_m >= 0.0)) throw InputError(table.file, table.row_lines[r], "sigma_m", "must be >= 0");
    points.push_back(p);
  }
  return points;
}

void write_session_info(const std::filesystem::path& path, const SessionInfo& info) {
  nlohmann::ordered_json j = {{"board", info.board},
                              {"duration_s", info.duration_s},
                              {"v0_mps", {info.v0_n.x(), info.v0_n.y(), info.v0_n.z()}}};
  if (info.has_origin) {
    j["origin"] = {{"lat_deg", info.origin_lat_deg}, {"lon_deg", info.origin_lon_deg}, {"height_m", info.origin_height_m}};
    j["start_utc_s"] = info.start_utc_s;
    j["date_year"] = info.date_year;
  }
  write_file_atomic(path, j.dump(2) + "\n");
}

SessionInfo read_session_info(const std::filesystem::path& path) {
  std::ifstream in(path);
  const std::string file = path.string();
  if (!in) throw InputError(file, 0, "", "cannot open");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(file, 0, "", e.what());
  }
  SessionInfo info;
  try {
    info.board = j.at("board").get<std::string>();
    info.duration_s = j.at("duration_s").get<double>();
    const auto v0 = j.at("v0_mps").get<std::vector<double>>();
    if (v0.size() != 3) throw InputError(file, 0, "v0_mps", "needs 3 values");
    info.v0_n = {v0[0], v0[1], v0[2]};
    if (j.contains("origin")) {
      info.has_origin = true;
      info.origin_lat_deg = j["origin"].at("lat_deg").get<double>();
      info.origin_lon_deg = j["origin"].at("lon_deg").get<double>();
      info.origin_height_m = j["origin"].at("height_m").get<double>();
      info.start_utc_s = j.value("start_utc_s", 0.0);
      info.date_year = j.value("date_year", info.date_year);
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file, 0, "", e.what());
  }
  if (!(info.duration_s > 0)) throw InputError(file, 0, "duration_s", "must be > 0");
  return info;
}

}  // namespace navbench

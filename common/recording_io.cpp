#include "common/recording_io.h"

#include <cmath>
#include <fstream>
#include <utility>

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "common/csv.h"
#include "common/error.h"
#include "common/json_file.h"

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
    for (const auto& [c, name] : {std::pair{t, "t_s"}, std::pair{e, "p_e_m"}, std::pair{n, "p_n_m"}, std::pair{u, "p_u_m"}, std::pair{s, "sigma_m"}})
      if (!std::isfinite(at(c))) throw InputError(table.file, table.row_lines[r], name, "not a finite number");
    if (!(at(t) >= 0.0 && at(t) < 1e9)) throw InputError(table.file, table.row_lines[r], "t_s", "must be in [0, 1e9) s");
    ReferencePoint p{from_seconds(at(t)), {at(e), at(n), at(u)}, at(s)};
    if (!(p.sigma_m >= 0.0)) throw InputError(table.file, table.row_lines[r], "sigma_m", "must be >= 0");
    points.push_back(p);
  }
  return points;
}

const char* carrier_name(Carrier carrier) {
  switch (carrier) {
    case Carrier::kPedestrian: return "pedestrian";
    case Carrier::kPedestrianFree: return "pedestrian-free";
    case Carrier::kWheeled: return "wheeled";
    case Carrier::kUnstated: break;
  }
  return "";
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
  if (info.carrier != Carrier::kUnstated) j["carrier"] = carrier_name(info.carrier);
  write_file_atomic(path, j.dump(2) + "\n");
}

SessionInfo read_session_info(const std::filesystem::path& path) {
  const std::string file = path.string();
  const nlohmann::json j = read_json_file(path);
  // each field read on its own, so that a wrong type or value names the field
  auto number = [&](const nlohmann::json& parent, const char* key, const std::string& field, double lo, double hi) {
    if (!parent.contains(key)) throw InputError(file, 0, field, "missing");
    const auto& v = parent[key];
    if (!v.is_number()) throw InputError(file, 0, field, "expected a number");
    const double x = v.get<double>();
    if (!std::isfinite(x) || x < lo || x > hi) throw InputError(file, 0, field, fmt::format("{} is outside [{}, {}]", x, lo, hi));
    return x;
  };
  if (!j.is_object()) throw InputError(file, 0, "", "expected a JSON object");
  SessionInfo info;
  if (!j.contains("board") || !j["board"].is_string()) throw InputError(file, 0, "board", "expected the board preset's name");
  info.board = j["board"].get<std::string>();
  info.duration_s = number(j, "duration_s", "duration_s", 1e-3, 1e7);
  if (!j.contains("v0_mps") || !j["v0_mps"].is_array() || j["v0_mps"].size() != 3)
    throw InputError(file, 0, "v0_mps", "expected [east, north, up] (m/s)");
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& v = j["v0_mps"][i];
    const std::string field = fmt::format("v0_mps[{}]", i);
    if (!v.is_number()) throw InputError(file, 0, field, "expected a number");
    const double x = v.get<double>();
    if (!std::isfinite(x) || std::abs(x) > 1e3) throw InputError(file, 0, field, fmt::format("{} is outside [-1000, 1000] m/s", x));
    info.v0_n[static_cast<int>(i)] = x;
  }
  if (j.contains("origin")) {
    const auto& o = j["origin"];
    if (!o.is_object()) throw InputError(file, 0, "origin", "expected {lat_deg, lon_deg, height_m}");
    info.has_origin = true;
    info.origin_lat_deg = number(o, "lat_deg", "origin.lat_deg", -90.0, 90.0);
    info.origin_lon_deg = number(o, "lon_deg", "origin.lon_deg", -180.0, 180.0);
    info.origin_height_m = number(o, "height_m", "origin.height_m", -1e4, 1e5);
    if (j.contains("start_utc_s")) info.start_utc_s = number(j, "start_utc_s", "start_utc_s", 0.0, 86400.0);
    if (j.contains("date_year")) info.date_year = number(j, "date_year", "date_year", 1900.0, 2100.0);
  }
  if (j.contains("carrier")) {
    constexpr const char* kKnown = "\"pedestrian\", \"pedestrian-free\", \"wheeled\" or \"\"";
    if (!j["carrier"].is_string()) throw InputError(file, 0, "carrier", fmt::format("expected {}", kKnown));
    const std::string name = j["carrier"].get<std::string>();
    bool known = false;
    for (const Carrier c : {Carrier::kUnstated, Carrier::kPedestrian, Carrier::kPedestrianFree, Carrier::kWheeled})
      if (name == carrier_name(c)) info.carrier = c, known = true;
    if (!known) throw InputError(file, 0, "carrier", fmt::format("'{}' is not {}", name, kKnown));
  }
  return info;
}

}  // namespace navbench

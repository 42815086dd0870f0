#include "common/earth_field.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include <GeographicLib/MagneticModel.hpp>
#include <fmt/format.h>

#include "common/data_paths.h"
#include "common/error.h"

namespace navbench {
namespace {

constexpr int kDegree = 12;  // WMM: degree and order 12

struct Coefficients {
  std::map<std::pair<int, int>, double> g, h, g_dot, h_dot;  // (n, m) -> nT, nT/yr
};

void append_int32(std::string& out, std::int32_t v) {
  char bytes[4];
  std::memcpy(bytes, &v, 4);  // the machines here are little-endian, as the format is
  out.append(bytes, 4);
}

void append_double(std::string& out, double v) {
  char bytes[8];
  std::memcpy(bytes, &v, 8);
  out.append(bytes, 8);
}

// One set: N, M, then g for m = 0..M (outer), n = m..N (inner), then h for m = 1..M.
void append_set(std::string& out, const std::map<std::pair<int, int>, double>& g,
                const std::map<std::pair<int, int>, double>& h) {
  append_int32(out, kDegree);
  append_int32(out, kDegree);
  auto value = [](const auto& table, int n, int m) {
    const auto it = table.find({n, m});
    return it == table.end() ? 0.0 : it->second;
  };
  for (int m = 0; m <= kDegree; ++m)
    for (int n = m; n <= kDegree; ++n) append_double(out, value(g, n, m));
  for (int m = 1; m <= kDegree; ++m)
    for (int n = m; n <= kDegree; ++n) append_double(out, value(h, n, m));
}

}  // namespace

WmmFiles convert_wmm_cof(const std::filesystem::path& cof_file, const std::string& name) {
  std::ifstream in(cof_file);
  const std::string file = cof_file.string();
  if (!in) throw InputError(file, 0, "", "cannot open");
  std::string line;
  if (!std::getline(in, line)) throw InputError(file, 1, "", "empty file");
  std::istringstream header(line);
  double epoch = 0;
  std::string model, release;
  if (!(header >> epoch >> model >> release)) throw InputError(file, 1, "header", "expected 'epoch model release-date'");
  Coefficients c;
  long line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.rfind("9999", 0) == 0) break;  // end marker
    std::istringstream fields(line);
    int n = 0, m = 0;
    double g, h, g_dot, h_dot;
    if (!(fields >> n >> m >> g >> h >> g_dot >> h_dot))
      throw InputError(file, line_no, "", "expected 'n m g h g_dot h_dot'");
    if (n < 1 || n > kDegree || m < 0 || m > n) throw InputError(file, line_no, "n/m", "degree or order out of range");
    c.g[{n, m}] = g;
    c.h[{n, m}] = h;
    c.g_dot[{n, m}] = g_dot;
    c.h_dot[{n, m}] = h_dot;
  }
  if (c.g.size() != 90) throw InputError(file, line_no, "", fmt::format("expected 90 coefficient lines, found {}", c.g.size()));
  // release date mm/dd/yyyy -> yyyy-mm-dd
  const std::string iso = release.size() == 10 ? release.substr(6, 4) + "-" + release.substr(0, 2) + "-" + release.substr(3, 2) : release;
  const std::string id = (model.size() >= 8 ? model.substr(0, 8) : model + std::string(8 - model.size(), 'A'));
  WmmFiles out;
  out.metadata = fmt::format(
      "WMMF-2\nName {}\nDescription World Magnetic Model {}\nURL https://www.ncei.noaa.gov/products/world-magnetic-model\n"
      "Publisher National Oceanic and Atmospheric Administration\nReleaseDate {}\nConversionDate {}\nDataVersion 1\n"
      "Radius 6371200\nEpoch {}\nMinTime {}\nMaxTime {}\nMinHeight -1000\nMaxHeight 850000\n"
      "# converted by navbench (common/earth_field.cpp) from {}\nID {}\n",
      name, model, iso, iso, epoch, epoch, epoch + 5, cof_file.filename().string(), id);
  std::string& cof = out.coefficients;
  cof.append(id.substr(0, 8));
  append_set(cof, c.g, c.h);
  append_set(cof, c.g_dot, c.h_dot);
  return out;
}

EarthField::EarthField(const std::string& name, const std::filesystem::path& dir) {
  const auto path = dir.empty() ? data_dir() / "magnetic" : dir;
  try {
    model_ = std::make_unique<GeographicLib::MagneticModel>(name, path.string());
  } catch (const GeographicLib::GeographicErr& e) {
    throw InputError((path / (name + ".wmm")).string(), 0, "", e.what());
  }
}

EarthField::~EarthField() = default;

Vec3 EarthField::field_n_uT(double lat_deg, double lon_deg, double height_m, double year) const {
  double east = 0, north = 0, up = 0;  // nT
  (*model_)(year, lat_deg, lon_deg, height_m, east, north, up);
  return Vec3(east, north, up) * 1e-3;
}

}  // namespace navbench

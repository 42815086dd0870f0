#pragma once
// The Earth's magnetic field from the World Magnetic Model through GeographicLib's
// MagneticModel. No Debian package ships WMM2025 in GeographicLib's format, so
// convert_wmm_cof() turns NOAA's WMM.COF into it (data/README.md in ../shared describes
// both formats); the converted files are kept in data/magnetic/.
#include <filesystem>
#include <memory>
#include <string>

#include "common/frames.h"

namespace GeographicLib {
class MagneticModel;
}

namespace navbench {

struct WmmFiles {
  std::string metadata;      // NAME.wmm (text)
  std::string coefficients;  // NAME.wmm.cof (binary, little-endian)
};

// Converts a NOAA WMM .COF file; errors name the file and line.
WmmFiles convert_wmm_cof(const std::filesystem::path& cof_file, const std::string& name);

class EarthField {
 public:
  // Loads NAME.wmm from `dir` (default: data/magnetic of the project).
  explicit EarthField(const std::string& name = "wmm2025", const std::filesystem::path& dir = {});
  ~EarthField();
  EarthField(const EarthField&) = delete;
  EarthField& operator=(const EarthField&) = delete;

  // Field in ENU (uT) at a place and decimal year.
  Vec3 field_n_uT(double lat_deg, double lon_deg, double height_m, double year) const;

 private:
  std::unique_ptr<GeographicLib::MagneticModel> model_;
};

}  // namespace navbench

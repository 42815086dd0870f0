#include "common/normal_gravity.h"

#include <cmath>

#include <GeographicLib/NormalGravity.hpp>

namespace navbench {

double normal_gravity_mps2(double lat_deg, double height_m) {
  double gamma_y = 0, gamma_z = 0;
  GeographicLib::NormalGravity::WGS84().Gravity(lat_deg, height_m, gamma_y, gamma_z);
  return std::hypot(gamma_y, gamma_z);
}

}  // namespace navbench

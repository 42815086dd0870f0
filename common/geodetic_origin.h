#pragma once
// Where on Earth a scenario's ENU frame is: the physics takes gravity there, the sensor model
// the Earth's magnetic field and the GNSS receiver's frame.

namespace navbench {

struct GeodeticOrigin {
  double lat_deg = 47.3769;  // latitude of the ENU origin (deg), default Zurich
  double lon_deg = 8.5417;   // longitude (deg)
  double height_m = 408.0;   // ellipsoidal height (m)
  template <class V> void visit(V& v) {
    v("lat_deg", lat_deg, "latitude of the ENU origin (deg)", -90.0, 90.0);
    v("lon_deg", lon_deg, "longitude of the ENU origin (deg)", -180.0, 180.0);
    v("height_m", height_m, "ellipsoidal height of the origin (m)", -1000.0, 10000.0);
  }
};

}  // namespace navbench

#pragma once
// The magnitude of normal gravity (WGS84 ellipsoid, GeographicLib NormalGravity) at a
// geodetic latitude and ellipsoidal height: what a board at rest there measures (m/s^2).
namespace navbench {

double normal_gravity_mps2(double lat_deg, double height_m);

}  // namespace navbench

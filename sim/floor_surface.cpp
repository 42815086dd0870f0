#include "sim/floor_surface.h"

#include <algorithm>

namespace navbench::sim {
namespace {

// F(x(t)) with its time rates, from F, dF/dx, d2F/dx2 (in a Kin's three fields) at x and the
// coordinate x with its rates
Kin along(const Kin& F, const Kin& x) {
  return {F.p, F.v * x.v, F.a * x.v * x.v + F.v * x.a};
}

}  // namespace

FloorSurface::FloorSurface(double slope_rms_rad, double wavelength_min_m, double wavelength_max_m, RandomStream& rng,
                           const Vec3& origin_n, double yaw_rad)
    : level_(slope_rms_rad == 0.0), origin_n_(origin_n), yaw_rad_(yaw_rad),
      R_fn_(Eigen::AngleAxisd(-yaw_rad, Vec3::UnitZ()).toRotationMatrix()) {
  const auto [lo_m, hi_m] = std::minmax(wavelength_min_m, wavelength_max_m);
  slope_x_ = Wander(slope_rms_rad, 1.0 / hi_m, 1.0 / lo_m, rng);
  slope_y_ = Wander(slope_rms_rad, 1.0 / hi_m, 1.0 / lo_m, rng);
}

FloorSurface::Contact FloorSurface::under(const Vec3& p_n, const Vec3& v_n, const Vec3& a_n, const Kin& yaw_n) const {
  // a level floor (every walker's, the shipped car's) costs the physics step nothing
  if (level_) return {};
  // into the floor's own axes
  const Vec3 p = R_fn_ * (p_n - origin_n_), v = R_fn_ * v_n, a = R_fn_ * a_n;
  const Kin yaw = yaw_n - Kin{yaw_rad_, 0.0, 0.0};
  const Kin x{p.x(), v.x(), a.x()}, y{p.y(), v.y(), a.y()};
  // Wander::integral holds (h, dh/dx, d2h/dx2), Wander::at (s, ds/dx, d2s/dx2)
  Contact c;
  c.height_m = along(slope_x_.integral(x.p), x) + along(slope_y_.integral(y.p), y);
  const Kin sx = along(slope_x_.at(x.p), x), sy = along(slope_y_.at(y.p), y);
  Kin sine, cosine;
  sin_cos_kin(yaw, sine, cosine);
  // the slope along the heading (forward = (cos, sin)) and to its left (lateral = (-sin, cos))
  const Kin forward_slope = sx * cosine + sy * sine;
  const Kin left_slope = sy * cosine - sx * sine;
  // the nose rises with the forward slope: a rotation about y that turns x towards +z is negative
  c.pitch_rad = forward_slope * -1.0;
  c.roll_rad = left_slope;
  return c;
}

FloorSurface ground_under(const PathSpec& path, double slope_rms_mrad, double wavelength_min_m, double wavelength_max_m,
                          std::uint64_t seed, std::string_view stream) {
  if (slope_rms_mrad <= 0.0) return {};
  RandomStream rng(seed, stream);
  return FloorSurface(slope_rms_mrad * 1e-3, wavelength_min_m, wavelength_max_m, rng, path.start, path.yaw_deg * kRadPerDeg);
}

}  // namespace navbench::sim

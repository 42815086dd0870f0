#include "estimator/magnetometer_angles.h"

#include <cmath>

#include "common/frames.h"

namespace navbench::estimator {

double seed_field_angle_deg(double a, double b) {
  if (b > 0) return 90.0 - std::atan(a / b) * kDegPerRad;
  if (b < 0) return 270.0 - std::atan(a / b) * kDegPerRad;
  return a < 0 ? 180.0 : 0.0;
}

SeedAngles seed_magnetometer_angles(const Vec3& b) {
  return {seed_field_angle_deg(b.x(), b.z()), seed_field_angle_deg(b.y(), b.z()), seed_field_angle_deg(b.x(), b.y())};
}

Mat3 seed_rotation(double a, double b, double g) {
  const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b), cg = std::cos(g), sg = std::sin(g);
  Mat3 t;
  t << cb * cg, -cb * sg, sb,                                   //
      ca * sg + sa * sb * cg, ca * cg - sa * sb * sg, -sa * cb,  //
      sa * sg - ca * sb * cg, sa * cg + ca * sb * sg, ca * cb;
  return t;
}

Mat3 triad(const Vec3& f_b, const Vec3& field_b, const Vec3& up_n, const Vec3& field_n) {
  auto frame = [](const Vec3& primary, const Vec3& secondary) {
    const Vec3 t1 = primary.normalized();
    const Vec3 t2 = t1.cross(secondary).normalized();
    Mat3 m;
    m.col(0) = t1;
    m.col(1) = t2;
    m.col(2) = t1.cross(t2);
    return m;
  };
  return frame(up_n, field_n) * frame(f_b, field_b).transpose();
}

}  // namespace navbench::estimator

#include "sensormodel/magnetic_disturbance.h"

#include <cmath>

#include <gtest/gtest.h>

namespace navbench::sensormodel {
namespace {

// Closed form: on the axis B = mu0/(4 pi) 2 m / r^3, in the equatorial plane -mu0/(4 pi) m / r^3.
TEST(MagneticDisturbance, DipoleMatchesTheClosedFormOnAxisAndEquator) {
  const sim::DipoleSpec d{Vec3(1, 2, 3), Vec3(0, 0, 50)};  // 50 A m^2 along up
  const double mu0_over_4pi_uT = 1e-7 * 1e6;
  const Vec3 on_axis = dipole_field_uT(d, Vec3(1, 2, 5));      // r = 2 m along the moment
  EXPECT_NEAR(on_axis.z(), mu0_over_4pi_uT * 2 * 50 / 8.0, 1e-12);
  EXPECT_NEAR(on_axis.head<2>().norm(), 0.0, 1e-12);
  const Vec3 equator = dipole_field_uT(d, Vec3(1, 4, 3));      // r = 2 m across it
  EXPECT_NEAR(equator.z(), -mu0_over_4pi_uT * 50 / 8.0, 1e-12);
  EXPECT_NEAR(equator.head<2>().norm(), 0.0, 1e-12);
  // 1 / r^3: twice as far, an eighth of the field
  EXPECT_NEAR(dipole_field_uT(d, Vec3(1, 2, 7)).z(), on_axis.z() / 8.0, 1e-12);
}

TEST(MagneticDisturbance, FieldsAddUp) {
  sim::MagneticSpec spec;
  spec.dipoles = {{Vec3(0, 0, 0), Vec3(10, 0, 0)}, {Vec3(5, 0, 0), Vec3(0, 3, 1)}};
  const Vec3 p(2, 1, 0.5);
  EXPECT_NEAR((disturbance_field_uT(spec, p) - dipole_field_uT(spec.dipoles[0], p) - dipole_field_uT(spec.dipoles[1], p)).norm(), 0.0,
              1e-15);
}

TEST(MagneticDisturbance, HeadingErrorOfAPerpendicularField) {
  const Vec3 earth(0, 20, -40);  // north 20 uT
  const double t = std::tan(5.0 * 3.14159265358979323846 / 180);
  EXPECT_NEAR(heading_error_deg(earth, Vec3(20 * t, 0, 0)), 5.0, 1e-9);  // east: field turns clockwise from north
  EXPECT_NEAR(heading_error_deg(earth, Vec3(-20 * t, 0, 0)), -5.0, 1e-9);
  EXPECT_NEAR(heading_error_deg(earth, Vec3(0, 0, 30)), 0.0, 1e-12);    // a vertical field turns no compass
}

}  // namespace
}  // namespace navbench::sensormodel

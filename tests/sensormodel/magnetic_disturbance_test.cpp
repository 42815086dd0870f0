#include "sensormodel/magnetic_disturbance.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace navbench::sensormodel {
namespace {

// Closed form: on the axis B = mu0/(4 pi) 2 m / r^3, in the equatorial plane -mu0/(4 pi) m / r^3.
TEST(MagneticDisturbance, DipoleMatchesTheClosedFormOnAxisAndEquator) {
  const sensormodel::DipoleSpec d{Vec3(1, 2, 3), Vec3(0, 0, 50)};  // 50 A m^2 along up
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
  sensormodel::MagneticSpec spec;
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

// A steel structure seen from far away is one dipole of its total moment; close by, its
// field is smooth along it (no 1/r^3 spikes between the dipoles that make it up).
TEST(MagneticDisturbance, ExtendedStructureIsADipoleFromAfarAndSmoothAlongIt) {
  sensormodel::MagneticSpec spec;
  spec.structures = {{Vec3(0, 0, 0), Vec3(4, 0, 0), Vec3(0, 0, 20), 0.1}};  // 4 m beam, 80 A m^2 in all
  const Vec3 far(2, 0, 200);
  const Vec3 single = dipole_field_uT({Vec3(2, 0, 0), Vec3(0, 0, 80)}, far);
  EXPECT_NEAR((disturbance_field_uT(spec, far) - single).norm() / single.norm(), 0.0, 1e-3);
  // its dipoles are close enough to stand for the continuous structure: ten times finer
  // spacing changes the field a metre away by under 1 %
  sensormodel::MagneticSpec fine = spec;
  fine.structures[0].spacing_m = 0.01;
  for (double x = -1.0; x <= 5.0; x += 0.25) {
    const Vec3 p(x, 0.3, 1.0);
    const Vec3 b = disturbance_field_uT(spec, p), b_fine = disturbance_field_uT(fine, p);
    EXPECT_LT((b - b_fine).norm(), 0.01 * b_fine.norm()) << x;
  }
}

// A passing tram: at rest before and after, in between at the smoothstep position, and its
// field at the board is the static dipole's at that position.
TEST(MagneticDisturbance, MovingSourceTravelsBetweenItsEnds) {
  const sensormodel::MovingDipoleSpec tram{Vec3(-50, 8, 0), Vec3(50, 8, 0), Vec3(0, 0, 3000), 10.0, 30.0, 0.0};
  EXPECT_EQ(moving_dipole_position(tram, 0.0), tram.from_m);
  EXPECT_EQ(moving_dipole_position(tram, 40.0), tram.to_m);
  EXPECT_NEAR((moving_dipole_position(tram, 20.0) - Vec3(0, 8, 0)).norm(), 0.0, 1e-12);
  sensormodel::MagneticSpec spec;
  spec.moving = {tram};
  EXPECT_NEAR((disturbance_field_uT(spec, Vec3::Zero(), 20.0) - dipole_field_uT({Vec3(0, 8, 0), tram.moment_Am2}, Vec3::Zero())).norm(),
              0.0, 1e-12);
  // an elevator going back and forth every 60 s: back at its start after each period
  const sensormodel::MovingDipoleSpec elevator{Vec3(0, 0, 0), Vec3(0, 0, 9), Vec3(0, 0, 500), 5.0, 20.0, 60.0};
  EXPECT_NEAR((moving_dipole_position(elevator, 65.0) - elevator.from_m).norm(), 0.0, 1e-9);
  EXPECT_NEAR((moving_dipole_position(elevator, 5.0 + 25.0) - elevator.to_m).norm(), 0.0, 1e-9);
}

// A magnet on the board: a constant field in the board frame, which turns with the board in
// ENU, present only while attached.
TEST(MagneticDisturbance, MagnetOnTheBoardTurnsWithIt) {
  sensormodel::MagneticSpec spec;
  spec.board_magnets = {{Vec3(0.03, 0, 0), Vec3(0.05, 0, 0), 10.0, 20.0}};
  const Quat level = Quat::Identity();
  const Quat turned(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitZ()));
  const Vec3 b0 = disturbance_field_uT(spec, Vec3::Zero(), 15.0, level);
  const Vec3 b1 = disturbance_field_uT(spec, Vec3(5, 5, 0), 15.0, turned);
  EXPECT_NEAR(b0.x(), 0.1 * 2 * 0.05 / std::pow(0.03, 3), 1e-9);  // on its axis: mu0/4pi 2 m / r^3
  EXPECT_NEAR((b1 - turned * b0).norm(), 0.0, 1e-9);
  EXPECT_EQ(disturbance_field_uT(spec, Vec3::Zero(), 25.0, level), Vec3::Zero());
}

}  // namespace
}  // namespace navbench::sensormodel

#include "estimator/magnetometer_angles.h"

#include <cmath>

#include <gtest/gtest.h>

#include "common/frames.h"
#include "common/random_stream.h"

namespace navbench::estimator {
namespace {

TEST(MagnetometerAngles, SeedsCasesAreAtan2InZeroTo360) {
  EXPECT_NEAR(seed_field_angle_deg(1, 1), 45.0, 1e-12);
  EXPECT_NEAR(seed_field_angle_deg(1, -1), 315.0, 1e-12);
  EXPECT_NEAR(seed_field_angle_deg(-1, 1), 135.0, 1e-12);
  EXPECT_EQ(seed_field_angle_deg(-1, 0), 180.0);
  EXPECT_EQ(seed_field_angle_deg(1, 0), 0.0);
  RandomStream rng(4, "angles");
  for (int i = 0; i < 1000; ++i) {
    const double a = rng.normal(), b = rng.normal();
    double expected = std::atan2(b, a) * kDegPerRad;
    if (expected < 0) expected += 360;
    EXPECT_NEAR(seed_field_angle_deg(a, b), expected, 1e-9);
  }
}

// Turning the board about z by d turns the field the other way in the board frame: the
// seed's gamma changes by -d (mod 360).
TEST(MagnetometerAngles, GammaFollowsARotationAboutZ) {
  const Vec3 field_n(1.33, 21.54, -43.28);
  const double d = 30.0;
  const Vec3 b0 = field_n, b1 = Eigen::AngleAxisd(-d * kRadPerDeg, Vec3::UnitZ()) * field_n;
  const double change = std::remainder(seed_magnetometer_angles(b1).gamma_deg - seed_magnetometer_angles(b0).gamma_deg, 360.0);
  EXPECT_NEAR(change, -d, 1e-9);
}

// Eq 2.4 is X(alpha) Y(beta) Z(gamma) multiplied out.
TEST(MagnetometerAngles, Eq24IsTheProductOfTheElementaryRotations) {
  const double a = 0.3, b = -1.1, g = 2.2;
  const Mat3 product = (Eigen::AngleAxisd(a, Vec3::UnitX()) * Eigen::AngleAxisd(b, Vec3::UnitY()) * Eigen::AngleAxisd(g, Vec3::UnitZ()))
                           .toRotationMatrix();
  EXPECT_NEAR((seed_rotation(a, b, g) - product).norm(), 0.0, 1e-14);
  EXPECT_NEAR((seed_rotation(a, b, g) * seed_rotation(a, b, g).transpose() - Mat3::Identity()).norm(), 0.0, 1e-14);
}

TEST(MagnetometerAngles, TriadRecoversTheAttitudeFromExactVectors) {
  RandomStream rng(9, "triad");
  const Vec3 up_n = Vec3::UnitZ(), field_n(1.33, 21.54, -43.28);
  for (int i = 0; i < 100; ++i) {
    const Mat3 R_nb = Quat(rng.normal(), rng.normal(), rng.normal(), rng.normal()).normalized().toRotationMatrix();
    const Vec3 f_b = R_nb.transpose() * (9.81 * up_n), b_b = R_nb.transpose() * field_n;
    EXPECT_NEAR((triad(f_b, b_b, up_n, field_n) - R_nb).norm(), 0.0, 1e-12);
  }
}

}  // namespace
}  // namespace navbench::estimator

// Every measurement model's analytic Jacobian against a central-difference one taken through
// the filter's own error injection (x (+) dx), at a state far from the identity: tilted,
// turned, moving, with biases, scale errors, a GNSS error, a hard iron and a mount pitch.
#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "common/frames.h"
#include "estimator/ins/carrier_level_fusion.h"
#include "estimator/ins/climb_fusion.h"
#include "estimator/ins/gnss_velocity_fusion.h"
#include "estimator/ins/mag_field_fusion.h"
#include "estimator/ins/mag_heading_fusion.h"
#include "estimator/ins/nonholonomic_fusion.h"
#include "estimator/ins/position_fusion.h"
#include "estimator/ins/step_fusion.h"
#include "estimator/ins/tilt_fusion.h"
#include "estimator/ins/zero_motion_fusion.h"

namespace navbench::estimator::ins {
namespace {

NominalState busy_state() {
  NominalState x;
  x.p_n = {12.0, -4.0, 1.5};
  x.v_n = {1.1, 0.7, -0.2};
  x.q_nb = (Quat(Eigen::AngleAxisd(0.9, Vec3::UnitZ())) * Quat(Eigen::AngleAxisd(0.15, Vec3::UnitY())) *
            Quat(Eigen::AngleAxisd(-0.2, Vec3::UnitX()))).normalized();
  x.ba_b = {0.1, -0.2, 0.05};
  x.bg_b = {0.01, -0.02, 0.003};
  x.ka_b = {0.02, -0.01, 0.03};
  x.kg_b = {-0.02, 0.01, 0.015};
  x.step_length_m = 0.72;
  x.gnss_error_n = {0.8, -1.2, 2.0};
  x.hard_iron_b_uT = {3.0, -2.0, 1.0};
  x.mag_scale_b = {0.04, -0.03, 0.02};
  x.mount_pitch_rad = 0.07;
  return x;
}

using Model = std::function<Measurement(const NominalState&)>;

// dh/d(dx) = -d(residual)/d(dx): the residual is z - h(x)
void expect_jacobian_matches(const Model& model, double tolerance = 1e-6) {
  const NominalState x = busy_state();
  const Measurement m = model(x);
  const double eps = 1e-6;
  for (int i = 0; i < kStates; ++i) {
    ErrorVec d = ErrorVec::Zero();
    d[i] = eps;
    const Eigen::VectorXd r_plus = model(inject(x, d)).residual, r_minus = model(inject(x, -d)).residual;
    const Eigen::VectorXd numeric = -(r_plus - r_minus) / (2 * eps);
    for (int r = 0; r < m.rows(); ++r)
      EXPECT_NEAR(m.H(r, i), numeric[r], tolerance * std::max(1.0, std::abs(numeric[r]))) << m.name << " row " << r << " state " << i;
  }
}

TEST(FusionJacobian, GnssPosition) {
  expect_jacobian_matches([](const NominalState& x) { return position_measurement(x, {10, -3, 2}, 0.7, 1.5, true); });
}
TEST(FusionJacobian, GnssVelocity) {
  expect_jacobian_matches([](const NominalState& x) { return gnss_velocity_measurement(x, {1.0, 0.6}, 0.15); });
}
// RMC's course is from north, clockwise: 90 deg is east, 180 deg south.
TEST(FusionModels, CourseOverGroundIsClockwiseFromNorth) {
  EXPECT_TRUE(velocity_over_ground_en(2.0, 90.0).isApprox(Eigen::Vector2d(2.0, 0.0), 1e-12));
  EXPECT_TRUE(velocity_over_ground_en(2.0, 180.0).isApprox(Eigen::Vector2d(0.0, -2.0), 1e-12));
  EXPECT_TRUE(velocity_over_ground_en(std::sqrt(2.0), 315.0).isApprox(Eigen::Vector2d(-1.0, 1.0), 1e-12));
}
TEST(FusionJacobian, ReferencePoint) {
  expect_jacobian_matches([](const NominalState& x) { return position_measurement(x, {10, -3, 2}, 0.02, 0.02, false); });
}
TEST(FusionJacobian, ZeroVelocityAndRate) {
  expect_jacobian_matches([](const NominalState& x) { return zero_velocity_measurement(x, 0.01); });
  expect_jacobian_matches([](const NominalState& x) { return zero_rate_measurement(x, {0.01, 0.0, -0.02}, 1e-3); });
  expect_jacobian_matches([](const NominalState& x) { return level_motion_measurement(x, 0.3); });
}
TEST(FusionJacobian, Tilt) {
  expect_jacobian_matches([](const NominalState& x) { return tilt_measurement(x, {0.5, -0.3, 9.7}, 9.806, 0.05); });
}
TEST(FusionJacobian, NonholonomicWheeledAndWalker) {
  expect_jacobian_matches([](const NominalState& x) { return nonholonomic_measurement(x, true, 0.3, 0.01); });
  expect_jacobian_matches([](const NominalState& x) { return nonholonomic_measurement(x, false, 0.25, 0.0); });
}
TEST(FusionJacobian, CarrierLevel) {
  expect_jacobian_matches([](const NominalState& x) { return carrier_level_measurement(x, 0.01); });
}

// The mount: a carrier standing level has its x axis horizontal at the mount pitch found for
// the board's attitude, and rolling along that axis it has no velocity across it, while the
// board's own z axis, pitched against it, sees the speed times the mount's sine.
TEST(FusionModels, MountPitchLevelsTheCarrierAndCarriesItsPath) {
  NominalState x = busy_state();
  x.mount_pitch_rad = level_mount_pitch_rad(x.q_nb);
  EXPECT_NEAR(carrier_forward_n(x).z(), 0.0, 1e-12);
  EXPECT_LT(carrier_level_measurement(x, 0.01).residual.norm(), 1e-12);
  // busy_state's board points its x 0.15 rad down (about y, after a roll of -0.2 rad about x):
  // the carrier's x sits that far up in the board's axes, less the roll's share
  EXPECT_NEAR(x.mount_pitch_rad, -std::atan(std::tan(0.15) / std::cos(0.2)), 1e-12);
  x.v_n = 1.5 * carrier_forward_n(x);
  EXPECT_LT(nonholonomic_measurement(x, true, 0.3, 0.01).residual.norm(), 1e-12);
  const Vec3 v_b = x.q_nb.conjugate() * x.v_n;
  EXPECT_NEAR(v_b.z(), -1.5 * std::sin(x.mount_pitch_rad), 1e-12);
  EXPECT_NEAR(v_b.y(), 0.0, 1e-12);
}
TEST(FusionJacobian, MagnetometerHeadingAndField) {
  const Vec3 b_meas(18.0, -9.0, -40.0), field_n(1.3, 21.5, -43.3);
  expect_jacobian_matches([&](const NominalState& x) { return mag_heading_measurement(x, b_meas, 1.51, 0.05); });
  expect_jacobian_matches([&](const NominalState& x) { return mag_field_measurement(x, b_meas, field_n, 1.5); });
}
TEST(FusionJacobian, StepSpeed) {
  expect_jacobian_matches([](const NominalState& x) { return step_speed_measurement(x, 1.8, 0.15); });
  // on a flight of stairs the tread is fixed: the step length state plays no part
  expect_jacobian_matches([](const NominalState& x) { return flight_step_speed_measurement(x, 0.29, 1.8, 0.15); });
}

// A wheeled board: sideways it swings through turns, along its z only the body's pitch times
// the speed and the suspension move it, and the ground's slope times the speed lifts it in ENU.
TEST(FusionModels, WheeledNoiseGrowsWithTheSpeed) {
  NominalState x = busy_state();
  const Measurement m = nonholonomic_measurement(x, true, 0.3, 0.02);
  EXPECT_DOUBLE_EQ(m.R(0, 0), 0.3 * 0.3);
  EXPECT_DOUBLE_EQ(m.R(1, 1), 0.02 * 0.02);
  x.v_n = Vec3(3.0, -4.0, 0.7);  // 5 m/s over the ground; the vertical speed plays no part
  EXPECT_NEAR(speed_scaled_sigma_mps(x, 0.01, 0.005), std::hypot(0.005, 0.05), 1e-15);
  x.v_n.setZero();
  EXPECT_DOUBLE_EQ(speed_scaled_sigma_mps(x, 0.01, 0.005), 0.005);  // at rest, the suspension only
}

// The acceleration along the track: a level board facing north-east, moving that way, reads
// gravity on z and its speeding up on x; the bias and scale it has are taken out first.
TEST(FusionModels, AlongTrackAccelerationIsTheForceLessGravityAlongTheTrack) {
  NominalState x;
  x.q_nb = Quat(Eigen::AngleAxisd(std::atan2(1.0, 1.0), Vec3::UnitZ()));
  x.ba_b = {0.2, -0.1, 0.3};
  x.ka_b = {0.02, 0.0, -0.01};
  const Vec3 g_n(0, 0, -9.806), a_b(1.5, 0.0, 0.0);
  const Vec3 f_meas_b = (Vec3::Ones() + x.ka_b).cwiseProduct(a_b + x.q_nb.conjugate() * -g_n) + x.ba_b;
  x.v_n = x.q_nb * Vec3(3.0, 0, 0);
  EXPECT_NEAR(along_track_acceleration_mps2(x, f_meas_b, g_n), 1.5, 1e-12);
  x.v_n = -x.v_n;  // the same force rolling backwards slows it down
  EXPECT_NEAR(along_track_acceleration_mps2(x, f_meas_b, g_n), -1.5, 1e-12);
  x.v_n = x.q_nb * Vec3(0.05, 0, 0);  // too slow for the track to have a direction
  EXPECT_EQ(along_track_acceleration_mps2(x, f_meas_b, g_n), 0.0);
}

// A measurement that agrees with the state leaves a zero residual: the models predict what
// they should (the true field seen through the attitude, gravity at rest, the position).
TEST(FusionModels, ResidualIsZeroWhenTheMeasurementAgrees) {
  NominalState x = busy_state();
  const Vec3 field_n(1.3, 21.5, -43.3);
  const Vec3 b_meas = (Vec3::Ones() + x.mag_scale_b).cwiseProduct(x.q_nb.conjugate() * field_n) + x.hard_iron_b_uT;
  EXPECT_LT(mag_field_measurement(x, b_meas, field_n, 1.0).residual.norm(), 1e-12);
  EXPECT_LT((earth_field_b(x, b_meas) - x.q_nb.conjugate() * field_n).norm(), 1e-12);
  const Vec3 b_earth = x.q_nb.conjugate() * field_n;
  EXPECT_NEAR(mag_heading_measurement(x, b_earth, std::atan2(field_n.y(), field_n.x()), 0.05).residual[0], 0.0, 1e-12);
  const Vec3 f_rest = (Vec3::Ones() + x.ka_b).cwiseProduct(x.q_nb.conjugate() * Vec3(0, 0, 9.806)) + x.ba_b;
  EXPECT_LT(tilt_measurement(x, f_rest, 9.806, 0.05).residual.norm(), 1e-12);
  EXPECT_LT(position_measurement(x, x.p_n + x.gnss_error_n, 1, 1, true).residual.norm(), 1e-12);
  const Eigen::Vector2d v_en = x.v_n.head<2>();
  const double course_deg = std::atan2(v_en.x(), v_en.y()) * kDegPerRad;
  EXPECT_LT(gnss_velocity_measurement(x, velocity_over_ground_en(v_en.norm(), course_deg), 0.15).residual.norm(), 1e-12);
  x.v_n = 1.2 * carrier_forward_n(x);  // straight along the carrier's x
  EXPECT_LT(nonholonomic_measurement(x, true, 0.3, 0.01).residual.norm(), 1e-12);
  EXPECT_NEAR(step_speed_measurement(x, x.v_n.head<2>().norm() / x.step_length_m, 0.1).residual[0], 0.0, 1e-12);
}

}  // namespace
}  // namespace navbench::estimator::ins

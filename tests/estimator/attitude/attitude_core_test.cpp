// The attitude core against closed-form cases: a still sensor with a gyro bias, a steady
// turn, and the magnetometer pulling a wrong start heading back; the low-pass's DC gain.
#include <gtest/gtest.h>

#include <cmath>

#include "common/frames.h"
#include "estimator/attitude/attitude_core.h"
#include "estimator/attitude/butterworth_lowpass.h"

namespace navbench::estimator {
namespace {

constexpr double kStep_s = 0.01;

double heading_deg(const Quat& q) {
  const Vec3 x = q * Vec3::UnitX();
  return std::atan2(x.y(), x.x()) / kRadPerDeg;
}

TEST(ButterworthLowpass, PassesAConstantAndSettlesOnAStep) {
  ButterworthLowpass<1> lp(1.0, kStep_s);
  Eigen::Matrix<double, 1, 1> x(2.0);
  for (int i = 0; i < 50; ++i) lp.step(x);
  EXPECT_NEAR(lp.value()(0), 2.0, 1e-12);  // mean during the warm-up, then steady state
  x(0) = 5.0;
  for (int i = 0; i < 2000; ++i) lp.step(x);
  EXPECT_NEAR(lp.value()(0), 5.0, 1e-6);
}

TEST(AttitudeCore, AStillSensorFindsItsGyroBiasAndDoesNotDrift) {
  AttitudeCore core({}, kStep_s);
  const Vec3 bias_b(0.4 * kRadPerDeg, -0.3 * kRadPerDeg, 0.5 * kRadPerDeg);
  const Vec3 f_b(0, 0, 9.81), b_b(0, 20, -40);  // level, facing north (field along +y)
  for (int i = 0; i < 3000; ++i) core.update(bias_b, f_b, &b_b, kStep_s);
  EXPECT_LT((core.gyro_bias_b_rads() - bias_b).norm() / kRadPerDeg, 0.01);
  EXPECT_TRUE(core.at_rest());
  EXPECT_LT(std::abs(heading_deg(core.q_nb())), 0.5);
  EXPECT_LT((core.q_nb() * Vec3::UnitZ() - Vec3::UnitZ()).norm(), 1e-3);
}

TEST(AttitudeCore, SixDFollowsASteadyTurnWithTheGyroAlone) {
  AttitudeCoreOptions options;
  options.use_magnetometer = false;
  AttitudeCore core(options, kStep_s);
  const double rate = 20.0 * kRadPerDeg;  // about up, 10 s: 200 deg
  Quat q_true = Quat::Identity();
  const Vec3 field_n(0, 20, -40);
  for (int i = 0; i < 1000; ++i) {
    q_true = (q_true * Quat(Eigen::AngleAxisd(rate * kStep_s, Vec3::UnitZ()))).normalized();
    const Vec3 f_b = q_true.conjugate() * Vec3(0, 0, 9.81), b_b = q_true.conjugate() * field_n;
    core.update(Vec3(0, 0, rate), f_b, &b_b, kStep_s);
  }
  EXPECT_NEAR(std::remainder(heading_deg(core.q_nb()) - heading_deg(q_true), 360.0), 0.0, 0.5);
}

TEST(AttitudeCore, TheMagnetometerTurnsAWrongHeadingBack) {
  // the gyro says the sensor turned 30 deg that it did not turn: the field pulls it back
  AttitudeCore core({}, kStep_s);
  const Vec3 f_b(0, 0, 9.81), b_b(0, 20, -40);
  for (int i = 0; i < 100; ++i) core.update(Vec3::Zero(), f_b, &b_b, kStep_s);
  for (int i = 0; i < 100; ++i) core.update(Vec3(0, 0, 30.0 * kRadPerDeg), f_b, &b_b, kStep_s);  // 1 s at 30 deg/s
  const double off = std::abs(heading_deg(core.q_nb()));
  EXPECT_GT(off, 20.0);
  for (int i = 0; i < 6000; ++i) core.update(Vec3::Zero(), f_b, &b_b, kStep_s);  // 60 s, tau 9 s
  EXPECT_LT(std::abs(heading_deg(core.q_nb())), 0.5);
}

// A magnet near the sensor: the field turns 40 deg and grows by 50 % while the sensor does
// not move. The norm test pauses the heading correction, so the heading stays.
TEST(AttitudeCore, AStrongDisturbanceDoesNotTurnTheHeading) {
  AttitudeCore core({}, kStep_s);
  const Vec3 f_b(0, 0, 9.81), b_b(0, 20, -40);
  for (int i = 0; i < 1000; ++i) core.update(Vec3::Zero(), f_b, &b_b, kStep_s);
  const Vec3 disturbed = 1.5 * (Quat(Eigen::AngleAxisd(40 * kRadPerDeg, Vec3::UnitZ())) * b_b);
  for (int i = 0; i < 2000; ++i) core.update(Vec3::Zero(), f_b, &disturbed, kStep_s);
  EXPECT_TRUE(core.field_disturbed());
  EXPECT_LT(std::abs(heading_deg(core.q_nb())), 1.0);
  // undisturbed again: trusted again, still north
  for (int i = 0; i < 200; ++i) core.update(Vec3::Zero(), f_b, &b_b, kStep_s);
  EXPECT_FALSE(core.field_disturbed());
  EXPECT_LT(std::abs(heading_deg(core.q_nb())), 1.0);
}

}  // namespace
}  // namespace navbench::estimator

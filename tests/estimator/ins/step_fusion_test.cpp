// The walker's step speed as its mean over the last step: the surge within a step, which the
// speed at one instant reads as step length, leaves no residual over a whole step, and the
// Jacobian is that of a velocity error shared by the step's samples and of the step length.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "estimator/ins/step_fusion.h"

namespace navbench::estimator::ins {
namespace {

constexpr double kStepSample_s = 0.01;
constexpr double kCadenceHz = 2.0, kStepLength_m = 0.65;

// walking north-east at 1.3 m/s (0.65 m steps at 2 Hz), surging 0.15 m/s once a step
Vec3 surging_velocity(double t_s) {
  const double speed = kStepLength_m * kCadenceHz + 0.15 * std::sin(2.0 * std::numbers::pi * kCadenceHz * t_s);
  return Vec3(std::sqrt(0.5), std::sqrt(0.5), 0.0) * speed;
}

TEST(StepFusion, ASurgeOverAWholeStepLeavesNoResidual) {
  const auto n = static_cast<std::size_t>(std::round(1.0 / kCadenceHz / kStepSample_s));
  RecentMotion motion(300);
  double worst_instant = 0.0, worst_mean = 0.0;
  for (int k = 0; k < 400; ++k) {
    motion.push(surging_velocity(k * kStepSample_s));
    if (motion.size() < n) continue;
    NominalState x;
    x.v_n = surging_velocity(k * kStepSample_s);
    x.step_length_m = kStepLength_m;
    worst_instant = std::max(worst_instant, std::abs(step_speed_measurement(x, kCadenceHz, 0.15).residual[0]));
    worst_mean = std::max(worst_mean, std::abs(step_mean_speed_measurement(motion, n, kStepLength_m, kCadenceHz, 0.15).residual[0]));
  }
  EXPECT_GT(worst_instant, 0.14);  // the instant sees the whole surge
  EXPECT_LT(worst_mean, 1e-9);     // a whole step's mean none of it
}

TEST(StepFusion, MeanSpeedJacobianIsTheSharedVelocityErrorAndTheStepLength) {
  RecentMotion motion(200);
  for (int k = 0; k < 150; ++k) motion.push(surging_velocity(k * kStepSample_s));
  const std::size_t n = 50;
  const double length_m = 0.6, eps = 1e-6;
  const Measurement m = step_mean_speed_measurement(motion, n, length_m, kCadenceHz, 0.15);
  for (int axis = 0; axis < 3; ++axis) {
    Vec3 d = Vec3::Zero();
    d[axis] = eps;
    RecentMotion plus = motion, minus = motion;
    plus.correct(d);
    minus.correct(-d);
    const double numeric = -(step_mean_speed_measurement(plus, n, length_m, kCadenceHz, 0.15).residual[0] -
                             step_mean_speed_measurement(minus, n, length_m, kCadenceHz, 0.15).residual[0]) / (2 * eps);
    EXPECT_NEAR(m.H(0, kV + axis), numeric, 1e-7) << axis;
  }
  const double numeric_step = -(step_mean_speed_measurement(motion, n, length_m + eps, kCadenceHz, 0.15).residual[0] -
                                step_mean_speed_measurement(motion, n, length_m - eps, kCadenceHz, 0.15).residual[0]) / (2 * eps);
  EXPECT_NEAR(m.H(0, kStep), numeric_step, 1e-7);
  EXPECT_DOUBLE_EQ(m.R(0, 0), 0.15 * 0.15);
  EXPECT_EQ(m.H.leftCols(kV).norm() + m.H.middleCols(kV + 3, kStep - kV - 3).norm() + m.H.rightCols(kStates - kStep - 1).norm(), 0.0);
}

}  // namespace
}  // namespace navbench::estimator::ins

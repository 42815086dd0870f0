// The walker's stride-mean vertical speed: a bob over a whole stride leaves no residual, the
// filter's corrections reach the samples already held, and the window holds the newest.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "estimator/ins/stride_fusion.h"
#include "estimator/ins/zero_motion_fusion.h"

namespace navbench::estimator::ins {
namespace {

constexpr double kSample_s = 0.01;

// a walker on level ground at 1.3 m/s, bobbing 0.2 m/s at 1.8 steps per second
Vec3 bobbing_velocity(double t_s) { return {1.3, 0.0, 0.2 * std::sin(2.0 * std::numbers::pi * 1.8 * t_s)}; }

TEST(StrideFusion, ABobOverAWholeStrideLeavesNoResidual) {
  const double stride_s = 2.0 / 1.8;
  const auto n = static_cast<std::size_t>(std::round(stride_s / kSample_s));
  RecentMotion motion(300);
  double worst_instant = 0.0, worst_mean = 0.0;
  for (int k = 0; k < 1000; ++k) {
    motion.push(bobbing_velocity(k * kSample_s));
    if (motion.size() < n) continue;
    NominalState x;
    x.v_n = bobbing_velocity(k * kSample_s);
    worst_instant = std::max(worst_instant, std::abs(level_motion_measurement(x, 0.3).residual[0]));
    worst_mean = std::max(worst_mean, std::abs(stride_vertical_measurement(motion, n, 0.3).residual[0]));
  }
  EXPECT_GT(worst_instant, 0.19);  // the instant sees the whole bob
  EXPECT_LT(worst_mean, 0.01);     // the stride's mean none of it (the window is a whole number of samples)
}

TEST(StrideFusion, ACorrectionReachesTheSamplesHeld) {
  RecentMotion motion(50);
  for (int k = 0; k < 20; ++k) motion.push(bobbing_velocity(k * kSample_s));
  const Vec3 before = motion.mean_of_newest(20), dv(0.05, -0.02, 0.1);
  motion.correct(dv);
  EXPECT_LT((motion.mean_of_newest(20) - (before + dv)).norm(), 1e-12);
}

TEST(StrideFusion, TheWindowHoldsTheNewestSamples) {
  RecentMotion motion(10);
  for (int k = 0; k < 25; ++k) motion.push(Vec3(0, 0, k));
  EXPECT_EQ(motion.size(), 10u);
  EXPECT_DOUBLE_EQ(motion.mean_of_newest(4).z(), (24 + 23 + 22 + 21) / 4.0);
  EXPECT_DOUBLE_EQ(motion.mean_of_newest(100).z(), 19.5);  // at most what is held
  EXPECT_DOUBLE_EQ(RecentMotion(5).mean_of_newest(3).z(), 0.0);  // nothing held yet: no speed
}

// H = dh/d(dv_up) = 1 under the model's assumption that the velocity error is the same over
// the stride: a velocity error injected into every sample moves the residual by minus itself
TEST(StrideFusion, JacobianIsTheSharedVelocityError) {
  RecentMotion motion(200);
  for (int k = 0; k < 150; ++k) motion.push(bobbing_velocity(k * kSample_s));
  const Measurement m = stride_vertical_measurement(motion, 111, 0.3);
  const double eps = 1e-6;
  for (int axis = 0; axis < 3; ++axis) {
    RecentMotion plus = motion, minus = motion;
    Vec3 d = Vec3::Zero();
    d[axis] = eps;
    plus.correct(d);
    minus.correct(-d);
    const double numeric =
        -(stride_vertical_measurement(plus, 111, 0.3).residual[0] - stride_vertical_measurement(minus, 111, 0.3).residual[0]) / (2 * eps);
    EXPECT_NEAR(m.H(0, kV + axis), numeric, 1e-6) << axis;
  }
  EXPECT_EQ(m.H.leftCols(kV).norm() + m.H.rightCols(kStates - kV - 3).norm(), 0.0);  // nothing but the velocity
}

}  // namespace
}  // namespace navbench::estimator::ins

// The walker's stride window (two steps at the cadence) and its stride-mean vertical and sideways speeds: a bob or a sway over a whole stride
// leaves no residual, the filter's corrections reach the samples already held, the window
// holds the newest, and the Jacobians are those of an error shared by the stride's samples.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "estimator/ins/nonholonomic_fusion.h"
#include "estimator/ins/stride_fusion.h"
#include "estimator/ins/zero_motion_fusion.h"

namespace navbench::estimator::ins {
namespace {

constexpr double kSample_s = 0.01;

// a walker on level ground at 1.3 m/s, bobbing 0.2 m/s at 1.8 steps per second
Vec3 bobbing_velocity(double t_s) { return {1.3, 0.0, 0.2 * std::sin(2.0 * std::numbers::pi * 1.8 * t_s)}; }

TEST(StrideFusion, StrideWindowSpansTwoStepsAtTheCadence) {
  EXPECT_EQ(stride_window(2.0, 1.1, 0.01, 300), 100u);
  EXPECT_EQ(stride_window(0.0, 1.1, 0.01, 300), 110u);  // before the first step
  EXPECT_EQ(stride_window(0.5, 1.1, 0.01, 300), 300u);  // at most what the window holds
  EXPECT_EQ(stride_window(2.0, 1.1, 0.01, 0), 1u);
}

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

// a walker heading 30 deg north of east at 1.3 m/s, the board along the way, swaying 0.13 m/s
// sideways once a stride (0.9 strides a second) and turning at 0.2 rad/s
constexpr double kStrideHz = 0.9, kTurn_rads = 0.2;
const Vec3 kGravity_n(0.0, 0.0, -9.81);
double heading_rad(double t_s) { return 30.0 * kRadPerDeg + kTurn_rads * t_s; }
Vec3 board_y_n(double t_s) { return {-std::sin(heading_rad(t_s)), std::cos(heading_rad(t_s)), 0.0}; }
Vec3 along_n(double t_s) { return {std::cos(heading_rad(t_s)), std::sin(heading_rad(t_s)), 0.0}; }
Vec3 swaying_velocity(double t_s) { return along_n(t_s) * 1.3 + board_y_n(t_s) * (0.13 * std::sin(2.0 * std::numbers::pi * kStrideHz * t_s)); }

TEST(StrideFusion, TheSwayCancelsOverAStepPair) {
  const auto step_age = static_cast<std::size_t>(std::round(0.5 / kStrideHz / kSample_s));
  RecentMotion motion(300);
  double worst_instant = 0.0, worst_pair = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const double t_s = k * kSample_s;
    motion.push(swaying_velocity(t_s), board_y_n(t_s));
    if (motion.size() <= step_age) continue;
    NominalState x;
    x.v_n = swaying_velocity(t_s);
    x.q_nb = Quat(Eigen::AngleAxisd(heading_rad(t_s), Vec3::UnitZ()));
    worst_instant = std::max(worst_instant, std::abs(nonholonomic_measurement(x, false, 0.25, 0.0).residual[0]));
    worst_pair = std::max(worst_pair, std::abs(step_pair_sideways_measurement(motion, step_age, x, kSample_s, kGravity_n, 0.25).residual[0]));
  }
  EXPECT_GT(worst_instant, 0.12);  // the instant sees the whole sway
  EXPECT_LT(worst_pair, 0.002);    // the pair none of it (the step a whole number of samples to 0.6 %), turning and all
}

// What the pair keeps: a heading error turns the surge's forward speed (once a step) into a
// sideways one. The board held 2 deg to the left of the walk, surging 0.15 m/s: the pair
// reads the heading's share of the speed at that instant, sin(2 deg) times the speed, where
// a mean over the stride would read only that of the mean speed.
TEST(StrideFusion, AStepPairKeepsTheSurgesSidewaysShare) {
  const double step_s = 0.5 / kStrideHz, offset = 2.0 * kRadPerDeg;
  const auto step_age = static_cast<std::size_t>(std::round(step_s / kSample_s));
  auto velocity = [&](double t_s) {  // the surge once a step, the walk straight east
    return Vec3(1.3 + 0.15 * std::sin(2.0 * std::numbers::pi * t_s / step_s), 0.0, 0.0);
  };
  const Vec3 y_n(-std::sin(offset), std::cos(offset), 0.0);
  RecentMotion motion(300);
  for (int k = 0; k < 200; ++k) motion.push(velocity(k * kSample_s), y_n);
  const double now_s = 199 * kSample_s;
  const double expected = -std::sin(offset) * 0.5 * (velocity(now_s).x() + velocity(now_s - step_age * kSample_s).x());
  EXPECT_NEAR(-step_pair_sideways_measurement(motion, step_age, NominalState{}, kSample_s, kGravity_n, 0.25).residual[0], expected, 1e-12);
  EXPECT_GT(std::abs(expected + std::sin(offset) * 1.3), 0.002);  // not the mean speed's share
}

// The pair's Jacobian, against an estimate made the way the filter makes one: the truth's
// specific force integrated through an attitude that is off by a small rotation and with an
// accelerometer zero that is off, back from a velocity that is off now. The residual moves
// by H times the newest error. Taking the errors as the same at both samples (the first
// version) misses the tilt's share, gravity times the half second between them.
TEST(StrideFusion, StepPairJacobianCarriesTheOlderSamplesErrorThroughTheStrapdown) {
  const std::size_t n = 200, step_age = 56;
  // a roll error of about 1 deg (about the board's x now: what gravity leaks sideways
  // through), a heading error of 0.6 deg, a zero off by a few hundredths
  const double now_s = static_cast<double>(n - 1) * kSample_s;
  const Vec3 dtheta = 0.018 * along_n(now_s) + Vec3(0.0, 0.0, 0.01), dba_b(0.05, -0.04, 0.03), dv_now(0.02, 0.03, 0.01);
  // the truth: swaying, surging, turning, the hand rolling the board by 2 deg once a stride
  auto R_nb = [](double t_s) {
    const double roll = 2.0 * kRadPerDeg * std::sin(2.0 * std::numbers::pi * kStrideHz * t_s);
    return Mat3(Eigen::AngleAxisd(heading_rad(t_s), Vec3::UnitZ()) * Eigen::AngleAxisd(roll, Vec3::UnitX()));
  };
  auto v_n = [](double t_s) -> Vec3 { return swaying_velocity(t_s) + along_n(t_s) * (0.15 * std::sin(4.0 * std::numbers::pi * kStrideHz * t_s)); };
  auto f_n = [&](double t_s) -> Vec3 { return (v_n(t_s + 1e-5) - v_n(t_s - 1e-5)) / 2e-5 - kGravity_n; };
  const Mat3 turn = Eigen::AngleAxisd(dtheta.norm(), dtheta.normalized()).toRotationMatrix();  // true = turn * estimated
  std::vector<Vec3> dv(n);
  dv[n - 1] = dv_now;
  for (std::size_t k = n - 1; k-- > 0;) {  // dv' = R f - R^ (f_b + dba), back from now
    const double t_s = static_cast<double>(k) * kSample_s;
    const Mat3 R = R_nb(t_s), R_est = turn.transpose() * R;
    const Vec3 f_b = R.transpose() * f_n(t_s);
    dv[k] = dv[k + 1] - (R * f_b - R_est * (f_b + dba_b)) * kSample_s;
  }
  RecentMotion truth(300), estimate(300);
  for (std::size_t k = 0; k < n; ++k) {
    const double t_s = static_cast<double>(k) * kSample_s;
    truth.push(v_n(t_s), R_nb(t_s) * Vec3::UnitY());
    estimate.push(v_n(t_s) - dv[k], turn.transpose() * R_nb(t_s) * Vec3::UnitY());
  }
  NominalState x;
  x.q_nb = Quat(turn.transpose() * R_nb(now_s));
  const Measurement m = step_pair_sideways_measurement(estimate, step_age, x, kSample_s, kGravity_n, 0.25);
  ErrorVec dx = ErrorVec::Zero();
  dx.segment<3>(kV) = dv_now;
  dx.segment<3>(kTh) = dtheta;
  dx.segment<3>(kBa) = dba_b;
  const double moved = m.residual[0] - step_pair_sideways_measurement(truth, step_age, x, kSample_s, kGravity_n, 0.25).residual[0];
  const double predicted = (m.H * dx)[0];
  EXPECT_GT(std::abs(predicted), 0.02);                        // a move worth predicting
  EXPECT_NEAR(moved, predicted, 0.05 * std::abs(predicted));  // second-order terms only
  // the same errors at both samples: the velocity and the attitude's own share, no more
  const Vec3 y0 = estimate.side_axis(0), ya = estimate.side_axis(step_age), v0 = estimate.velocity(0), va = estimate.velocity(step_age);
  const double same_errors = 0.5 * ((y0 + ya).dot(dv_now) + (y0.cross(v0) + ya.cross(va)).dot(dtheta));
  EXPECT_GT(std::abs(moved - same_errors), 0.01);
  EXPECT_EQ(m.H.leftCols(kV).norm() + m.H.rightCols(kStates - kBa - 3).norm(), 0.0);  // velocity, attitude, accelerometer zero only
  EXPECT_DOUBLE_EQ(m.R(0, 0), 0.25 * 0.25);
}

// A correction of the attitude after the samples were held turns their board axes with it.
TEST(StrideFusion, AnAttitudeCorrectionTurnsTheHeldAxes) {
  RecentMotion motion(50);
  for (int k = 0; k < 30; ++k) motion.push(swaying_velocity(k * kSample_s), board_y_n(k * kSample_s));
  const Vec3 dtheta(0.0, 0.0, 0.01), before = motion.side_axis(20);
  motion.correct(Vec3::Zero(), dtheta);
  EXPECT_LT((motion.side_axis(20) - (before + dtheta.cross(before))).norm(), 1e-15);
  motion.push(swaying_velocity(0.3), board_y_n(0.3));  // a sample held after it is not turned again
  EXPECT_LT((motion.side_axis(0) - board_y_n(0.3)).norm(), 1e-15);
}

}  // namespace
}  // namespace navbench::estimator::ins

// The aided INS's start: the heading's dependence on an unknown hard iron, against numerical
// derivatives of the heading it computes, and the prior that dependence gives.
#include <cmath>
#include <numbers>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "common/board_datasheet.h"
#include "common/frames.h"
#include "estimator/ins/eskf_start.h"
#include "estimator/start_frame.h"

namespace navbench::estimator::ins {
namespace {

StaticStart tilted_start(const Vec3& b_b) {
  StaticStart s;
  s.f_b = Vec3(0.9, -0.6, 9.7);  // a hand-held board, tilted by about 6 deg
  s.b_b = b_b;
  return s;
}

// The rest detector's yardstick: +-a on x about gravity, so the covariance's trace is
// a^2 n / (n - 1); one sample has no spread.
TEST(EskfStart, RestSpreadIsTheSampleStandardDeviationOfTheVector) {
  const double a = 0.3;
  Readings r;
  for (int k = 0; k < 100; ++k) r.imu.push_back({Vec3::Zero(), Vec3(k % 2 ? a : -a, 0.0, 9.81)}), r.b_b.push_back(Vec3(20, 0, -43));
  const BoardDatasheet sheet = load_board_datasheet_by_name("thesis2006");
  EXPECT_NEAR(static_start(r, r.imu.size(), 0.01, sheet).f_spread_mps2, a * std::sqrt(100.0 / 99.0), 1e-12);
  EXPECT_EQ(static_start(r, 1, 0.01, sheet).f_spread_mps2, 0.0);
}

TEST(EskfStart, HeadingGradientMatchesTheNumericalOne) {
  SessionInfo session;  // no origin: magnetic north taken for north
  for (const Vec3& b : {Vec3(20.0, 3.0, -43.0), Vec3(-5.0, 14.0, -50.0), Vec3(2.0, -21.0, -40.0)}) {
    const StaticStart s = tilted_start(b);
    const Eigen::RowVector3d g = start_heading_gradient(s);
    for (int i = 0; i < 3; ++i) {
      const double h = 1e-4;  // uT
      Vec3 up = b, down = b;
      up[i] -= h, down[i] += h;  // a hard iron h is taken out of the reading: b - h
      const double numeric = std::remainder(start_heading_rad(s.f_b, up, session) - start_heading_rad(s.f_b, down, session), 2 * std::numbers::pi) / (2 * h);
      EXPECT_NEAR(g[i], numeric, 1e-7) << "field " << b.transpose() << ", axis " << i;
    }
  }
}

// The start heading and the hard iron start correlated: a filter told the hard iron exactly
// would know the heading to its own sigma, the correlation being (nearly) one otherwise.
TEST(EskfStart, StartHeadingHardIronAndSensitivityPriorsAreCorrelatedThroughTheGradient) {
  BoardDatasheet sheet = load_board_datasheet_by_name("modern-mems");
  EskfOptions o;
  const StaticStart s = tilted_start(Vec3(20.0, 3.0, -43.0));
  const ErrorCov P = initial_covariance(o, s, sheet);
  const double hard_iron = sheet.mag.zero_sigma_counts / sheet.mag.counts_per_si();
  ASSERT_NEAR(hard_iron, 5.0, 0.01);
  const Eigen::RowVector3d g = start_heading_gradient(s);
  EXPECT_NEAR(P(kTh + 2, kMag), g[0] * hard_iron * hard_iron, 1e-12);
  // a sensitivity error reads as a hard iron of its size times the field on that axis
  ASSERT_DOUBLE_EQ(sheet.mag.scale_sigma, 0.02);  // the datasheet states it: the option is the fallback
  EXPECT_NEAR(P(kTh + 2, kMagScale + 2), g[2] * s.b_b.z() * 0.02 * 0.02, 1e-12);
  // conditioned on the hard iron and the sensitivities, the heading variance is the heading sigma's alone
  constexpr int n = 7;
  const Eigen::Matrix<double, n, n> block = [&] {
    Eigen::Matrix<double, n, n> m;
    const int at[n] = {kTh + 2, kMag, kMag + 1, kMag + 2, kMagScale, kMagScale + 1, kMagScale + 2};
    for (int r = 0; r < n; ++r)
      for (int c = 0; c < n; ++c) m(r, c) = P(at[r], at[c]);
    return m;
  }();
  const double conditioned = block(0, 0) - block.block<1, n - 1>(0, 1) * block.block<n - 1, n - 1>(1, 1).inverse() * block.block<n - 1, 1>(1, 0);
  EXPECT_NEAR(std::sqrt(conditioned), o.initial_heading_sigma_deg * kRadPerDeg, 1e-9);
  // and the prior is a covariance
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<ErrorCov>(P).eigenvalues().minCoeff(), 0.0);
}

}  // namespace
}  // namespace navbench::estimator::ins

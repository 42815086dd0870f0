// The mechanisation against closed forms, and the error dynamics F against the nominal
// propagation of a perturbed state.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "estimator/ins/kalman_update.h"
#include "estimator/ins/strapdown.h"

namespace navbench::estimator::ins {
namespace {

const Vec3 kGravity(0, 0, -9.806);

// A board at rest, turning about the vertical at a constant rate: the heading grows as
// omega t, the position stays.
TEST(Strapdown, ConstantTurnAtRest) {
  NominalState x;
  const ImuReading r{{0, 0, 0.5}, {0, 0, 9.806}};
  for (int k = 0; k < 1000; ++k) propagate_nominal(x, r, r, 0.01, kGravity);
  const Vec3 x_axis = x.q_nb * Vec3::UnitX();
  EXPECT_NEAR(std::atan2(x_axis.y(), x_axis.x()), std::remainder(5.0, 2 * std::numbers::pi), 1e-9);
  EXPECT_LT(x.p_n.norm(), 1e-9);
  EXPECT_LT(x.v_n.norm(), 1e-9);
}

// Constant acceleration along the board's x, level: p = a t^2 / 2 and v = a t exactly
// (the force is constant, so the trapezoid is exact).
TEST(Strapdown, ConstantAcceleration) {
  NominalState x;
  const ImuReading r{{0, 0, 0}, {1.5, 0, 9.806}};
  for (int k = 0; k < 400; ++k) propagate_nominal(x, r, r, 0.01, kGravity);
  EXPECT_NEAR(x.p_n.x(), 0.5 * 1.5 * 16.0, 1e-9);
  EXPECT_NEAR(x.v_n.x(), 1.5 * 4.0, 1e-9);
  EXPECT_NEAR(x.p_n.z(), 0.0, 1e-9);
}

// The biases and scales the state holds are taken out of the readings.
TEST(Strapdown, CorrectsBiasAndScale) {
  NominalState x;
  x.ba_b = {0.2, 0, 0};
  x.ka_b = {0.01, 0, 0};
  const ImuReading r{{0, 0, 0}, {1.5 * 1.01 + 0.2, 0, 9.806}};
  for (int k = 0; k < 100; ++k) propagate_nominal(x, r, r, 0.01, kGravity);
  EXPECT_NEAR(x.v_n.x(), 1.5, 1e-9);
}

// (I + F dt) against propagating a state perturbed by each error direction.
TEST(Strapdown, ErrorDynamicsMatchThePerturbedPropagation) {
  NominalState x;
  x.q_nb = (Quat(Eigen::AngleAxisd(0.7, Vec3::UnitZ())) * Quat(Eigen::AngleAxisd(0.1, Vec3::UnitX()))).normalized();
  x.v_n = {1.0, -0.5, 0.1};
  x.ba_b = {0.05, -0.1, 0.02};
  x.bg_b = {0.01, 0.02, -0.01};
  x.ka_b = {0.01, 0.02, -0.01};
  x.kg_b = {-0.01, 0.02, 0.01};
  const ImuReading r{{0.3, -0.2, 0.8}, {1.0, -0.5, 9.9}};
  const double dt = 1e-3, eps = 1e-6;
  ErrorCov F = ErrorCov::Zero();
  error_dynamics(x, r, F);
  const ErrorCov Phi = ErrorCov::Identity() + F * dt;
  NominalState base = x;
  propagate_nominal(base, r, r, dt, kGravity);
  for (int i = 0; i < kGnss; ++i) {  // the GNSS error and the hard iron have their own dynamics
    ErrorVec d = ErrorVec::Zero();
    d[i] = eps;
    NominalState moved = inject(x, d);
    propagate_nominal(moved, r, r, dt, kGravity);
    const ErrorVec numeric = difference(moved, base) / eps;
    for (int j = 0; j < 9; ++j) EXPECT_NEAR(Phi(j, i), numeric[j], 2e-5) << "row " << j << " state " << i;
  }
}

// The structured accumulation equals the dense (I + F dt) Phi.
TEST(Strapdown, StructuredTransitionEqualsTheDenseProduct) {
  NominalState x;
  x.q_nb = (Quat(Eigen::AngleAxisd(0.7, Vec3::UnitZ())) * Quat(Eigen::AngleAxisd(0.1, Vec3::UnitX()))).normalized();
  x.ka_b = {0.01, 0.02, -0.01};
  x.kg_b = {-0.01, 0.02, 0.01};
  const ImuReading r{{0.3, -0.2, 0.8}, {1.0, -0.5, 9.9}};
  ErrorCov dense = ErrorCov::Identity(), structured = ErrorCov::Identity(), F = ErrorCov::Zero();
  error_dynamics(x, r, F);
  for (int k = 0; k < 20; ++k) {
    dense += 0.01 * (F * dense);
    accumulate_transition(x, r, 0.01, structured);
  }
  EXPECT_LT((dense - structured).cwiseAbs().maxCoeff(), 1e-12);
  structured.middleRows<3>(kGnss) *= 0.9;  // the GNSS error's decay
  ErrorCov P = ErrorCov::Random();
  P = P * P.transpose();
  EXPECT_LT((propagate_covariance(structured, P) - structured * P * structured.transpose()).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(KalmanUpdate, ChiSquareQuantiles) {
  // tabulated values (NIST/SEMATECH e-Handbook, table of the chi-square distribution)
  EXPECT_NEAR(chi_square_quantile(3, 0.9999), 21.108, 0.001);
  EXPECT_NEAR(chi_square_quantile(1, 0.99), 6.635, 0.001);
  EXPECT_NEAR(chi_square_quantile(60, 0.975), 83.298, 0.001);
  EXPECT_NEAR(chi_square_quantile(60, 0.025), 40.482, 0.001);
}

TEST(NavState, DifferenceInvertsInjection) {
  NominalState x;
  x.q_nb = Quat(Eigen::AngleAxisd(1.0, Vec3(1, 2, 3).normalized()));
  ErrorVec d = ErrorVec::LinSpaced(0.01, 0.3);
  const ErrorVec back = difference(inject(x, d), x);
  EXPECT_LT((back - d).norm(), 1e-12);
}

}  // namespace
}  // namespace navbench::estimator::ins

// The smoother against the batch least-squares solution it must equal for a linear Gaussian
// problem: a coordinate that random-walks, seen with noise at every epoch. The smoothed
// path minimises sum (z_k - x_k)^2 / R + sum (x_k+1 - x_k)^2 / Q + (x_0 - m_0)^2 / P_0.
#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "estimator/ins/kalman_update.h"
#include "estimator/ins/position_fusion.h"
#include "estimator/ins/rts_smoother.h"

namespace navbench::estimator::ins {
namespace {

struct Problem {
  std::vector<double> z;
  double R = 0.25, Q = 0.04, P0 = 4.0;
};

Problem random_walk(int n, unsigned seed) {
  Problem p;
  std::mt19937 rng(seed);
  std::normal_distribution<double> step(0.0, std::sqrt(p.Q)), noise(0.0, std::sqrt(p.R));
  double truth = 0.0;
  for (int k = 0; k < n; ++k) {
    truth += step(rng);
    p.z.push_back(truth + noise(rng));
  }
  return p;
}

// The forward filter as eskf runs it, on the east coordinate alone.
std::vector<Epoch> filter(const Problem& p) {
  NominalState x;
  ErrorCov P = ErrorCov::Identity() * 1e-12;
  P(kP, kP) = p.P0;
  std::vector<Epoch> epochs;
  for (std::size_t k = 0; k < p.z.size(); ++k) {
    Epoch e;
    e.sample = k;
    e.Phi = TransitionF(ErrorCov::Identity());
    if (k > 0) e.Q_diag[kP] = p.Q;
    P.diagonal() += e.Q_diag;
    Measurement m("east", 1);
    m.residual[0] = p.z[k] - x.p_n.x();
    m.H(0, kP) = 1.0;
    m.R(0, 0) = p.R;
    e.correction = kalman_update(x, P, m, 0.0).correction;
    e.x = x;
    e.P = PackedCovarianceF(P);
    epochs.push_back(e);
  }
  return epochs;
}

Eigen::VectorXd batch_solution(const Problem& p) {
  const int n = static_cast<int>(p.z.size());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
  A(0, 0) += 1.0 / p.P0;
  for (int k = 0; k < n; ++k) {
    A(k, k) += 1.0 / p.R;
    b[k] += p.z[static_cast<std::size_t>(k)] / p.R;
    if (k + 1 < n) {
      A(k, k) += 1.0 / p.Q;
      A(k + 1, k + 1) += 1.0 / p.Q;
      A(k, k + 1) -= 1.0 / p.Q;
      A(k + 1, k) -= 1.0 / p.Q;
    }
  }
  return A.ldlt().solve(b);
}

TEST(RtsSmoother, EqualsTheBatchLeastSquaresSolution) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const Problem p = random_walk(60, seed);
    const auto epochs = filter(p);
    const auto smoothed = rts_smooth(epochs);
    const Eigen::VectorXd batch = batch_solution(p);
    for (std::size_t k = 0; k < epochs.size(); ++k)
      EXPECT_NEAR(epochs[k].x.p_n.x() + smoothed[k].error[kP], batch[static_cast<int>(k)], 1e-5) << "epoch " << k;
  }
}

// The smoother never knows less than the filter, and at the last epoch they agree.
TEST(RtsSmoother, VarianceNotAboveTheFilters) {
  const Problem p = random_walk(40, 7);
  const auto epochs = filter(p);
  const auto smoothed = rts_smooth(epochs);
  for (std::size_t k = 0; k < epochs.size(); ++k)
    EXPECT_LE(smoothed[k].P_p(0, 0), epochs[k].P.unpacked()(kP, kP) * (1 + 1e-5));
  EXPECT_NEAR(smoothed.back().error[kP], 0.0, 1e-12);
  // an interior epoch has measurements on both sides: strictly better
  EXPECT_LT(smoothed[20].P_p(0, 0), 0.8 * epochs[20].P.unpacked()(kP, kP));
}

// Smoothed segment by segment, last first, the recording gives exactly the one-pass result:
// what lets the aided INS smooth a recording of any length from checkpoints.
TEST(RtsSmoother, SegmentBySegmentEqualsOnePassBitForBit) {
  const Problem p = random_walk(50, 5);
  const auto epochs = filter(p);
  const auto whole = rts_smooth(epochs);
  for (std::size_t length : {1u, 7u, 25u, 49u}) {
    SmootherCarry carry;
    std::vector<SmoothedEpoch> joined(epochs.size());
    for (std::size_t end = epochs.size(); end > 0;) {
      const std::size_t begin = end > length ? end - length : 0;
      const std::vector<Epoch> segment(epochs.begin() + static_cast<long>(begin), epochs.begin() + static_cast<long>(end));
      const auto part = rts_smooth_segment(segment, carry);
      std::copy(part.begin(), part.end(), joined.begin() + static_cast<long>(begin));
      end = begin;
    }
    for (std::size_t k = 0; k < epochs.size(); ++k) {
      ASSERT_EQ(joined[k].error, whole[k].error) << "segments of " << length << ", epoch " << k;
      ASSERT_EQ(joined[k].P_p, whole[k].P_p) << "segments of " << length << ", epoch " << k;
    }
  }
}

// One step back over all 32 states, against the textbook formulas written out densely
// (Groves sec 14.2): the smoother's structured products and its one-triangle update must
// give the same gain, error and covariance.
TEST(RtsSmoother, OneStepMatchesTheDenseFormulas) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal;
  const auto random_covariance = [&] {
    ErrorCov L = ErrorCov::Zero();
    for (int r = 0; r < kStates; ++r)
      for (int c = 0; c <= r; ++c) L(r, c) = (r == c ? 1.0 : 0.3) * normal(rng);
    return ErrorCov(L * L.transpose() + 0.1 * ErrorCov::Identity());
  };
  NominalState x;
  ErrorCov Phi = ErrorCov::Identity();
  for (int k = 0; k < 10; ++k) {
    x.q_nb = (x.q_nb * rotation_from_vector(Vec3(0.02, 0.01, -0.03))).normalized();
    accumulate_transition(x, {Vec3(0.2, -0.1, 0.3), Vec3(normal(rng), normal(rng), 9.8)}, 0.01, Phi);
    Phi.middleRows<3>(kGnss) *= 0.999;
  }
  std::vector<Epoch> epochs(2);
  // the epochs hold single precision: the dense reference starts from the same rounded values
  const ErrorCov P0 = PackedCovarianceF(random_covariance()).unpacked(), P1 = PackedCovarianceF(random_covariance()).unpacked();
  const ErrorCov Phi1 = TransitionF(Phi).unpacked();
  epochs[0].P = PackedCovarianceF(P0);
  epochs[1].P = PackedCovarianceF(P1);
  epochs[1].Phi = TransitionF(Phi);
  for (int i = 0; i < kStates; ++i) epochs[1].Q_diag[i] = 0.01 * (1 + i), epochs[1].correction[i] = normal(rng);
  const auto smoothed = rts_smooth(epochs);

  const ErrorCov P_pred = Phi1 * P0 * Phi1.transpose() + ErrorCov(epochs[1].Q_diag.asDiagonal());
  const ErrorCov C = P0 * Phi1.transpose() * P_pred.inverse();
  const ErrorVec error = C * epochs[1].correction;
  const ErrorCov P_s = P0 + C * (P1 - P_pred) * C.transpose();
  EXPECT_LT((smoothed[0].error - error).norm(), 1e-9 * error.norm());
  EXPECT_LT((smoothed[0].P_p - P_s.block<3, 3>(kP, kP)).norm(), 1e-9 * P_s.norm());
  EXPECT_LT((smoothed[0].P_th - P_s.block<3, 3>(kTh, kTh)).norm(), 1e-9 * P_s.norm());
  EXPECT_EQ(smoothed[1].P_p, (P1.block<3, 3>(kP, kP).eval()));
}

// The epochs keep only what is not known of their matrices: a symmetric covariance's lower
// triangle, and of a transition the dense rows and the diagonal below. Both come back as they
// went in, to single precision.
TEST(RtsSmoother, EpochMatricesComeBackFromTheirCompactForm) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal;
  ErrorCov L = ErrorCov::Zero();
  for (int r = 0; r < kStates; ++r)
    for (int c = 0; c <= r; ++c) L(r, c) = normal(rng);
  const ErrorCov P = L * L.transpose();
  const ErrorCov expected_P = P.cast<float>().cast<double>();
  EXPECT_EQ(PackedCovarianceF(P).unpacked(), expected_P);
  for (int at : {kP, kTh, kStates - 3}) EXPECT_EQ(PackedCovarianceF(P).block3(at), (expected_P.block<3, 3>(at, at).eval())) << at;

  // a transition as the filter builds it: a turning, accelerating board over a second
  NominalState x;
  ErrorCov Phi = ErrorCov::Identity();
  for (int k = 0; k < 100; ++k) {
    x.q_nb = (x.q_nb * rotation_from_vector(Vec3(0.01, -0.02, 0.03))).normalized();
    accumulate_transition(x, {Vec3(0.1, 0.2, -0.3), Vec3(0.5 * normal(rng), normal(rng), 9.8)}, 0.01, Phi);
    Phi.middleRows<3>(kGnss) *= 0.99;
  }
  const ErrorCov expected_Phi = Phi.cast<float>().cast<double>();
  EXPECT_EQ(TransitionF(Phi).unpacked(), expected_Phi);
  EXPECT_EQ(TransitionF().unpacked(), ErrorCov::Identity());
}

}  // namespace
}  // namespace navbench::estimator::ins

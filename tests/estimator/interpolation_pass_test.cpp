#include "estimator/interpolation_pass.h"

#include <cmath>

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include "common/random_stream.h"

namespace navbench::estimator {
namespace {

constexpr double kDt = 1.0 / 74.4;
const Vec3 kCentre(2040, 2040, 1980);

// A recording of 3.4 chunks: a board moving at about 1.5 m/s that reads gravity with noise
// and, when free, turns and rolls, so that every chunk starts from a different velocity and
// Jacobian.
InterpolationProblem long_problem(bool free_board, Integration integration) {
  InterpolationProblem pb;
  pb.dt_s = kDt;
  pb.free_board = free_board;
  pb.integration = integration;
  pb.v0_n = {1.5, 0.2, 0.0};
  pb.start_n = {3.0, -2.0, 1.0};
  RandomStream rng(11, "test.pass.counts");
  const auto n = static_cast<std::size_t>(3.4 * static_cast<double>(InterpolationPass::kChunkSamples));
  for (std::size_t j = 0; j < n; ++j) {
    const double t = static_cast<double>(j) * kDt;
    const Quat q_nb = free_board ? Quat(Eigen::AngleAxisd(0.6 * std::sin(0.01 * t), Vec3::UnitZ()) *
                                        Eigen::AngleAxisd(0.3 * std::sin(0.7 * t), Vec3::UnitX()))
                                 : Quat::Identity();
    if (free_board) pb.q_nb.push_back(q_nb);
    // gravity as the board reads it, in counts, and 0.3 counts of noise
    const Vec3 noise(rng.normal(), rng.normal(), rng.normal());
    pb.counts.push_back(kCentre + q_nb.conjugate() * Vec3(0, 0, 140.0) + 0.3 * noise);
  }
  return pb;
}

Eigen::VectorXd theta_for(const InterpolationProblem& pb) {
  Eigen::VectorXd theta(pb.free_board ? 9 : 6);
  theta.head<3>() = Vec3(0.0701, 0.0699, 0.0700);
  // offsets that cancel gravity's 140 counts on z, nearly: the board speeds up slowly
  theta.segment<3>(3) = Vec3(0.0002, -0.0001, pb.free_board ? 0.0 : 9.8001);
  if (pb.free_board) theta.tail<3>() = Vec3(0.0, 0.0, 0.07 * 140.0);
  return theta;
}

// The model in its plainest form, one sample after another: in long double, the reference
// the chunked pass must match; in double, what one loop loses to rounding.
template <class Real>
std::vector<Vec3> one_loop_path(const InterpolationProblem& pb, const Eigen::VectorXd& theta) {
  using V = Eigen::Matrix<Real, 3, 1>;
  const V p = theta.head<3>().cast<Real>(), q = theta.segment<3>(3).cast<Real>();
  const V g = pb.free_board ? V(theta.tail<3>().cast<Real>()) : V(V::Zero());
  const auto dt = static_cast<Real>(pb.dt_s);
  V v = pb.v0_n.cast<Real>(), s = pb.start_n.cast<Real>();
  std::vector<Vec3> path{s.template cast<double>()};
  for (std::size_t j = 0; j < pb.counts.size(); ++j) {
    const Eigen::Matrix<Real, 3, 3> R =
        (pb.q_nb.empty() ? Mat3(Mat3::Identity()) : pb.q_nb[j].toRotationMatrix()).cast<Real>();
    const V a = (pb.counts[j] - kCentre).cast<Real>();
    v += dt * (R * (p.cwiseProduct(a) - q) - g);
    const V step = pb.integration == Integration::kDouble ? v : V(v.norm() * (R * pb.travel_axis_b.cast<Real>()));
    s += dt * step;
    path.push_back(s.template cast<double>());
  }
  return path;
}

double worst_difference(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double worst = 0;
  for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, (a[k] - b[k]).norm());
  return worst;
}

struct Evaluated {
  std::vector<Vec3> s_at, path;
  std::vector<PassJacobian> j_at;
};

Evaluated evaluate_on_threads(const InterpolationProblem& pb, Integration integration, const Eigen::VectorXd& theta,
                              const std::vector<std::size_t>& at, int threads) {
  Evaluated e;
  tbb::task_arena arena(threads);
  arena.execute([&] { InterpolationPass(pb, integration, kCentre).evaluate(theta, at, e.s_at, e.j_at, &e.path); });
  return e;
}

// sites in every chunk, on both sides of two chunk boundaries, and the last sample
std::vector<std::size_t> sites_for(const InterpolationProblem& pb) {
  const std::size_t c = InterpolationPass::kChunkSamples;
  return {0, 1, 1000, c - 1, c, c + 1, 2 * c, 2 * c + 1, 3 * c + 17, pb.counts.size()};
}

struct Case {
  bool free_board;
  Integration integration;
};

class InterpolationPassTest : public ::testing::TestWithParam<Case> {};

TEST_P(InterpolationPassTest, ChunksAddUpToTheOneLoopModel) {
  const auto pb = long_problem(GetParam().free_board, GetParam().integration);
  const Eigen::VectorXd theta = theta_for(pb);
  const auto at = sites_for(pb);
  const Evaluated e = evaluate_on_threads(pb, pb.integration, theta, at, 2);
  const std::vector<Vec3> reference = one_loop_path<long double>(pb, theta);
  ASSERT_EQ(e.path.size(), reference.size());
  ASSERT_EQ(e.s_at.size(), at.size());
  const double chunked = worst_difference(e.path, reference);
  const double one_loop = worst_difference(one_loop_path<double>(pb, theta), reference);
  EXPECT_LT(chunked, 2.0 * one_loop + 1e-12 * reference.back().norm()) << "one loop in double: " << one_loop << " m";
  for (std::size_t i = 0; i < at.size(); ++i) EXPECT_EQ(e.s_at[i], e.path[at[i]]) << "site " << at[i];
}

// the Jacobian at a site three chunks in, where it is the sum of four chunks' sums
TEST_P(InterpolationPassTest, JacobianAcrossChunksMatchesCentralDifferences) {
  const auto pb = long_problem(GetParam().free_board, GetParam().integration);
  const Eigen::VectorXd theta = theta_for(pb);
  const std::vector<std::size_t> at{3 * InterpolationPass::kChunkSamples + 17};
  const InterpolationPass pass(pb, pb.integration, kCentre);
  std::vector<Vec3> s;
  std::vector<PassJacobian> J;
  pass.evaluate(theta, at, s, J);
  for (int c = 0; c < theta.size(); ++c) {
    // a step that moves the site by about 1 mm: the differences' rounding stays small and
    // the curvature of |v| does not show
    const double h = 1e-3 / std::max(J[0].col(c).norm(), 1e-3);
    Eigen::VectorXd plus = theta, minus = theta;
    plus[c] += h;
    minus[c] -= h;
    std::vector<Vec3> sp, sm;
    std::vector<PassJacobian> unused;
    pass.evaluate(plus, at, sp, unused);
    pass.evaluate(minus, at, sm, unused);
    const Vec3 numeric = (sp[0] - sm[0]) / (2 * h);
    // the differences carry the pass's rounding, about 1e-10 m over 220,000 samples
    EXPECT_LT((J[0].col(c) - numeric).norm(), 1e-5 * numeric.norm() + 1e-10 / h) << "column " << c;
  }
}

TEST_P(InterpolationPassTest, NumbersDoNotDependOnTheThreadCount) {
  const auto pb = long_problem(GetParam().free_board, GetParam().integration);
  const Eigen::VectorXd theta = theta_for(pb);
  const auto at = sites_for(pb);
  const Evaluated one = evaluate_on_threads(pb, pb.integration, theta, at, 1);
  for (const int threads : {2, 3, 8}) {
    const Evaluated many = evaluate_on_threads(pb, pb.integration, theta, at, threads);
    EXPECT_TRUE(many.path == one.path) << threads << " threads";
    EXPECT_TRUE(many.s_at == one.s_at) << threads << " threads";
    EXPECT_TRUE(many.j_at == one.j_at) << threads << " threads";
  }
}

INSTANTIATE_TEST_SUITE_P(Models, InterpolationPassTest,
                         ::testing::Values(Case{false, Integration::kSingle}, Case{true, Integration::kSingle},
                                           Case{true, Integration::kDouble}, Case{false, Integration::kDouble}),
                         [](const auto& test) {
                           return std::string(test.param.free_board ? "Free" : "Parallel") +
                                  (test.param.integration == Integration::kSingle ? "Single" : "Double");
                         });

}  // namespace
}  // namespace navbench::estimator

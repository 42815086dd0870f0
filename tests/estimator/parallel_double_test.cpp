#include "estimator/parallel_double_solver.h"

#include <cmath>

#include <gtest/gtest.h>

#include "common/error.h"
#include "common/random_stream.h"

namespace navbench::estimator {
namespace {

// Noise-free discrete motion exactly as eq 2.18/2.23 model it: v_j = v0 + dt sum alpha_i,
// s_k = s0 + dt sum v_j, with counts a_i = offset + alpha_i / sigma.
struct Synthetic {
  ParallelDoubleProblem problem;
  std::vector<Vec3> truth_path;  // k = 0..N
  Vec3 sigma, offset;
};

Synthetic make_synthetic(const std::vector<double>& fix_times_s) {
  Synthetic s;
  auto& pb = s.problem;
  pb.dt_s = 1.0 / 74.4;
  const int n = 2829;
  s.sigma = {0.0701, 0.0689, 0.0712};
  s.offset = {2041.3, 2037.8, 2119.6};
  pb.start_n = {0.5, -1.0, 0.2};
  pb.v0_n = {0.1, 0.0, -0.05};
  pb.nominal_offset_counts = {2040, 2040, 1980};
  pb.nominal_scale_mps2_per_count = 9.80665 / 140;
  Vec3 v = pb.v0_n, p = pb.start_n;
  s.truth_path.push_back(p);
  for (int i = 1; i <= n; ++i) {
    const double t = i * pb.dt_s;
    const Vec3 alpha(0.8 * std::sin(0.4 * t), 0.3 * std::sin(0.9 * t + 1), 0.5 * std::cos(1.7 * t));
    pb.counts.push_back(s.offset + alpha.cwiseQuotient(s.sigma));
    v += pb.dt_s * alpha;
    p += pb.dt_s * v;
    s.truth_path.push_back(p);
  }
  for (double t : fix_times_s) {
    const auto k = static_cast<std::size_t>(std::llround(t / pb.dt_s));
    pb.fixes.push_back({from_seconds(static_cast<double>(k) * pb.dt_s), s.truth_path[k], 0.01});
  }
  return s;
}

TEST(ParallelDouble, ThreePointsRecoverScaleOffsetAndPathExactly) {
  // GIVEN noise-free data and the seed's three points (start, reference, end), no prior
  const Synthetic s = make_synthetic({16.0, 2829 / 74.4});
  ParallelDoubleOptions options;
  options.scale_prior_rel_sigma = 0;
  // WHEN solved
  const auto solution = solve_parallel_double(s.problem, options);
  // THEN scale and offset come back to 1e-9 relative and the path to under 1 mm
  for (int a = 0; a < 3; ++a) {
    const auto& c = solution.axes[static_cast<std::size_t>(a)];
    EXPECT_NEAR(c.scale_mps2_per_count / s.sigma[a] - 1.0, 0.0, 1e-9) << a;
    EXPECT_NEAR(c.offset_counts / s.offset[a] - 1.0, 0.0, 1e-9) << a;
  }
  double worst = 0;
  for (std::size_t k = 0; k < s.truth_path.size(); ++k) worst = std::max(worst, (solution.path_n[k] - s.truth_path[k]).norm());
  EXPECT_LT(worst, 1e-3);
}

TEST(ParallelDouble, ManyNoisyFixesGiveLeastSquares) {
  Synthetic s = make_synthetic({4, 8, 12, 16, 20, 24, 28, 32, 36});
  RandomStream rng(5, "fix noise");
  for (auto& f : s.problem.fixes)
    for (int i = 0; i < 3; ++i) f.p_n[i] += 0.01 * rng.normal();
  const auto solution = solve_parallel_double(s.problem, {});
  for (int a = 0; a < 3; ++a) {
    const auto& c = solution.axes[static_cast<std::size_t>(a)];
    // the reported 1-sigma uncertainty covers the error (5 sigma)
    EXPECT_LT(std::abs(c.scale_mps2_per_count - s.sigma[a]), 5 * c.scale_sigma + 1e-12) << a;
    EXPECT_LT(std::abs(c.offset_counts - s.offset[a]), 5 * c.offset_sigma_counts + 1e-9) << a;
  }
  double worst = 0;
  for (std::size_t k = 0; k < s.truth_path.size(); ++k) worst = std::max(worst, (solution.path_n[k] - s.truth_path[k]).norm());
  EXPECT_LT(worst, 0.05);
}

TEST(ParallelDouble, AxisThatDoesNotMoveIsAnErrorWithoutPrior) {
  // GIVEN a board that does not move on y: counts constant, fixes at the start position
  Synthetic s = make_synthetic({16.0, 38.0});
  for (auto& c : s.problem.counts) c.y() = s.offset.y();
  for (auto& f : s.problem.fixes) f.p_n.y() = s.problem.start_n.y() + s.problem.v0_n.y() * to_seconds(f.t_ns);
  ParallelDoubleOptions no_prior;
  no_prior.scale_prior_rel_sigma = 0;
  try {
    solve_parallel_double(s.problem, no_prior);
    FAIL() << "a degenerate axis must be reported";
  } catch (const SolveError& e) {
    EXPECT_NE(std::string(e.what()).find("axis y"), std::string::npos) << e.what();
  }
  // WITH the datasheet prior the axis is decided: scale near nominal, offset exact
  const auto solution = solve_parallel_double(s.problem, {});
  EXPECT_NEAR(solution.axes[1].offset_counts, s.offset.y(), 1e-6);
  EXPECT_NEAR(solution.axes[1].scale_mps2_per_count, s.problem.nominal_scale_mps2_per_count, 1e-9);
}

TEST(ParallelDouble, OneFixWithoutPriorIsAnError) {
  const Synthetic s = make_synthetic({16.0});
  ParallelDoubleOptions no_prior;
  no_prior.scale_prior_rel_sigma = 0;
  EXPECT_THROW(solve_parallel_double(s.problem, no_prior), SolveError);
}

}  // namespace
}  // namespace navbench::estimator

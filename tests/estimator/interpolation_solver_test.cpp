#include "estimator/interpolation_solver.h"

#include <cmath>
#include <cstdint>
#include <numbers>

#include <gtest/gtest.h>

#include "common/error.h"
#include "common/random_stream.h"
#include "estimator/parallel_double_solver.h"

namespace navbench::estimator {
namespace {

constexpr double kThesisDt_s = 1.0 / 74.4;
const Vec3 kZero(2040, 2040, 1980);          // datasheet zero c (counts)
const Vec3 kScale = Vec3::Constant(9.80665 / 140);  // datasheet p (m/s^2 per count)

// Noise-free discrete data exactly as the model has it: acc_i = R_i (p . (a_i - c) - q) - g_n,
// v_j = v0 + dt sum acc_i, s_k = s0 + dt sum v_j. The board turns about z (heading psi) and
// rolls about its x axis; it moves along its x axis at a positive speed, so the single-
// integration model (s += dt |v| R d, d = x) describes the same path.
struct NoiseFreeWalk {
  InterpolationProblem problem;
  std::vector<Vec3> path;  // k = 0..N
  Vec3 p, o, g_n;
};

// n: samples (2829: the seed's 38 s walk)
NoiseFreeWalk make_synthetic(bool free_board, std::vector<double> fix_times_s, bool rotating = true, int n = 2829) {
  NoiseFreeWalk s;
  auto& pb = s.problem;
  pb.dt_s = kThesisDt_s;
  pb.free_board = free_board;
  pb.nominal_offset_counts = kZero;
  pb.nominal_scale = kScale;
  pb.gravity_mps2 = 9.8071;
  s.p = {0.0701, 0.0689, 0.0712};
  s.o = {2041.3, 2037.8, 1983.4};
  s.g_n = free_board ? Vec3(0.12, -0.2, 9.8071) : Vec3::Zero();
  pb.start_n = {0.5, -1.0, 0.2};
  auto velocity = [&](int j) {
    const double t = j * kThesisDt_s;
    const double psi = rotating ? 0.6 * std::sin(0.15 * t) : 0.0;
    const double speed = 1.0 + 0.4 * std::sin(0.5 * t);
    return Vec3(speed * std::cos(psi), speed * std::sin(psi), 0.1 * std::sin(0.3 * t));
  };
  auto attitude = [&](int j) {
    // x along the velocity (heading psi, pitched up with the climb), rolling about x
    const double t = j * kThesisDt_s;
    const Vec3 v = velocity(j);
    const double psi = std::atan2(v.y(), v.x()), pitch = std::atan2(v.z(), v.head<2>().norm());
    const double roll = rotating ? 0.3 * std::sin(0.7 * t) : 0.0;
    if (!rotating) return Quat::Identity();
    return Quat(Eigen::AngleAxisd(psi, Vec3::UnitZ()) * Eigen::AngleAxisd(-pitch, Vec3::UnitY()) *
                Eigen::AngleAxisd(roll, Vec3::UnitX()));
  };
  pb.v0_n = velocity(0);
  Vec3 v = pb.v0_n, pos = pb.start_n;
  s.path.push_back(pos);
  for (int j = 1; j <= n; ++j) {
    const Vec3 v_next = velocity(j);
    const Vec3 acc = (v_next - v) / kThesisDt_s;
    const Quat q = free_board ? attitude(j) : Quat::Identity();
    if (free_board) pb.q_nb.push_back(q);
    // counts that make the model's acceleration exactly acc
    pb.counts.push_back(s.o + (q.conjugate() * (acc + s.g_n)).cwiseQuotient(s.p));
    v = v_next;
    pos += kThesisDt_s * v;
    s.path.push_back(pos);
  }
  for (double t : fix_times_s) {
    const auto k = static_cast<std::size_t>(std::llround(t / kThesisDt_s));
    pb.fixes.push_back({from_seconds(static_cast<double>(k) * kThesisDt_s), s.path[k], 0.01});
  }
  return s;
}

InterpolationOptions no_priors() {
  InterpolationOptions o;
  o.scale_prior_rel_sigma = o.offset_prior_counts = o.gravity_prior_mps2 = o.gravity_tilt_prior_deg = 0.0;
  return o;
}

double worst_path_error(const InterpolationSolution& sol, const NoiseFreeWalk& s) {
  double worst = 0;
  for (std::size_t k = 0; k < s.path.size(); ++k) worst = std::max(worst, (sol.path_n[k] - s.path[k]).norm());
  return worst;
}

std::vector<double> every(double step_s, double end_s) {
  std::vector<double> t;
  for (double x = step_s; x <= end_s; x += step_s) t.push_back(x);
  return t;
}

void expect_recovered(const InterpolationSolution& sol, const NoiseFreeWalk& s) {
  for (int a = 0; a < 3; ++a) {
    const auto& c = sol.axes[static_cast<std::size_t>(a)];
    EXPECT_NEAR(c.scale_mps2_per_count / s.p[a] - 1.0, 0.0, 1e-6) << a;
    EXPECT_NEAR(c.offset_counts - s.o[a], 0.0, 1e-4) << a;
  }
  if (s.problem.free_board) {
    EXPECT_LT((sol.gravity_n - s.g_n).norm(), 1e-5);
  }
  EXPECT_LT(worst_path_error(sol, s), 1e-3);
}

TEST(InterpolationSolver, AnalyticJacobianMatchesCentralDifferences) {
  for (const Integration mode : {Integration::kDouble, Integration::kSingle}) {
    const NoiseFreeWalk s = make_synthetic(true, {});
    Eigen::VectorXd theta(9);
    theta << 0.07, 0.069, 0.071, 0.05, -0.02, 0.4, 0.1, -0.1, 9.8;
    Vec3 s_k;
    Eigen::MatrixXd J;
    interpolation_position(s.problem, mode, theta, 1500, s_k, J);
    for (int c = 0; c < 9; ++c) {
      const double h = 1e-6 * std::max(1.0, std::abs(theta[c]));
      Eigen::VectorXd plus = theta, minus = theta;
      plus[c] += h;
      minus[c] -= h;
      Vec3 sp, sm;
      Eigen::MatrixXd unused;
      interpolation_position(s.problem, mode, plus, 1500, sp, unused);
      interpolation_position(s.problem, mode, minus, 1500, sm, unused);
      const Vec3 numeric = (sp - sm) / (2 * h);
      EXPECT_LT((numeric - J.col(c)).norm(), 1e-5 * (1.0 + numeric.norm())) << "column " << c;
    }
  }
}

TEST(InterpolationSolver, ParallelDoubleAgreesWithTheLinearSolver) {
  // GIVEN the seed's three points on a parallel board, no priors
  const NoiseFreeWalk s = make_synthetic(false, {16.0, 2829 * kThesisDt_s});
  const auto sol = solve_interpolation(s.problem, no_priors());
  ParallelDoubleProblem linear;
  linear.dt_s = kThesisDt_s;
  linear.counts = s.problem.counts;
  linear.start_n = s.problem.start_n;
  linear.v0_n = s.problem.v0_n;
  linear.fixes = s.problem.fixes;
  linear.nominal_offset_counts = kZero;
  linear.nominal_scale_mps2_per_count = kScale.x();
  ParallelDoubleOptions plain;
  plain.scale_prior_rel_sigma = 0;
  const auto reference = solve_parallel_double(linear, plain);
  // THEN both recover the truth and agree on the path to far below a millimetre
  expect_recovered(sol, s);
  for (std::size_t k = 0; k < sol.path_n.size(); k += 97) EXPECT_LT((sol.path_n[k] - reference.path_n[k]).norm(), 1e-6) << k;
}

TEST(InterpolationSolver, FreeDoubleRecoversScaleOffsetGravityAndPath) {
  // GIVEN a turning, rolling board with a fix every 4 s and no priors
  const NoiseFreeWalk s = make_synthetic(true, every(4.0, 38.0));
  const auto sol = solve_interpolation(s.problem, no_priors());
  expect_recovered(sol, s);
}

TEST(InterpolationSolver, FreeSingleRecoversThePathOfABoardMovingAlongItsAxis) {
  NoiseFreeWalk s = make_synthetic(true, every(4.0, 38.0));
  s.problem.integration = Integration::kSingle;
  const auto sol = solve_interpolation(s.problem, no_priors());
  expect_recovered(sol, s);
}

// Over two hours the double integration's Jacobian has a condition number near 1e9: a
// damping floor (1e-15 once) that is not small against its smallest singular values left
// Levenberg-Marquardt crawling 2 % per step, and single integration then started from a
// point kilometres off. Both stages must converge to the truth in a few steps.
TEST(InterpolationSolver, ConvergesToTheTruthOnATwoHourRecording) {
  const int samples = static_cast<int>(2 * 3600 / kThesisDt_s);
  for (const Integration mode : {Integration::kDouble, Integration::kSingle}) {
    NoiseFreeWalk s = make_synthetic(true, every(600.0, samples * kThesisDt_s), true, samples);
    s.problem.integration = mode;
    InterpolationOptions options;  // the defaults: the priors decide what 12 fixes cannot
    const auto sol = solve_interpolation(s.problem, options);
    EXPECT_TRUE(sol.converged) << static_cast<int>(mode);
    // measured: 8 steps for double integration (21 with the floor), 8 + 13 for single (34)
    EXPECT_LE(sol.iterations, mode == Integration::kDouble ? 12 : 28) << static_cast<int>(mode);
    EXPECT_LT(sol.worst_misfit_m, 1e-3) << static_cast<int>(mode);
    EXPECT_LT(worst_path_error(sol, s), 1e-2) << static_cast<int>(mode);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(sol.axes[static_cast<std::size_t>(a)].offset_counts, s.o[a], 0.01) << a;  // |g| prior: 0.3 sigma off the synthetic g
  }
}

// Once the path meets every fix, a step that gains less than converged_gain of the cost
// ends the solve: over five noisy seeds of a parallel single-integration walk (three fixes,
// flat valleys), the default (1e-6) stops far earlier than a descent to rounding (1e-12),
// at a path as close to the truth (measured: within 0.5 cm, the loose stop closer in 3 of 5).
TEST(InterpolationSolver, TheDefaultToleranceStopsEarlierAtAPathAsCloseToTheTruth) {
  int steps_default = 0, steps_strict = 0;
  for (int seed = 1; seed <= 5; ++seed) {
    NoiseFreeWalk s = make_synthetic(false, {16.0, 30.0, 2829 * kThesisDt_s}, false);
    s.problem.integration = Integration::kSingle;
    RandomStream rng(static_cast<std::uint64_t>(seed), "test.tolerance.counts");
    for (auto& c : s.problem.counts) c += 0.6 * Vec3(rng.normal(), rng.normal(), rng.normal());
    InterpolationOptions options;
    const auto loose = solve_interpolation(s.problem, options);
    options.converged_gain = 1e-12;
    options.max_iterations = 1000;
    const auto strict = solve_interpolation(s.problem, options);
    ASSERT_TRUE(strict.converged) << seed;
    steps_default += loose.iterations;
    steps_strict += strict.iterations;
    // the stricter descent reaches a lower cost, up to 64 units of chi^2 lower in a
    // valley it needs 953 steps to cross, but its path is no closer to the truth
    EXPECT_LE(strict.cost, loose.cost + 1e-9) << seed;
    EXPECT_LT(worst_path_error(loose, s), worst_path_error(strict, s) + 0.01) << seed;
  }
  // measured: 189 steps against 1373 (one seed needs 953 to converge to rounding)
  EXPECT_LT(2 * steps_default, steps_strict);
}

// The step limit decides "converged" only when it stops a descent that had not finished: a
// solve that converges on its last allowed step is converged.
TEST(InterpolationSolver, ConvergingOnTheLastAllowedStepIsConverged) {
  const NoiseFreeWalk s = make_synthetic(true, every(4.0, 38.0));
  InterpolationOptions options;
  const auto free_run = solve_interpolation(s.problem, options);
  ASSERT_TRUE(free_run.converged);
  ASSERT_GT(free_run.iterations, 1);
  options.max_iterations = free_run.iterations;
  const auto at_limit = solve_interpolation(s.problem, options);
  EXPECT_TRUE(at_limit.converged);
  EXPECT_EQ(at_limit.iterations, free_run.iterations);
  options.max_iterations = free_run.iterations - 1;
  EXPECT_FALSE(solve_interpolation(s.problem, options).converged);
}

TEST(InterpolationSolver, SeedsThreePointsCannotDetermineTheFreeBoard) {
  // the seed's finding: start, reference and end give 6 equations for 9 unknowns
  const NoiseFreeWalk s = make_synthetic(true, {16.0, 2829 * kThesisDt_s});
  try {
    solve_interpolation(s.problem, no_priors());
    FAIL() << "expected a SolveError";
  } catch (const SolveError& e) {
    EXPECT_NE(std::string(e.what()).find("underdetermined"), std::string::npos) << e.what();
  }
  // with the priors (datasheet scale and zero, normal gravity) the same problem is decided:
  // the path passes through the three points, the priors fill in what they cannot tell
  InterpolationOptions priors;
  const auto sol = solve_interpolation(s.problem, priors);
  EXPECT_LT(sol.worst_misfit_m, 0.01);
  EXPECT_LT(std::abs(sol.gravity_n.norm() - 9.8071), 0.05);
}

TEST(InterpolationSolver, ABoardThatNeverTurnsCannotSeparateOffsetFromGravity) {
  // a "free" board that keeps its attitude: R_i q and g_n are the same thing
  NoiseFreeWalk s = make_synthetic(true, every(4.0, 38.0), false);
  try {
    solve_interpolation(s.problem, no_priors());
    FAIL() << "expected a SolveError";
  } catch (const SolveError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("ill-conditioned"), std::string::npos) << what;
    EXPECT_NE(what.find("offset"), std::string::npos) << what;
    EXPECT_NE(what.find("gravity"), std::string::npos) << what;
  }
}

TEST(InterpolationSolver, SingleIntegrationCannotWalkBackWithoutTurning) {
  // GIVEN a parallel board that goes out 10 m along x and comes back (the seed's walk)
  NoiseFreeWalk s = make_synthetic(false, {}, false);
  auto& pb = s.problem;
  pb.counts.clear();
  pb.v0_n = Vec3::Zero();
  const int n = 2829;
  for (int i = 1; i <= n; ++i) {
    const double t = i * kThesisDt_s;
    const double acc = 0.3 * std::sin(2 * std::numbers::pi * t / (n * kThesisDt_s));  // out, brake, back
    pb.counts.push_back(s.o + Vec3(acc, 0, 9.81).cwiseQuotient(s.p));
  }
  pb.integration = Integration::kSingle;
  pb.fixes = {{from_seconds(n * kThesisDt_s / 2), Vec3(pb.start_n + Vec3(0, 0, 0)), 0.02}, {from_seconds(n * kThesisDt_s), pb.start_n, 0.02}};
  // the double-integrated path at mid-time is well ahead; put the fix there
  {
    NoiseFreeWalk copy = s;
    copy.problem.integration = Integration::kDouble;
    copy.problem.fixes.clear();
    Vec3 sk;
    Eigen::MatrixXd unused;
    Eigen::VectorXd theta(6);
    theta << s.p, s.p.cwiseProduct(s.o - kZero) + Vec3(0, 0, 9.81);
    interpolation_position(copy.problem, Integration::kDouble, theta, static_cast<std::size_t>(n / 2), sk, unused);
    pb.fixes.front().p_n = sk;
  }
  try {
    solve_interpolation(pb, {});
    FAIL() << "expected a SolveError";
  } catch (const SolveError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot pass through the known positions"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace navbench::estimator

#pragma once
// The seed's interpolation methods in one model (BOARD.md sec 6, eq 2.18-2.29), solved by
// Levenberg-Marquardt with an analytic Jacobian, for any number of known positions.
//
// Unknowns theta: the scale p (m/s^2 per count) and the centred offset q = p (o - c) per
// axis (c the datasheet zero, o the offset in counts), and for a free-moving board the
// specific force of gravity g_n in the navigation frame (the seed's unknown constant g).
// Per sample i, with a~_i = a_i - c the centred, temperature-corrected counts and R_i the
// board's attitude (identity for a parallel board):
//   acceleration  acc_i = R_i (p . a~_i - q) - g_n             (eq 2.26 done in one frame)
//   velocity      v_j   = v_0 + dt sum_{i<=j} acc_i            (eq 2.18 / 2.26)
//   double        s_k   = s_0 + dt sum_{j<=k} v_j              (eq 2.23 / 2.27-2.28)
//   single        s_k   = s_0 + dt sum_{j<=k} |v_j| R_j d      (eq 2.25 / 2.29)
// with d the board axis that points along the direction of travel. The seed subtracts
// T_i g in the board frame and integrates there (eq 2.27), which is not where the board
// moves; rotating the measurement into one frame keeps the model linear in theta for
// double integration. Single integration is non-linear through |v_j|. On a parallel board
// gravity is a constant per axis and is carried by q, as in the seed.
//
// Priors where the data cannot decide: the datasheet scale, the offset (the datasheet zero
// on a free board; on a parallel board, where q holds gravity, the reading at rest at the
// start) and g_n: |g_n| the normal gravity at the place, g_n near the frame's up.
// Every prior can be switched off; an underdetermined or
// ill-conditioned problem, or fixes the model cannot meet, is a SolveError with the reason.
// Cost: O(N) per Gauss-Newton step, a few steps.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/frames.h"
#include "common/recording.h"
#include "estimator/parallel_double_solver.h"

namespace navbench::estimator {

enum class Integration { kDouble, kSingle };

struct InterpolationOptions {
  double scale_prior_rel_sigma = 0.1;  // prior on p: datasheet value +- this fraction (1); 0 = none
  double offset_prior_counts = 30.0;   // prior on o around its centre (see offset_prior_q) +- this (counts); 0 = none
  double gravity_prior_mps2 = 0.01;    // free board: prior on |g_n|, normal gravity +- this (m/s^2); 0 = none
  double gravity_tilt_prior_deg = 5.0; // free board: g_n within this of the frame's up, 1 sigma (deg); 0 = none
  double max_condition = 1e10;         // larger condition numbers are reported as ill-posed (1)
  double max_misfit_m = 1.0;           // a fix missed by more than this and 5 sigma is an error (m)
  int max_iterations = 60;             // Levenberg-Marquardt steps (1)
  // once the path meets every fix (max_misfit_m), a step that gains less than this fraction
  // of (cost + residuals) ends the solve (1): Ceres' default function tolerance
  double converged_gain = 1e-6;
  template <class V> void visit(V& v) {
    v("scale_prior_rel_sigma", scale_prior_rel_sigma, "prior on the scale: datasheet +- this fraction (1); 0 = none", 0.0, 10.0);
    v("offset_prior_counts", offset_prior_counts, "prior on the offset around the datasheet zero (free board) or the static start's reading (parallel) +- this (counts); 0 = none", 0.0, 1e5);
    v("gravity_prior_mps2", gravity_prior_mps2, "free board: prior on |g|, normal gravity +- this (m/s^2); 0 = none", 0.0, 10.0);
    v("gravity_tilt_prior_deg", gravity_tilt_prior_deg, "free board: gravity within this of the frame's up (deg); 0 = none", 0.0, 90.0);
    v("max_condition", max_condition, "largest accepted condition number (1)", 1.0, 1e16);
    v("max_misfit_m", max_misfit_m, "a fix missed by more than this and 5 sigma is an error (m)", 0.0, 1e6);
    v("max_iterations", max_iterations, "Levenberg-Marquardt steps (1)", 1, 10000);
    v("converged_gain", converged_gain, "once every fix is met, a step gaining less than this fraction of (cost + residuals) ends the solve (1)", 1e-12, 1.0);
  }
};

struct InterpolationProblem {
  double dt_s = 0.0;                      // sample interval (s)
  std::vector<Vec3> counts;               // temperature-corrected accelerometer counts, x y z (counts)
  std::vector<Quat> q_nb;                 // attitude per sample; empty: a parallel board (R = I)
  bool free_board = false;                // estimate g_n (free board) or carry gravity in q (parallel)
  Integration integration = Integration::kDouble;
  Vec3 travel_axis_b = Vec3::UnitX();     // single integration: the board axis along the travel (unit)
  Vec3 start_n = Vec3::Zero();            // s_0 (m)
  Vec3 v0_n = Vec3::Zero();               // v_0 (m/s)
  std::vector<ReferencePoint> fixes;      // known positions after the start
  Vec3 nominal_offset_counts = Vec3::Zero();  // datasheet zero c (counts)
  Vec3 nominal_scale = Vec3::Zero();      // datasheet p per axis, sign included (m/s^2 per count)
  double gravity_mps2 = 9.80665;          // normal gravity at the place (m/s^2)
  Vec3 up_n = Vec3::UnitZ();              // free board: the frame's up, where g_n points (unit)
  // centre of the offset prior, in q's units (m/s^2): 0 (the datasheet zero) on a free
  // board; on a parallel board, where q carries gravity, the static start's mean reading
  Vec3 offset_prior_q = Vec3::Zero();
};

struct InterpolationSolution {
  std::array<AxisCalibration, 3> axes;
  Vec3 gravity_n = Vec3::Zero();          // free board: specific force of gravity (m/s^2)
  Vec3 gravity_sigma_n = Vec3::Zero();    // its 1-sigma uncertainty (m/s^2)
  double condition = 0.0;                 // of the column-scaled Jacobian at the solution (1)
  int iterations = 0;                     // Levenberg-Marquardt steps, both stages
  bool converged = true;                  // false: a stage stopped at max_iterations
  double worst_misfit_m = 0.0;            // largest coordinate miss at a fix (m)
  double cost = 0.0;                      // the least-squares cost at the solution: fixes and priors, chi^2 (1)
  std::vector<Vec3> path_n;               // s_k for k = 0..N at t = k dt (m)
};

InterpolationSolution solve_interpolation(const InterpolationProblem& problem, const InterpolationOptions& options);

// The double-integration fit alone (whatever problem.integration says: one pass over the
// recording): cost, path and misfit, without the checks that make solve_interpolation throw
// (fixes missed, ill-conditioned) and without the covariance; for a search over something
// outside theta (the start heading) that compares costs.
InterpolationSolution fit_interpolation(const InterpolationProblem& problem, const InterpolationOptions& options);

// The model's position s_k after k samples and its analytic Jacobian d s_k / d theta (3 x 6
// or 3 x 9), at the unknowns theta (p, q[, g_n]); for tests and tools.
void interpolation_position(const InterpolationProblem& problem, Integration integration, const Eigen::VectorXd& theta,
                            std::size_t k, Vec3& s_k, Eigen::MatrixXd& ds_dtheta);

// The unknowns' names, in theta order, for messages ("scale x", "offset y", "gravity z").
std::vector<std::string> interpolation_unknown_names(bool free_board);

}  // namespace navbench::estimator

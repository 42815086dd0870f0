#pragma once
// The seed's "parallel board, double integration" (eq 2.23), solved properly.
//
// Per axis, with a_i the (temperature-corrected) counts, sigma the scale and o the offset:
//   s_k = s_0 + k dt v_0 + dt^2 (sigma S_k - sigma o T_k),
//   S_k = sum_{i<=k} (k - i + 1) a_i  (a double running sum),  T_k = k (k + 1) / 2.
// With p = sigma and q = sigma o this is linear in (p, q): every known position gives one
// linear equation; two give the seed's exact solve, more give weighted least squares. A prior
// on the scale (the datasheet sensitivity) decides an axis the fixes cannot (an axis that does
// not move makes S_k proportional to T_k); without a prior such an axis is an error.
// O(N) time, no symbolic algebra. Gravity is not modelled: on a parallel board it is a
// constant per axis and ends up in the offset, as in the seed.
#include <array>
#include <vector>

#include "common/frames.h"
#include "common/recording.h"
#include "estimator/estimate.h"

namespace navbench::estimator {

struct ParallelDoubleOptions {
  double scale_prior_rel_sigma = 0.1;  // prior on sigma: datasheet value +- this fraction (1); 0 = no prior
  double max_condition = 1e10;         // larger condition numbers are reported as ill-posed (1)
  template <class V> void visit(V& v) {
    v("scale_prior_rel_sigma", scale_prior_rel_sigma, "prior on the scale: datasheet +- this fraction (1); 0 = none", 0.0, 10.0);
    v("max_condition", max_condition, "largest accepted condition number of the least-squares problem (1)", 1.0, 1e16);
  }
};

struct AxisCalibration {
  double scale_mps2_per_count = 0.0;  // sigma (m/s^2 per count)
  double offset_counts = 0.0;         // o: counts at zero specific force, gravity included (counts)
  double scale_sigma = 0.0;           // 1-sigma uncertainty of sigma (m/s^2 per count)
  double offset_sigma_counts = 0.0;   // 1-sigma uncertainty of o (counts)
  double condition = 0.0;             // condition number of the weighted problem (1)
};

// The three axes' calibrations as the typed estimate's accelerometer triad.
TriadCalibration accel_calibration(const std::array<AxisCalibration, 3>& axes, BiasDatum datum);

struct ParallelDoubleProblem {
  double dt_s = 0.0;                  // sample interval (s)
  std::vector<Vec3> counts;           // one row per sample, board axes x y z (counts)
  Vec3 start_n = Vec3::Zero();        // s_0 (m)
  Vec3 v0_n = Vec3::Zero();           // v_0 (m/s)
  std::vector<ReferencePoint> fixes;  // known positions after the start
  Vec3 nominal_offset_counts = Vec3::Zero();  // datasheet zero (centres the sums; prior-free)
  double nominal_scale_mps2_per_count = 0.0;  // datasheet sensitivity (prior mean)
};

struct ParallelDoubleSolution {
  std::array<AxisCalibration, 3> axes;
  std::vector<Vec3> path_n;  // s_k for k = 0..N at t = k dt (m)
};

// Throws SolveError naming the axis when the fixes do not determine it.
ParallelDoubleSolution solve_parallel_double(const ParallelDoubleProblem& problem, const ParallelDoubleOptions& options);

}  // namespace navbench::estimator

#include "estimator/parallel_double_solver.h"

#include <cmath>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "common/error.h"

namespace navbench::estimator {
namespace {

constexpr const char* kAxisNames[3] = {"x", "y", "z"};

// Double running sums S_k of the centred counts, k = 0..N (S_0 = 0).
std::vector<double> double_running_sum(const std::vector<Vec3>& counts, int axis, double centre) {
  std::vector<double> s(counts.size() + 1, 0.0);
  double c = 0.0;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    c += counts[i][axis] - centre;
    s[i + 1] = s[i] + c;
  }
  return s;
}

// Row of the linear model at fractional sample position x = t / dt (linear in between).
struct Row {
  double dp, dq, known;  // s(t) = known + dp p + dq q
};

Row model_row(const std::vector<double>& S, double x, double dt, double s0, double v0) {
  const double max_k = static_cast<double>(S.size() - 1);
  x = std::clamp(x, 0.0, max_k);
  const auto k = static_cast<std::size_t>(std::min(std::floor(x), max_k - 1 < 0 ? 0.0 : max_k - 1));
  const double u = S.size() > 1 ? x - static_cast<double>(k) : 0.0;
  auto at = [&](std::size_t j) {
    const double kk = static_cast<double>(j);
    return Row{dt * dt * S[j], -dt * dt * kk * (kk + 1) / 2, s0 + kk * dt * v0};
  };
  const Row a = at(k), b = at(std::min(k + 1, S.size() - 1));
  return {(1 - u) * a.dp + u * b.dp, (1 - u) * a.dq + u * b.dq, (1 - u) * a.known + u * b.known};
}

AxisCalibration solve_axis(const ParallelDoubleProblem& pb, const ParallelDoubleOptions& opt,
                           const std::vector<double>& S, int axis, Eigen::Vector2d& pq) {
  const std::size_t rows = pb.fixes.size() + (opt.scale_prior_rel_sigma > 0 ? 1 : 0);
  Eigen::MatrixXd A(rows, 2);
  Eigen::VectorXd b(rows);
  for (std::size_t f = 0; f < pb.fixes.size(); ++f) {
    const auto& fix = pb.fixes[f];
    const double sigma = fix.sigma_m > 0 ? fix.sigma_m : 1e-3;  // exact points: weight as 1 mm
    const Row r = model_row(S, to_seconds(fix.t_ns) / pb.dt_s, pb.dt_s, pb.start_n[axis], pb.v0_n[axis]);
    A.row(static_cast<Eigen::Index>(f)) << r.dp / sigma, r.dq / sigma;
    b[static_cast<Eigen::Index>(f)] = (fix.p_n[axis] - r.known) / sigma;
  }
  if (opt.scale_prior_rel_sigma > 0) {
    const double sigma_p = opt.scale_prior_rel_sigma * pb.nominal_scale_mps2_per_count;
    A.row(static_cast<Eigen::Index>(rows - 1)) << 1.0 / sigma_p, 0.0;
    b[static_cast<Eigen::Index>(rows - 1)] = pb.nominal_scale_mps2_per_count / sigma_p;
  }
  // column scaling so the condition number measures the problem, not the units
  const Eigen::Vector2d scale(A.col(0).norm(), A.col(1).norm());
  if (rows < 2 || scale.minCoeff() == 0.0)
    throw SolveError(fmt::format("axis {}: {} known positions (and no scale prior) cannot determine scale and offset",
                                 kAxisNames[axis], pb.fixes.size()));
  const Eigen::MatrixXd As = A * scale.cwiseInverse().asDiagonal();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(As, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const double condition = svd.singularValues()[0] / svd.singularValues()[1];
  if (!(condition < opt.max_condition))
    throw SolveError(fmt::format(
        "axis {}: scale and offset are not separable from these known positions (condition number {:.3g}); "
        "the axis barely moves between them: give a scale prior (scale_prior_rel_sigma) or more fixes",
        kAxisNames[axis], condition));
  pq = scale.cwiseInverse().asDiagonal() * svd.solve(b);
  const Eigen::Matrix2d cov = (A.transpose() * A).inverse();
  AxisCalibration cal;
  cal.scale_mps2_per_count = pq[0];
  cal.offset_counts = pb.nominal_offset_counts[axis] + pq[1] / pq[0];
  cal.scale_sigma = std::sqrt(cov(0, 0));
  // o = c + q / p: first-order propagation
  const Eigen::Vector2d grad(-pq[1] / (pq[0] * pq[0]), 1.0 / pq[0]);
  cal.offset_sigma_counts = std::sqrt(grad.dot(cov * grad));
  cal.condition = condition;
  return cal;
}

}  // namespace

TriadCalibration accel_calibration(const std::array<AxisCalibration, 3>& axes, BiasDatum datum) {
  TriadCalibration t;
  for (int a = 0; a < 3; ++a) {
    const AxisCalibration& c = axes[static_cast<std::size_t>(a)];
    t.bias_counts[a] = c.offset_counts;
    t.bias_sigma_counts[a] = c.offset_sigma_counts;
    t.scale_si_per_count[a] = c.scale_mps2_per_count;
    t.scale_sigma_si_per_count[a] = c.scale_sigma;
  }
  t.datum = datum;
  return t;
}

ParallelDoubleSolution solve_parallel_double(const ParallelDoubleProblem& pb, const ParallelDoubleOptions& opt) {
  if (pb.counts.empty()) throw SolveError("no samples");
  if (!(pb.dt_s > 0)) throw SolveError("sample interval must be positive");
  ParallelDoubleSolution out;
  out.path_n.assign(pb.counts.size() + 1, Vec3::Zero());
  for (int axis = 0; axis < 3; ++axis) {
    const std::vector<double> S = double_running_sum(pb.counts, axis, pb.nominal_offset_counts[axis]);
    Eigen::Vector2d pq;
    out.axes[static_cast<std::size_t>(axis)] = solve_axis(pb, opt, S, axis, pq);
    for (std::size_t k = 0; k < S.size(); ++k) {
      const Row r = model_row(S, static_cast<double>(k), pb.dt_s, pb.start_n[axis], pb.v0_n[axis]);
      out.path_n[k][axis] = r.known + r.dp * pq[0] + r.dq * pq[1];
    }
  }
  return out;
}

}  // namespace navbench::estimator

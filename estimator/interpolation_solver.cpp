#include "estimator/interpolation_solver.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "common/error.h"
#include "common/frames.h"
#include "estimator/interpolation_pass.h"

namespace navbench::estimator {
namespace {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;

constexpr double kExactPointSigma_m = 1e-3;  // reference points given without sigma weigh as 1 mm

// A fix's miss: the largest coordinate difference (m); and the largest the solution may
// have: the misfit limit or 5 sigma (m).
double miss_m(const Vec3& at, const ReferencePoint& fix) { return (at - fix.p_n).cwiseAbs().maxCoeff(); }
double allowed_miss_m(const ReferencePoint& fix, const InterpolationOptions& opt) {
  return std::max(opt.max_misfit_m, 5.0 * fix.sigma_m);
}

// A position at a fractional sample index x: s(x) = (1 - u) s_k + u s_{k+1}.
struct FixSite {
  std::size_t k = 0;
  double u = 0.0;
};

// The offset prior's centre in theta's q (measured from `centre`): offset_prior_q is
// measured from the datasheet zero c, and q_centre = q_c - p (centre - c).
Vec3 offset_prior_centre(const InterpolationProblem& pb, const Vec3& centre) {
  return pb.offset_prior_q - pb.nominal_scale.cwiseProduct(centre - pb.nominal_offset_counts);
}

struct Fit {
  Vector residual;
  Matrix jacobian;
  std::vector<Vec3> positions;  // the model's position at each fix (m)
  double cost() const { return residual.squaredNorm(); }
};

class LeastSquares {
 public:
  LeastSquares(const InterpolationProblem& pb, const InterpolationOptions& opt, const InterpolationPass& model)
      : pb_(pb), opt_(opt), model_(model) {
    const double max_k = static_cast<double>(pb.counts.size());
    for (const auto& fix : pb.fixes) {
      const double x = std::clamp(to_seconds(fix.t_ns) / pb.dt_s, 0.0, max_k);
      const auto k = static_cast<std::size_t>(std::min(std::floor(x), max_k - 1));
      sites_.push_back({k, x - static_cast<double>(k)});
      indices_.push_back(k);
      indices_.push_back(k + 1);
    }
    std::sort(indices_.begin(), indices_.end());
    indices_.erase(std::unique(indices_.begin(), indices_.end()), indices_.end());
    // fix i is complete once the site after its sample (position index_of(k) + 1) is done
    for (std::size_t i = 0; i < sites_.size(); ++i) completion_order_.push_back(i);
    auto last_site = [&](std::size_t i) { return index_of(sites_[i].k) + 1; };
    std::stable_sort(completion_order_.begin(), completion_order_.end(),
                     [&](std::size_t a, std::size_t b) { return last_site(a) < last_site(b); });
    for (const std::size_t i : completion_order_) completion_site_.push_back(last_site(i));
  }

  int prior_rows() const {
    int rows = opt_.scale_prior_rel_sigma > 0 ? 3 : 0;
    rows += opt_.offset_prior_counts > 0 ? 3 : 0;
    if (pb_.free_board) {
      rows += opt_.gravity_prior_mps2 > 0 ? 1 : 0;
      rows += opt_.gravity_tilt_prior_deg > 0 ? 2 : 0;
    }
    return rows;
  }
  int rows() const { return 3 * static_cast<int>(pb_.fixes.size()) + prior_rows(); }

  // the fit passes every fix within the misfit limit (the check the solution must pass)
  bool meets_fixes(const Fit& f) const {
    for (std::size_t i = 0; i < f.positions.size(); ++i)
      if (miss_m(f.positions[i], pb_.fixes[i]) > allowed_miss_m(pb_.fixes[i], opt_)) return false;
    return true;
  }

  // path_out: also every s_k, from a real pass (the final evaluation: fit, misfit and path
  // from one pass over the recording)
  Fit fit(const Vector& theta, std::vector<Vec3>* path_out = nullptr) const {
    if (path_out)
      model_.evaluate(theta, indices_, s_buffer_, j_buffer_, path_out);
    else
      evaluate(theta, s_buffer_, j_buffer_);
    return fit_from_buffers(theta);
  }

  // The fit at theta, or nothing as soon as the priors and the fixes passed so far already
  // cost more than `bound`: a trial step Levenberg-Marquardt will reject then costs part of a
  // pass, often a small part (a bad step misses the first fix by kilometres), not a whole one.
  // The margin keeps every trial that could be accepted to the end, so the steps taken are
  // those of the full evaluation.
  std::optional<Fit> fit_below(const Vector& theta, double bound) const {
    if (model_.linear()) return fit(theta);  // no pass to save
    Fit priors{Vector::Zero(prior_rows()), Matrix::Zero(prior_rows(), model_.unknowns()), {}};
    add_priors(theta, priors, 0);
    const double limit = bound * (1.0 + 1e-9) + 1e-300;
    double partial = priors.cost();
    std::size_t done = 0;  // fixes (in the order they complete) already summed
    const std::function<bool(std::size_t)> keep_going = [&](std::size_t sites_done) {
      for (; done < completion_order_.size() && completion_site_[done] < sites_done; ++done) {
        const std::size_t i = completion_order_[done];
        partial += residual_of(i, s_buffer_).squaredNorm();
      }
      return partial <= limit;
    };
    model_.evaluate(theta, indices_, s_buffer_, j_buffer_, nullptr, &keep_going);
    if (s_buffer_.size() < indices_.size()) return std::nullopt;
    return fit_from_buffers(theta);
  }

 private:
  // the model's position at fix i, between the sites of its sample k and k + 1 (indices_ holds both)
  Vec3 position_of(std::size_t i, const std::vector<Vec3>& s) const {
    const auto& site = sites_[i];
    const std::size_t a = index_of(site.k);
    return (1 - site.u) * s[a] + site.u * s[a + 1];
  }
  Vec3 residual_of(std::size_t i, const std::vector<Vec3>& s) const {
    return weight(i) * (position_of(i, s) - pb_.fixes[i].p_n);
  }
  double weight(std::size_t i) const { return 1.0 / (pb_.fixes[i].sigma_m > 0 ? pb_.fixes[i].sigma_m : kExactPointSigma_m); }

  Fit fit_from_buffers(const Vector& theta) const {
    const std::vector<Vec3>& s = s_buffer_;
    const std::vector<PassJacobian>& J = j_buffer_;
    const int n = model_.unknowns();
    Fit f{Vector::Zero(rows()), Matrix::Zero(rows(), n), {}};
    f.positions.reserve(sites_.size());
    int row = 0;
    for (std::size_t i = 0; i < sites_.size(); ++i) {
      const auto& site = sites_[i];
      const std::size_t a = index_of(site.k);
      const double w = weight(i);
      const Vec3 position = position_of(i, s);
      const PassJacobian jac = (1 - site.u) * J[a] + site.u * J[a + 1];
      f.positions.push_back(position);
      f.residual.segment<3>(row) = w * (position - pb_.fixes[i].p_n);
      f.jacobian.middleRows(row, 3) = w * jac.leftCols(n);
      row += 3;
    }
    add_priors(theta, f, row);
    return f;
  }

  // Double integration is linear in theta: one pass over the recording gives s and J at the
  // fixes, and every later theta is s0 + J (theta - theta0), so Levenberg-Marquardt does not
  // go over the recording again. Single integration needs a pass per evaluation.
  void evaluate(const Vector& theta, std::vector<Vec3>& s, std::vector<PassJacobian>& J) const {
    if (!model_.linear()) return model_.evaluate(theta, indices_, s, J);
    if (cached_theta_.size() == 0) {
      model_.evaluate(theta, indices_, cached_s_, cached_j_);
      cached_theta_ = theta;
    }
    Eigen::Matrix<double, 9, 1> delta = Eigen::Matrix<double, 9, 1>::Zero();
    delta.head(theta.size()) = theta - cached_theta_;
    s.resize(cached_s_.size());
    for (std::size_t i = 0; i < s.size(); ++i) s[i] = cached_s_[i] + cached_j_[i] * delta;
    J = cached_j_;
  }

  std::size_t index_of(std::size_t k) const {
    return static_cast<std::size_t>(std::lower_bound(indices_.begin(), indices_.end(), k) - indices_.begin());
  }

  void add_priors(const Vector& theta, Fit& f, int row) const {
    if (opt_.scale_prior_rel_sigma > 0)
      for (int a = 0; a < 3; ++a, ++row) {
        const double sigma = opt_.scale_prior_rel_sigma * std::abs(pb_.nominal_scale[a]);
        f.residual[row] = (theta[a] - pb_.nominal_scale[a]) / sigma;
        f.jacobian(row, a) = 1.0 / sigma;
      }
    if (opt_.offset_prior_counts > 0)
      for (int a = 0; a < 3; ++a, ++row) {
        // q = p (o - c): the prior on o - c, in m/s^2 at the datasheet scale
        const double sigma = opt_.offset_prior_counts * std::abs(pb_.nominal_scale[a]);
        f.residual[row] = (theta[3 + a] - offset_prior_centre(pb_, model_.centre())[a]) / sigma;
        f.jacobian(row, 3 + a) = 1.0 / sigma;
      }
    if (!pb_.free_board) return;
    // gravity: its magnitude is the normal gravity at the place; it points near the frame's up
    const Vec3 g = theta.segment<3>(6);
    const Vec3 up = pb_.up_n.normalized();
    const Vec3 across1 = up.unitOrthogonal(), across2 = up.cross(across1);
    if (opt_.gravity_prior_mps2 > 0) {
      f.residual[row] = (g.norm() - pb_.gravity_mps2) / opt_.gravity_prior_mps2;
      f.jacobian.block<1, 3>(row, 6) = g.transpose() / (g.norm() * opt_.gravity_prior_mps2);
      ++row;
    }
    if (opt_.gravity_tilt_prior_deg > 0) {
      const double sigma = pb_.gravity_mps2 * std::sin(opt_.gravity_tilt_prior_deg * kRadPerDeg);
      for (const Vec3& axis : {across1, across2}) {
        f.residual[row] = axis.dot(g) / sigma;
        f.jacobian.block<1, 3>(row, 6) = axis.transpose() / sigma;
        ++row;
      }
    }
  }

  const InterpolationProblem& pb_;
  const InterpolationOptions& opt_;
  const InterpolationPass& model_;
  std::vector<FixSite> sites_;
  std::vector<std::size_t> indices_;
  std::vector<std::size_t> completion_order_, completion_site_;  // fixes by the site that completes them
  // buffers kept between passes: with a fix every second, a fresh 16 MB per pass costs
  // more in page faults than the pass itself
  mutable std::vector<Vec3> s_buffer_;
  mutable std::vector<PassJacobian> j_buffer_;
  mutable Vector cached_theta_;
  mutable std::vector<Vec3> cached_s_;
  mutable std::vector<PassJacobian> cached_j_;
};

struct Descent {
  int steps = 0;
  bool converged = false;  // false: stopped at the step limit
};

// Levenberg-Marquardt with Marquardt's diagonal scaling. Every trial costs a pass over the
// recording, so it stops as soon as a step gains only rounding, or, once the path meets the
// fixes, less than converged_gain of the cost.
Descent levenberg_marquardt(const LeastSquares& ls, Vector& theta, int max_iterations, double converged_gain,
                            double lambda) {
  Fit current = ls.fit(theta);
  const double rows = static_cast<double>(ls.rows());
  for (int it = 1; it <= max_iterations; ++it) {
    // columns scaled to unit norm, and the damped problem solved by QR on the augmented
    // system [J D^-1; sqrt(lambda) I]: normal equations would square a condition number
    // that reaches 1e8 on long recordings and make each step inexact
    const Vector scale = current.jacobian.colwise().norm().transpose().cwiseMax(1e-300);
    const Matrix scaled = current.jacobian * scale.cwiseInverse().asDiagonal();
    const auto n = scaled.cols();
    for (;;) {
      Matrix augmented(scaled.rows() + n, n);
      augmented << scaled, std::sqrt(lambda) * Matrix::Identity(n, n);
      Vector rhs = Vector::Zero(scaled.rows() + n);
      rhs.head(scaled.rows()) = -current.residual;
      const Vector scaled_step = augmented.colPivHouseholderQr().solve(rhs);
      const Vector step = scale.cwiseInverse().asDiagonal() * scaled_step;
      // the decrease the linearised model promises: when even that is rounding (below
      // 1e-10 of a unit of chi^2 per residual), no step can do better and no pass is spent
      const double promised = current.cost() - (current.residual + scaled * scaled_step).squaredNorm();
      if (!(promised > 1e-10 * (current.cost() + rows))) return {it, true};
      std::optional<Fit> maybe = ls.fit_below(theta + step, current.cost());
      if (maybe && maybe->cost() <= current.cost()) {
        Fit& trial = *maybe;
        const double gained = current.cost() - trial.cost();
        // converged: a gain far below one unit of chi^2 per residual is rounding, not
        // progress; and once the path meets every fix, a gain below converged_gain (Ceres'
        // function tolerance) is not worth a pass. The looser test alone stopped single
        // integration in its long flat valleys before the path met the fixes (2 of 10
        // walk_magnetic_disturbances parallel-single runs failed the misfit check)
        const double scale_of_cost = current.cost() + rows;
        const bool converged = gained <= 1e-9 * scale_of_cost ||
                               (gained <= converged_gain * scale_of_cost && ls.meets_fixes(trial));
        theta += step;
        current = std::move(trial);
        // below 1e-20 the damping is nothing against unit columns: pure Gauss-Newton. A
        // double integration over hours has a condition number of 1e8-1e10, and a floor of
        // 1e-15 damped its weakest directions to 1 % of a step: on the 10.5-hour bench it
        // had not converged after 60 steps, and single integration started kilometres off
        lambda /= 10.0;
        if (lambda < 1e-20) lambda = 0.0;
        if (converged) return {it, true};
        break;
      }
      lambda = std::max(10.0 * lambda, 1e-12);  // a rejected Gauss-Newton step retries slightly damped
      if (lambda > 1e8) return {it, true};  // no descent left: at the minimum to rounding
    }
  }
  return {max_iterations, false};
}

// The priors' centres: the datasheet scale, the offset prior's centre and gravity along up.
Vector initial_guess(const InterpolationProblem& pb, const Vec3& centre) {
  Vector theta = Vector::Zero(pb.free_board ? 9 : 6);
  theta.segment<3>(0) = pb.nominal_scale;
  theta.segment<3>(3) = offset_prior_centre(pb, centre);
  if (pb.free_board) theta.segment<3>(6) = pb.gravity_mps2 * pb.up_n.normalized();
  return theta;
}

// The model is centred on the recording's mean counts: a 10-hour double integration
// multiplies the counts by about 1e17 (m per count), and centring removes the large common
// part that the offsets and gravity would otherwise cancel to 16 digits.
Vec3 mean_counts(const InterpolationProblem& pb) {
  Vec3 sum = Vec3::Zero();
  for (const auto& c : pb.counts) sum += c;
  return sum / static_cast<double>(pb.counts.size());
}

void check_determined(const LeastSquares& ls, const InterpolationProblem& pb, int n) {
  if (ls.rows() >= n) return;
  throw SolveError(fmt::format(
      "{} known positions give {} equations and the priors {} more, for {} unknowns ({}): the problem is "
      "underdetermined (the seed's free-moving case: three points, 6 independent equations, 9 unknowns); "
      "give more fixes or switch the priors on",
      pb.fixes.size(), 3 * pb.fixes.size(), ls.prior_rows(), n,
      pb.free_board ? "scale, offset and gravity per axis" : "scale and offset per axis"));
}

double checked_condition(const Matrix& jacobian, const InterpolationProblem& pb, const InterpolationOptions& opt) {
  const Vector scale = jacobian.colwise().norm().transpose();
  const auto names = interpolation_unknown_names(pb.free_board);
  for (int c = 0; c < scale.size(); ++c)
    if (scale[c] == 0.0)
      throw SolveError(fmt::format("{} does not enter the model at the fixes and has no prior", names[static_cast<std::size_t>(c)]));
  const Matrix scaled = jacobian * scale.cwiseInverse().asDiagonal();
  const Eigen::JacobiSVD<Matrix> svd(scaled, Eigen::ComputeThinV);
  const Vector sv = svd.singularValues();
  const double condition = sv[0] / sv[sv.size() - 1];
  if (condition < opt.max_condition) return condition;
  // name the unknowns that the weakest direction mixes
  const Vector weakest = svd.matrixV().col(sv.size() - 1).cwiseAbs();
  std::vector<int> order(static_cast<std::size_t>(weakest.size()));
  for (int i = 0; i < weakest.size(); ++i) order[static_cast<std::size_t>(i)] = i;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return weakest[a] > weakest[b]; });
  throw SolveError(fmt::format(
      "ill-conditioned (condition number {:.3g}): the fixes cannot separate {} from {}; "
      "give priors, more fixes, or motion that excites them",
      condition, names[static_cast<std::size_t>(order[0])], names[static_cast<std::size_t>(order[1])]));
}

void check_misfit(const Fit& fit, const InterpolationProblem& pb, const InterpolationOptions& opt, InterpolationSolution& out) {
  const std::vector<Vec3>& at = fit.positions;
  for (std::size_t i = 0; i < at.size(); ++i) {
    const double miss = miss_m(at[i], pb.fixes[i]);
    out.worst_misfit_m = std::max(out.worst_misfit_m, miss);
    if (miss > allowed_miss_m(pb.fixes[i], opt))
      throw SolveError(fmt::format(
          "the model cannot pass through the known positions: it misses the one at t = {:.3f} s by {:.3g} m{}",
          to_seconds(pb.fixes[i].t_ns), miss,
          pb.integration == Integration::kSingle
              ? " (single integration moves the board only forward along its travel axis: it cannot follow "
                "motion backwards or sideways, such as walking back without turning; or one calibration "
                "cannot hold over the whole run)"
              : ""));
  }
}

void fill_calibration(const Vec3& centre, bool free_board, const Vector& theta, const Matrix& cov, InterpolationSolution& out) {
  for (int a = 0; a < 3; ++a) {
    AxisCalibration& c = out.axes[static_cast<std::size_t>(a)];
    const double p = theta[a], q = theta[3 + a];
    c.scale_mps2_per_count = p;
    c.offset_counts = centre[a] + q / p;
    c.scale_sigma = std::sqrt(cov(a, a));
    const Eigen::Vector2d grad(-q / (p * p), 1.0 / p);  // o = c + q / p
    Eigen::Matrix2d c2;
    c2 << cov(a, a), cov(a, 3 + a), cov(3 + a, a), cov(3 + a, 3 + a);
    c.offset_sigma_counts = std::sqrt(grad.dot(c2 * grad));
    c.condition = out.condition;
  }
  if (free_board) {
    out.gravity_n = theta.segment<3>(6);
    out.gravity_sigma_n = cov.diagonal().segment<3>(6).cwiseSqrt();
  }
}

}  // namespace

void interpolation_position(const InterpolationProblem& problem, Integration integration, const Eigen::VectorXd& theta,
                            std::size_t k, Vec3& s_k, Eigen::MatrixXd& ds_dtheta) {
  std::vector<Vec3> s;
  std::vector<PassJacobian> J;
  InterpolationPass(problem, integration, problem.nominal_offset_counts).evaluate(theta, {k}, s, J);
  if (s.empty()) throw SolveError(fmt::format("sample {} is beyond the recording ({} samples)", k, problem.counts.size()));
  s_k = s.front();
  ds_dtheta = J.front().leftCols(theta.size());
}

std::vector<std::string> interpolation_unknown_names(bool free_board) {
  std::vector<std::string> names = {"scale x", "scale y", "scale z", "offset x", "offset y", "offset z"};
  if (free_board) names.insert(names.end(), {"gravity x", "gravity y", "gravity z"});
  return names;
}

namespace {

struct FitResult {
  Vector theta;
  Vec3 centre;
  Fit fit;
};

// Single integration from the double-integration solution; when that minimum misses a fix,
// also from the priors' centres and from the double-integration scales 5 % either way, and
// the cheapest wins. |v| makes the cost curved with several valleys, and which one the descent
// ends in can turn on rounding: the same walk turned to face west (counts that differ from
// facing east only by rounding in the physics) failed on other seeds (30, 47, 60 of 104)
// than facing east (45, 104); with the restarts neither failed on any.
Vector single_integration_minimum(const LeastSquares& ls, const InterpolationProblem& pb, const InterpolationOptions& opt,
                                  const Vec3& centre, const Vector& from_double, InterpolationSolution& out) {
  auto descend = [&](Vector theta) {
    const Descent descent = levenberg_marquardt(ls, theta, opt.max_iterations, opt.converged_gain, 1e-3);
    out.iterations += descent.steps;
    out.converged = out.converged && descent.converged;
    return theta;
  };
  Vector best = descend(from_double);
  Fit best_fit = ls.fit(best);
  if (ls.meets_fixes(best_fit)) return best;
  std::vector<Vector> starts = {initial_guess(pb, centre), from_double, from_double};
  starts[1].head<3>() *= 0.95;
  starts[2].head<3>() *= 1.05;
  for (const Vector& start : starts) {
    const Vector theta = descend(start);
    if (Fit fit = ls.fit(theta); fit.cost() < best_fit.cost()) best = theta, best_fit = std::move(fit);
  }
  return best;
}

FitResult fit_theta(const InterpolationProblem& pb, const InterpolationOptions& opt, Integration integration,
                    InterpolationSolution& out) {
  if (pb.counts.empty()) throw SolveError("no samples");
  if (!(pb.dt_s > 0)) throw SolveError("sample interval must be positive");
  if (!pb.q_nb.empty() && pb.q_nb.size() != pb.counts.size()) throw SolveError("one attitude per sample is needed");
  if (pb.free_board && pb.q_nb.empty()) throw SolveError("a free-moving board needs its attitude");
  const Vec3 centre = mean_counts(pb);
  Vector theta = initial_guess(pb, centre);
  // double integration first: it is linear, so its solution is unique and starts single integration
  const InterpolationPass linear(pb, Integration::kDouble, centre);
  const LeastSquares linear_ls(pb, opt, linear);
  check_determined(linear_ls, pb, linear.unknowns());
  // double integration is linear but for |g|: start as Gauss-Newton; single integration is
  // curved through |v|: start damped, so that fewer trial steps (passes) are rejected
  const Descent linear_descent = levenberg_marquardt(linear_ls, theta, opt.max_iterations, opt.converged_gain, 1e-12);
  out.iterations = linear_descent.steps;
  out.converged = linear_descent.converged;
  const InterpolationPass model(pb, integration, centre);
  const LeastSquares ls(pb, opt, model);
  if (integration == Integration::kSingle) theta = single_integration_minimum(ls, pb, opt, centre, theta, out);
  Fit fit = ls.fit(theta, &out.path_n);
  out.cost = fit.cost();
  return {theta, centre, std::move(fit)};
}

}  // namespace

InterpolationSolution fit_interpolation(const InterpolationProblem& pb, const InterpolationOptions& opt) {
  InterpolationSolution out;
  const FitResult r = fit_theta(pb, opt, Integration::kDouble, out);
  for (std::size_t i = 0; i < r.fit.positions.size(); ++i)
    out.worst_misfit_m = std::max(out.worst_misfit_m, miss_m(r.fit.positions[i], pb.fixes[i]));
  return out;
}

InterpolationSolution solve_interpolation(const InterpolationProblem& pb, const InterpolationOptions& opt) {
  InterpolationSolution out;
  const FitResult r = fit_theta(pb, opt, pb.integration, out);
  // a model that cannot meet the fixes is the more basic failure: report it first
  check_misfit(r.fit, pb, opt, out);
  out.condition = checked_condition(r.fit.jacobian, pb, opt);
  fill_calibration(r.centre, pb.free_board, r.theta, (r.fit.jacobian.transpose() * r.fit.jacobian).inverse(), out);
  return out;
}

}  // namespace navbench::estimator

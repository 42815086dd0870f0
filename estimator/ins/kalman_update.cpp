#include "estimator/ins/kalman_update.h"

#include <cmath>

#include <Eigen/Dense>

namespace navbench::estimator::ins {
namespace {

// The regularised lower incomplete gamma function P(a, x): its series below x = a + 1, its
// continued fraction (Lentz) above (Press et al., Numerical Recipes, 3rd ed., sec 6.2).
double gamma_p(double a, double x) {
  if (x <= 0.0) return 0.0;
  const double log_prefactor = a * std::log(x) - x - std::lgamma(a);
  if (x < a + 1.0) {
    double term = 1.0 / a, sum = term;
    for (int n = 1; n < 500 && std::abs(term) > 1e-16 * std::abs(sum); ++n) sum += term *= x / (a + n);
    return sum * std::exp(log_prefactor);
  }
  constexpr double kTiny = 1e-300;
  double b = x + 1.0 - a, c = 1.0 / kTiny, d = 1.0 / b, h = d;
  for (int i = 1; i < 500; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    d = std::abs(d) < kTiny ? kTiny : d;
    c = b + an / c;
    c = std::abs(c) < kTiny ? kTiny : c;
    d = 1.0 / d;
    const double step = d * c;
    h *= step;
    if (std::abs(step - 1.0) < 1e-16) break;
  }
  return 1.0 - std::exp(log_prefactor) * h;
}

}  // namespace

double chi_square_quantile(int dof, double probability) {
  // bisection on the chi-square CDF, P(dof / 2, x / 2): monotone, and fast enough for the
  // few gates a filter sets up
  double lo = 0.0, hi = dof + 20.0 * std::sqrt(2.0 * dof) + 50.0;
  for (int i = 0; i < 200 && hi - lo > 1e-10 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (gamma_p(0.5 * dof, 0.5 * mid) < probability ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

UpdateResult kalman_update(NominalState& x, ErrorCov& P, const Measurement& m, double gate_nis) {
  UpdateResult out;
  const Eigen::MatrixXd PHt = P * m.H.transpose();
  const Eigen::MatrixXd S = m.H * PHt + m.R;
  const Eigen::LDLT<Eigen::MatrixXd> S_ldlt(S);
  if (S_ldlt.info() != Eigen::Success) return out;
  out.nis = m.residual.dot(S_ldlt.solve(m.residual));
  if (!std::isfinite(out.nis) || (gate_nis > 0 && out.nis > gate_nis)) return out;
  const Eigen::MatrixXd K = S_ldlt.solve(PHt.transpose()).transpose();
  out.correction = K * m.residual;
  // P - K H P, symmetrised: the Joseph form's two 28 x 28 x 28 products cost more than the
  // rest of an epoch, and with the optimal gain both are the same to rounding
  P.noalias() -= K * PHt.transpose();
  P = 0.5 * (P + P.transpose());
  x = inject(x, out.correction);
  out.accepted = true;
  return out;
}

}  // namespace navbench::estimator::ins

#include "bench/allan.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <Eigen/Dense>

#include "common/error.h"

namespace navbench::bench {
namespace {

const double kFlicker = 2.0 * std::log(2.0) / std::numbers::pi;  // AVAR of unit flicker

}  // namespace

std::vector<AllanPoint> overlapping_allan(const std::vector<double>& rate, double dt_s) {
  const std::size_t n = rate.size();
  if (n < 9) throw SolveError("Allan deviation: fewer than 9 samples");
  // theta_j = dt * sum_{i<j} rate_i, in long double: 1e6 samples of a large mean
  std::vector<long double> theta(n + 1, 0.0L);
  for (std::size_t i = 0; i < n; ++i) theta[i + 1] = theta[i] + static_cast<long double>(rate[i]) * static_cast<long double>(dt_s);
  std::vector<std::size_t> ms;
  for (double m = 1; m <= static_cast<double>(n) / 3.0; m *= std::pow(10.0, 0.1)) {
    const auto mi = static_cast<std::size_t>(std::llround(m));
    if (ms.empty() || mi != ms.back()) ms.push_back(mi);
  }
  std::vector<AllanPoint> out;
  for (const std::size_t m : ms) {
    const double tau = static_cast<double>(m) * dt_s;
    long double sum = 0.0L;
    const std::size_t terms = n + 1 - 2 * m;
    for (std::size_t k = 0; k < terms; ++k) {
      const long double d = theta[k + 2 * m] - 2.0L * theta[k + m] + theta[k];
      sum += d * d;
    }
    const double avar = static_cast<double>(sum / (2.0L * static_cast<long double>(tau) * static_cast<long double>(tau) * static_cast<long double>(terms)));
    out.push_back({tau, std::sqrt(avar), static_cast<double>(n) / static_cast<double>(m)});
  }
  return out;
}

double AllanFit::model_adev(double tau_s) const {
  return std::sqrt(white * white / tau_s + kFlicker * bias_instability * bias_instability + random_walk * random_walk * tau_s / 3.0);
}

AllanFit fit_allan(const std::vector<AllanPoint>& points) {
  std::array<bool, 3> use = {true, true, true};
  Eigen::Vector3d coeff = Eigen::Vector3d::Zero();
  for (int round = 0; round < 3; ++round) {
    std::vector<int> cols;
    for (int c = 0; c < 3; ++c)
      if (use[static_cast<std::size_t>(c)]) cols.push_back(c);
    Eigen::MatrixXd A(static_cast<Eigen::Index>(points.size()), static_cast<Eigen::Index>(cols.size()));
    Eigen::VectorXd b(static_cast<Eigen::Index>(points.size()));
    for (std::size_t i = 0; i < points.size(); ++i) {
      const auto& p = points[i];
      const double avar = p.adev * p.adev;
      // relative uncertainty of an AVAR estimate: about 1 / sqrt(clusters - 1)
      const double w = 1.0 / (avar * std::sqrt(1.0 / std::max(p.clusters - 1.0, 1.0)));
      const std::array<double, 3> basis = {1.0 / p.tau_s, kFlicker, p.tau_s / 3.0};
      for (std::size_t j = 0; j < cols.size(); ++j) A(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = w * basis[static_cast<std::size_t>(cols[j])];
      b[static_cast<Eigen::Index>(i)] = w * avar;
    }
    const Eigen::VectorXd x = A.colPivHouseholderQr().solve(b);
    coeff.setZero();
    bool negative = false;
    for (std::size_t j = 0; j < cols.size(); ++j) {
      coeff[cols[j]] = x[static_cast<Eigen::Index>(j)];
      if (x[static_cast<Eigen::Index>(j)] < 0) {
        use[static_cast<std::size_t>(cols[j])] = false;
        negative = true;
      }
    }
    if (!negative) break;
  }
  coeff = coeff.cwiseMax(0.0);
  return {std::sqrt(coeff[0]), std::sqrt(coeff[1]), std::sqrt(coeff[2])};
}

}  // namespace navbench::bench

#include "estimator/mag_calibration.h"

#include <cmath>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "common/error.h"

namespace navbench::estimator {
namespace {

using Vector10 = Eigen::Matrix<double, 10, 1>;

// The quadric x^T A x + b^T x + c = 0 in the centred, scaled coordinates x = (m - centre) / scale.
struct Quadric {
  Mat3 A;
  Vec3 b;
  double c;
};

constexpr double kMinCondition = 1e-9;  // smallest accepted eigenvalue ratio of the design (1)

Quadric fit_quadric(const std::vector<Vec3>& x, std::size_t skip_begin, std::size_t skip_end) {
  // rows (x^2, y^2, z^2, 2xy, 2xz, 2yz, x, y, z, 1): the null vector of the design is the quadric
  Eigen::Matrix<double, 10, 10> normal = Eigen::Matrix<double, 10, 10>::Zero();
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (i >= skip_begin && i < skip_end) continue;
    const Vec3& v = x[i];
    Vector10 row;
    row << v.x() * v.x(), v.y() * v.y(), v.z() * v.z(), 2 * v.x() * v.y(), 2 * v.x() * v.z(), 2 * v.y() * v.z(), v.x(), v.y(),
        v.z(), 1.0;
    normal.selfadjointView<Eigen::Lower>().rankUpdate(row);
  }
  normal = normal.selfadjointView<Eigen::Lower>();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 10, 10>> eig(normal);
  const auto values = eig.eigenvalues();
  // the smallest eigenvalue is the fit's residual; the next must stand clear of it, or
  // several quadrics fit (the data lie on a circle or a plane: the board was not turned enough)
  if (!(values[1] > kMinCondition * values[9]))
    throw SolveError(fmt::format(
        "calibrate mag: the readings do not decide an ellipsoid (eigenvalue ratio {:.2g}): turn the board through "
        "all orientations, not about one axis only",
        values[1] / values[9]));
  const Vector10 q = eig.eigenvectors().col(0);
  Quadric out;
  out.A << q[0], q[3], q[4], q[3], q[1], q[5], q[4], q[5], q[2];
  out.b << q[6], q[7], q[8];
  out.c = q[9];
  return out;
}

struct Shape {
  Vec3 centre;
  Mat3 M;  // (x - centre)^T M (x - centre) = 1
};

Shape shape_of(Quadric q) {
  if (q.A.trace() < 0) {
    q.A = -q.A;
    q.b = -q.b;
    q.c = -q.c;
  }
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(q.A);
  if (!(eig.eigenvalues().minCoeff() > 0))
    throw SolveError("calibrate mag: the readings fit no ellipsoid (the quadric is not closed): is the field disturbed?");
  Shape s;
  s.centre = -0.5 * q.A.ldlt().solve(q.b);
  const double k = s.centre.dot(q.A * s.centre) - q.c;
  if (!(k > 0)) throw SolveError("calibrate mag: the fitted ellipsoid is empty");
  s.M = q.A / k;
  return s;
}

Mat3 sqrt_spd(const Mat3& M) {
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(M);
  return eig.eigenvectors() * eig.eigenvalues().cwiseSqrt().asDiagonal() * eig.eigenvectors().transpose();
}

}  // namespace

MinMaxOffsets seed_min_max_offsets(const std::vector<Vec3>& counts) {
  if (counts.empty()) throw SolveError("calibrate mag: no samples");
  Vec3 lo = counts.front(), hi = counts.front();
  for (const auto& c : counts) {
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  return {(hi - lo) / 2 + lo, (hi - lo) / 2};
}

EllipsoidFit fit_ellipsoid(const std::vector<Vec3>& counts, double field_magnitude) {
  if (counts.size() < 20) throw SolveError(fmt::format("calibrate mag: {} samples are too few for an ellipsoid (at least 20)", counts.size()));
  // centre and scale the coordinates so the ten columns are comparable
  const MinMaxOffsets range = seed_min_max_offsets(counts);
  const double scale = std::max(range.half_range_counts.maxCoeff(), 1e-9);
  std::vector<Vec3> x;
  x.reserve(counts.size());
  for (const auto& c : counts) x.push_back((c - range.offset_counts) / scale);
  auto solve = [&](std::size_t skip_begin, std::size_t skip_end) {
    Shape s = shape_of(fit_quadric(x, skip_begin, skip_end));
    s.centre = range.offset_counts + scale * s.centre;
    s.M /= scale * scale;
    return s;
  };
  const Shape full = solve(0, 0);
  EllipsoidFit out;
  out.offset_counts = full.centre;
  // jackknife over ten contiguous blocks (neighbouring samples are correlated)
  constexpr int kBlocks = 10;
  std::vector<Vec3> centres;
  for (int b = 0; b < kBlocks; ++b)
    centres.push_back(solve(counts.size() * b / kBlocks, counts.size() * (b + 1) / kBlocks).centre);
  Vec3 mean = Vec3::Zero();
  for (const auto& c : centres) mean += c;
  mean /= kBlocks;
  Vec3 var = Vec3::Zero();
  for (const auto& c : centres) var += (c - mean).cwiseAbs2();
  out.offset_sigma_counts = (var * (kBlocks - 1.0) / kBlocks).cwiseSqrt();
  const Mat3 root = sqrt_spd(full.M);  // maps the ellipsoid onto the unit sphere
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(full.M);
  out.axis_ratio = std::sqrt(eig.eigenvalues().maxCoeff() / eig.eigenvalues().minCoeff());
  out.field_magnitude = field_magnitude > 0 ? field_magnitude : std::cbrt(1.0 / std::sqrt(full.M.determinant()));
  out.soft_iron = out.field_magnitude * root;
  double sum = 0;
  for (const auto& c : counts) {
    const double r = (out.soft_iron * (c - out.offset_counts)).norm() / out.field_magnitude - 1.0;
    sum += r * r;
  }
  out.residual_rel = std::sqrt(sum / static_cast<double>(counts.size()));
  return out;
}

}  // namespace navbench::estimator

#include "estimator/zupt/stance_detector.h"

#include <algorithm>

#include "common/frames.h"

namespace navbench::estimator {

std::vector<bool> detect_stance(const std::vector<Vec3>& f, const std::vector<Vec3>& w, const StanceDetectorOptions& o, double gravity_mps2) {
  const std::size_t n = f.size();
  const int half = o.window_samples / 2;
  const double inv_var_a = 1.0 / (o.accel_sigma_mps2 * o.accel_sigma_mps2);
  const double gyro_sigma = o.gyro_sigma_dps * kRadPerDeg, inv_var_g = 1.0 / (gyro_sigma * gyro_sigma);
  std::vector<bool> stance(n, false);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t lo = k >= static_cast<std::size_t>(half) ? k - half : 0, hi = std::min(n - 1, k + half);
    Vec3 mean = Vec3::Zero();
    for (std::size_t i = lo; i <= hi; ++i) mean += f[i];
    const Vec3 up = mean.normalized();
    double t = 0;
    for (std::size_t i = lo; i <= hi; ++i) t += inv_var_a * (f[i] - gravity_mps2 * up).squaredNorm() + inv_var_g * w[i].squaredNorm();
    stance[k] = t / static_cast<double>(hi - lo + 1) < o.threshold;
  }
  return stance;
}

}  // namespace navbench::estimator

#include "estimator/ins/motion_detectors.h"

#include <algorithm>
#include <cmath>

#include "common/frames.h"
#include "estimator/attitude/butterworth_lowpass.h"

namespace navbench::estimator::ins {

RestWindows rest_windows(const std::vector<Vec3>& f_b, const std::vector<Vec3>& omega_b, double dt_s, double rest_norm_mps2,
                         double rest_spread_mps2, const StillDetectorOptions& options) {
  const std::size_t n = f_b.size();
  const auto half = static_cast<std::size_t>(std::max(1.0, std::round(0.5 * options.window_s / dt_s)));
  // running sums over the window [k - half, k + half]: prefix sums keep it O(n)
  std::vector<double> sn(n + 1, 0.0), sq(n + 1, 0.0);
  std::vector<Vec3> sf(n + 1, Vec3::Zero()), sw(n + 1, Vec3::Zero());
  for (std::size_t k = 0; k < n; ++k) {
    sn[k + 1] = sn[k] + f_b[k].norm();
    sq[k + 1] = sq[k] + f_b[k].squaredNorm();
    sf[k + 1] = sf[k] + f_b[k];
    sw[k + 1] = sw[k] + omega_b[k];
  }
  const double spread_limit =
      options.spread_over_rest > 0 ? std::min(options.accel_spread_mps2, options.spread_over_rest * rest_spread_mps2) : options.accel_spread_mps2;
  RestWindows windows{std::vector<bool>(n, false), std::vector<double>(n, 0.0)};
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t lo = k > half ? k - half : 0, hi = std::min(n, k + half + 1);
    const double count = static_cast<double>(hi - lo);
    // the spread of the force vector, not of its norm: a car pulling away smoothly turns f
    // forwards (6 deg at 1 m/s^2) while |f| changes by 0.05 m/s^2
    const Vec3 mean_f = (sf[hi] - sf[lo]) / count;
    const double spread = std::sqrt(std::max(0.0, (sq[hi] - sq[lo]) / count - mean_f.squaredNorm()));
    const double mean_norm = (sn[hi] - sn[lo]) / count;
    windows.force_at_rest[k] = spread < spread_limit && std::abs(mean_norm - rest_norm_mps2) < options.norm_tolerance_mps2;
    windows.mean_rate_rads[k] = ((sw[hi] - sw[lo]) / count).norm();
  }
  return windows;
}

std::vector<bool> RestWindows::still_below(double rate_dps) const {
  const double rate_limit = rate_dps * kRadPerDeg;
  std::vector<bool> still(force_at_rest.size(), false);
  for (std::size_t k = 0; k < still.size(); ++k) still[k] = force_at_rest[k] && mean_rate_rads[k] < rate_limit;
  return still;
}

std::vector<bool> held_at_least(const std::vector<bool>& still, std::size_t min_samples) {
  std::vector<bool> held(still.size(), false);
  std::size_t run = 0;
  for (std::size_t k = 0; k < still.size(); ++k) {
    run = still[k] ? run + 1 : 0;
    held[k] = run >= std::max<std::size_t>(min_samples, 1);
  }
  return held;
}

std::vector<bool> detect_still(const std::vector<Vec3>& f_b, const std::vector<Vec3>& omega_b, double dt_s, double rest_norm_mps2,
                               double rest_spread_mps2, const StillDetectorOptions& options) {
  return rest_windows(f_b, omega_b, dt_s, rest_norm_mps2, rest_spread_mps2, options).still_below(options.rate_dps);
}

std::vector<Step> detect_steps(const std::vector<Vec3>& f_b, double dt_s, double rest_norm_mps2, const StepDetectorOptions& options) {
  std::vector<Step> steps;
  ButterworthLowpass<1> lowpass(options.lowpass_tau_s, dt_s);
  bool armed = false;
  double last_step_s = -1e9;
  for (std::size_t k = 0; k < f_b.size(); ++k) {
    Eigen::Matrix<double, 1, 1> x;
    x[0] = f_b[k].norm() - rest_norm_mps2;
    const double y = lowpass.step(x)[0];
    const double t = static_cast<double>(k) * dt_s;
    if (y < options.lower_mps2) armed = true;
    if (!armed || y < options.upper_mps2 || t - last_step_s < options.min_step_s) continue;
    const double interval = t - last_step_s;
    steps.push_back({k, interval <= options.max_step_s ? 1.0 / interval : 0.0});
    last_step_s = t;
    armed = false;
  }
  return steps;
}

}  // namespace navbench::estimator::ins

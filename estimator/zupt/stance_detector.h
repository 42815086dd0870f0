#pragma once
// Stance of a foot-mounted IMU: the SHOE test (Skog, Handel, Nilsson, Rantakokko, "Zero-
// velocity detection: an algorithm evaluation", IEEE TBME 57(11), 2010): over a window, the
// specific force's deviation from gravity's direction and the angular rate, each weighted by
// its sensor's noise, averaged; below a threshold the foot stands still.
#include <deque>

#include "common/frames.h"

namespace navbench::estimator {

struct StanceDetectorOptions {
  int window_samples = 11;        // samples in the test window, centred on the tested one (1)
  double accel_sigma_mps2 = 0.4;  // specific-force spread at stance (m/s^2)
  double gyro_sigma_dps = 8.0;    // angular-rate spread at stance (deg/s)
  double threshold = 3.0;         // test statistic below which the foot stands (1)

  template <class V> void visit(V& v) {
    v("window_samples", window_samples, "samples in the test window (1)", 1, 1001);
    v("accel_sigma_mps2", accel_sigma_mps2, "specific-force spread at stance (m/s^2)", 1e-6, 100.0);
    v("gyro_sigma_dps", gyro_sigma_dps, "angular-rate spread at stance (deg/s)", 1e-6, 1000.0);
    v("threshold", threshold, "test statistic below which the foot stands (1)", 0.0, 1e9);
  }
};

// Stance per sample over a whole recording (the window looks half a window ahead).
std::vector<bool> detect_stance(const std::vector<Vec3>& f_b_mps2, const std::vector<Vec3>& omega_b_rads, const StanceDetectorOptions& options,
                                double gravity_mps2);

}  // namespace navbench::estimator

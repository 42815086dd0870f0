#pragma once
// "quasi-static": the field is constant in the world over a short window when nothing
// disturbs it (after Afzal, Renaudin and Lachapelle, "Magnetic field based heading estimation
// for pedestrian navigation environments", IPIN 2011, whose quasi-static field periods are the
// ones a filter may trust). Each sample's field is turned into the gyro's strapdown frame;
// over the window their spread (RMS distance from the window's mean) is compared with a gate
// that grows with the rotation the window holds, as the gyro's scale error turns the rotated
// vectors apart. It sees changes, not states: a source that stays and a slow approach pass it.
#include <deque>

#include "estimator/disturbance/disturbance_test.h"

namespace navbench::estimator {

struct QuasiStaticOptions {
  double window_s = 0.5;          // length of the window (s)
  double tolerance_uT = 0.6;      // RMS spread that scores 1 without rotation (uT)
  double gyro_scale_sigma = 0.03; // the gyro's relative scale uncertainty: the gate grows by this times the rotation times |B| (1)
  template <class V> void visit(V& v) {
    v("window_s", window_s, "length of the window (s)", 0.02, 60.0);
    v("tolerance_uT", tolerance_uT, "RMS spread of the rotated field that scores 1 without rotation (uT)", 0.001, 100.0);
    v("gyro_scale_sigma", gyro_scale_sigma, "the gyro's relative scale uncertainty that widens the gate with rotation (1)", 0.0, 1.0);
  }
};

class QuasiStaticTest final : public DisturbanceTest {
 public:
  explicit QuasiStaticTest(const QuasiStaticOptions& options) : options_(options) {}
  double update(const MagSample& sample) override;

 private:
  struct Entry {
    Vec3 field_s_uT;  // the field in the strapdown frame (uT)
    Quat q_sb;        // the board's attitude in the strapdown frame
    double dt_s;
  };
  QuasiStaticOptions options_;
  Quat q_strapdown_ = Quat::Identity();
  std::deque<Entry> window_;
  double window_length_s_ = 0.0;
};

}  // namespace navbench::estimator

#pragma once
// "gyro-consistency": the seed's proposal (sec 4.5.6, 7.3; BOARD.md sec 8) that a change of the
// magnetometer's direction the gyro does not confirm is a disturbance, in three dimensions and
// with a gate that knows the gyro. A reference direction of the field is carried in board axes
// by the gyro's rotation alone and pulled slowly towards the measured direction while the two
// agree, so the gyro's bias and the place's slow changes are followed; the angle between the
// measured and the carried direction is the evidence. The gyro's scale error turns the carried
// direction by its share of every rotation since the last pull, so the gate widens by the
// scale uncertainty times the recent rotation (an exponentially weighted sum, time constant
// follow_s). Disagreeing longer than reanchor_after_s, the measured direction becomes the
// reference (a new place, not a passing source).
#include "estimator/disturbance/disturbance_test.h"

namespace navbench::estimator {

struct GyroConsistencyOptions {
  double gate_deg = 2.0;          // disagreement that scores 1 without rotation (deg)
  double gyro_scale_sigma = 0.03; // the gyro's relative scale uncertainty: the gate widens by this times the recent rotation (1)
  double follow_s = 2.0;          // time constant with which the reference follows an agreeing measurement (s)
  // flagged this long, the measured direction becomes the reference (s): a new place. At 10 s
  // a magnet clipped to the board was taken for one within seconds (docs/disturbance.md)
  double reanchor_after_s = 30.0;
  template <class V> void visit(V& v) {
    v("gate_deg", gate_deg, "disagreement of measured and gyro-carried field direction that scores 1 without rotation (deg)", 0.01, 90.0);
    v("gyro_scale_sigma", gyro_scale_sigma, "the gyro's relative scale uncertainty that widens the gate with rotation (1)", 0.0, 1.0);
    v("follow_s", follow_s, "time constant of the reference following agreeing measurements (s)", 0.01, 1e4);
    v("reanchor_after_s", reanchor_after_s, "flagged this long: the measured direction becomes the reference (s)", 0.01, 1e6);
  }
};

class GyroConsistencyTest final : public DisturbanceTest {
 public:
  explicit GyroConsistencyTest(const GyroConsistencyOptions& options) : options_(options) {}
  double update(const MagSample& sample) override;

 private:
  GyroConsistencyOptions options_;
  Vec3 reference_b_ = Vec3::Zero();  // unit direction of the field, carried by the gyro (board axes)
  double recent_rotation_rad_ = 0.0;
  double flagged_s_ = 0.0;
};

}  // namespace navbench::estimator

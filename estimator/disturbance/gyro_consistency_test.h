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
// The reference was measured with the hard-iron estimate of its time. When the estimate moves
// by dh, the measured field moves by -dh at once, and the reference is moved by the same error
// carried through the board's turn since (-C dh): without it the estimate's first jumps on an
// uncalibrated board (5 uT an axis on modern-mems, in the first seconds of a walk) read as a
// disturbance (the figure-eight control walk: 1.1 false alarms a minute, 0 with it).
// The gate is stated in compass heading: a turn of the field about the vertical by
// gate_heading_deg turns its direction by that times cos(dip), which is the 3-D gate. The
// answer key labels heading effects, and the same source turns the compass further where the
// field is steeper, so a fixed 3-D gate let through at Helsinki (dip 74 deg) what it caught at
// Zurich (63 deg). The dip is the magnetic model's at the place when the recording says where
// it was made, else the start's (the first second's gravity against its field).
#include "estimator/disturbance/disturbance_test.h"

namespace navbench::estimator {

struct GyroConsistencyOptions {
  // a heading turn of the field that scores 1 without rotation (deg of heading; 4.5 is the 2 deg
  // of 3-D angle this test gated by until 2026-12-25, at Zurich's dip)
  double gate_heading_deg = 4.5;
  double gyro_scale_sigma = 0.03; // the gyro's relative scale uncertainty: the gate widens by this times the recent rotation (1)
  double follow_s = 2.0;          // time constant with which the reference follows an agreeing measurement (s)
  // flagged this long, the measured direction becomes the reference (s): a new place. At 10 s
  // a magnet clipped to the board was taken for one within seconds (docs/disturbance.md)
  double reanchor_after_s = 30.0;
  double dip_from_start_s = 1.0;  // without the place's dip: the length of the start it is measured over (s)
  // the disagreement (measured less carried direction) is low-passed with this time constant in
  // the gyro's frame (s; 0: not at all). Each sample's noise alone, 0.3 uT an axis on
  // modern-mems, reaches a gate that shrinks with cos(dip): at Helsinki 1.3 deg at rest
  double smooth_s = 0.05;
  template <class V> void visit(V& v) {
    v("gate_heading_deg", gate_heading_deg, "heading turn of the field whose disagreement with the gyro-carried direction scores 1 without rotation (deg)", 0.01, 90.0);
    v("gyro_scale_sigma", gyro_scale_sigma, "the gyro's relative scale uncertainty that widens the gate with rotation (1)", 0.0, 1.0);
    v("follow_s", follow_s, "time constant of the reference following agreeing measurements (s)", 0.01, 1e4);
    v("reanchor_after_s", reanchor_after_s, "flagged this long: the measured direction becomes the reference (s)", 0.01, 1e6);
    v("smooth_s", smooth_s, "time constant of the disagreement's low-pass (s); 0: none", 0.0, 10.0);
    v("dip_from_start_s", dip_from_start_s, "without the place's dip, the start it is measured over (s)", 0.01, 600.0);
  }
};

class GyroConsistencyTest final : public DisturbanceTest {
 public:
  GyroConsistencyTest(const GyroConsistencyOptions& options, const PlaceField& place);
  double update(const MagSample& sample) override;

 private:
  double cos_dip(const MagSample& sample);  // of the place's field, or the start's as far as it is known

  GyroConsistencyOptions options_;
  std::optional<double> place_cos_dip_;  // the magnetic model's at the place, when the recording says where
  StartField start_;                     // else the start's
  Vec3 reference_b_ = Vec3::Zero();  // unit direction of the field, carried by the gyro (board axes)
  Vec3 disagreement_ = Vec3::Zero();  // measured less carried direction, low-passed (board axes)
  double recent_rotation_rad_ = 0.0;
  // the turn the reference has been carried through since it was measured, blended towards
  // no turn as it follows: what an error of the measurement then has become in it
  Mat3 carried_ = Mat3::Identity();
  Vec3 last_hard_iron_b_uT_ = Vec3::Zero();  // the hard-iron estimate the reference last saw (uT)
  double flagged_s_ = 0.0;
};

}  // namespace navbench::estimator

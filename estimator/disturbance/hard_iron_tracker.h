#pragma once
// A gyro-aided estimate of the magnetometer's hard iron (its constant offset in board axes),
// learned while walking: a world-fixed field B seen at two moments j and k of a board that
// turned by Delta (from the gyro) between them satisfies b_k - h = Delta (b_j - h), which is
// linear in h: (I - Delta) h = b_k - Delta b_j. Pairs half a second apart are accumulated in a
// least-squares system that forgets with a time constant, and only while the field is trusted
// (no disturbance flagged). An axis the turns do not excite (the vertical, for a walk that only
// turns about it) keeps its prior of zero, and that component moves neither the heading nor
// the turning's consistency. Without it an uncalibrated board's offset (5 uT an axis on
// modern-mems, a phone-like board) makes the field's norm and dip swing as the board turns,
// which every test would read as a disturbance. The idea is the gyro-aided calibration of
// magnetometers (for example Troni and Whitcomb, "Adaptive estimation of measurement bias in
// three-dimensional field sensors with angular rate sensors", ICRA 2013), written anew here.
#include <deque>

#include "common/frames.h"

namespace navbench::estimator {

struct HardIronOptions {
  bool enabled = true;             // estimate and remove the hard iron
  double pair_s = 0.5;             // the two samples of a pair are this far apart (s)
  double memory_s = 120.0;         // time constant with which old pairs are forgotten (s)
  double min_rotation_deg = 5.0;   // a pair turned less than this adds nothing (noise over signal) (deg)
  // prior 1-sigma of each axis about zero (uT), against the pairs' noise of about 0.5 uT;
  // 0: the board's datasheet zero (zero_sigma_counts), 10 uT where it states none. A prior
  // looser than the board's lets the first few pairs of a run, whose gyro errors follow the
  // motion, throw the estimate several uT off (run_rectangle, thesis2006: 7 uT on one axis)
  double prior_sigma_uT = 0.0;
  double gyro_scale_sigma = 0.03;  // the gyro's relative scale uncertainty: a pair's error grows by this times the turning between its samples times |B| (1)
  template <class V> void visit(V& v) {
    v("enabled", enabled, "estimate the magnetometer's hard iron from the gyro and remove it");
    v("pair_s", pair_s, "time between the two samples of a pair (s)", 0.02, 60.0);
    v("memory_s", memory_s, "time constant with which old pairs are forgotten (s)", 1.0, 1e6);
    v("min_rotation_deg", min_rotation_deg, "a pair turned less than this adds nothing (deg)", 0.0, 180.0);
    v("prior_sigma_uT", prior_sigma_uT, "prior 1-sigma of each axis about zero (uT); 0: the datasheet's zero sigma, 10 uT where it states none", 0.0, 1e4);
    v("gyro_scale_sigma", gyro_scale_sigma, "the gyro's relative scale uncertainty that weighs a pair down by the turning between its samples (1)", 0.0, 1.0);
  }
};

class HardIronTracker {
 public:
  // datasheet_sigma_uT: the board's stated zero 1-sigma in uT (0: not stated), the prior
  // unless the options set one
  explicit HardIronTracker(const HardIronOptions& options, double datasheet_sigma_uT = 0.0);
  // One sample: rate (rad/s, gyro zero removed), measured field (uT), step (s); `trusted`:
  // nothing says the field is disturbed, so the pair may teach. Returns the estimate (uT).
  const Vec3& update(const Vec3& omega_b_rads, const Vec3& b_b_uT, double dt_s, bool trusted);
  const Vec3& hard_iron_b_uT() const { return h_b_uT_; }

 private:
  struct Entry {
    Quat q_sb;  // board to the gyro's strapdown frame
    Vec3 b_b_uT;
    double t_s;
    double path_rad;  // the rotation's path length since the start, |omega| integrated (rad)
  };
  HardIronOptions options_;
  double prior_sigma_uT_;
  Quat q_sb_ = Quat::Identity();
  double t_s_ = 0.0, path_rad_ = 0.0;
  std::deque<Entry> history_;
  Mat3 normal_ = Mat3::Zero();  // sum of A^T A, forgotten
  Vec3 rhs_ = Vec3::Zero();     // sum of A^T y, forgotten
  Vec3 h_b_uT_ = Vec3::Zero();
};

}  // namespace navbench::estimator

#pragma once
// What the user of the board knows besides the recording (the seed's start, end and
// reference points, and the start velocity): a scenario states them, the sensor model writes
// them (reference_points.csv with the user's error, recording.json) and estimators read them.
#include <vector>

#include "common/frames.h"

namespace navbench {

struct ReferencePointSpec {
  double t_s = 0.0;       // time the board is at a known point (s)
  double sigma_m = 0.02;  // how well the user knows the point, per coordinate (m)
  template <class V> void visit(V& v) {
    v("t_s", t_s, "time of the reference point (s)", 0.0, 1e7);
    v("sigma_m", sigma_m, "position uncertainty per coordinate, 1 sigma (m)", 0.0, 100.0);
  }
};

struct UserFacts {
  std::vector<ReferencePointSpec> reference_points;  // times at which the user knows the position
  Vec3 v0_mps = Vec3::Zero();                        // start velocity the user states, ENU (m/s)
  template <class V> void visit(V& v) {
    v("reference_points", reference_points, "times at which the user knows the board position");
    v("v0_mps", v0_mps, "start velocity the user states, ENU (m/s)");
  }
};

}  // namespace navbench

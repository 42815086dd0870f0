#pragma once
// An estimator's output: positions (and attitude where the estimator has one) over time.
#include <optional>
#include <string>
#include <vector>

#include "common/frames.h"
#include "common/time.h"

namespace navbench {

struct TrackSample {
  TimeNs t_ns = 0;
  Vec3 p_n = Vec3::Zero();    // ENU (m)
  std::optional<Quat> q_nb;   // board-to-ENU, when estimated
};

struct Track {
  std::vector<TrackSample> samples;  // strictly increasing t_ns
};

}  // namespace navbench

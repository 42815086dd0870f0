#pragma once
// An estimator's output: positions (and attitude where the estimator has one) over time.
#include <optional>
#include <string>
#include <vector>

#include "common/boxed.h"
#include "common/frames.h"
#include "common/time.h"

namespace navbench {

struct TrackSample {
  TimeNs t_ns = 0;
  Vec3 p_n = Vec3::Zero();    // ENU (m)
  Boxed<Quat> q_nb;           // board-to-ENU, when estimated
  // the estimator's own uncertainty, when it reports one: the position's covariance (m^2)
  // and the attitude error's, as a rotation vector in ENU, q_true = Exp(dtheta) q_nb (rad^2)
  Boxed<Mat3> P_p_m2 = std::nullopt;
  Boxed<Mat3> P_th_rad2 = std::nullopt;
};

struct Track {
  std::vector<TrackSample> samples;  // strictly increasing t_ns
};

}  // namespace navbench

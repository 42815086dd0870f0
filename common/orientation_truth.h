#pragma once
// The answer key of an imported recording (bench/realdata): the optical system's
// orientation (and position where it has one), missing where markers were hidden, and the
// data set's own marking of which samples count (BROAD's `movement`). For a foot-mounted
// closed loop there is no optical truth, only the fact that the walk ends where it began.
#include <filesystem>
#include <optional>
#include <vector>

#include "common/frames.h"
#include "common/time.h"

namespace navbench {

struct OrientationTruthSample {
  TimeNs t_ns = 0;
  std::optional<Quat> q_nb;   // sensor-to-ENU; missing where the optical system lost the markers
  std::optional<Vec3> p_n_m;  // optical position (m), frame of the motion-capture system
  bool scored = true;         // the data set counts this sample (BROAD: movement phase)
};

struct OrientationTruth {
  std::vector<OrientationTruthSample> samples;
};

// answer/orientation.csv: t_s, qw, qx, qy, qz, p_x_m, p_y_m, p_z_m, scored, valid_q, valid_p
void write_orientation_truth(const std::filesystem::path& path, const OrientationTruth& truth);
OrientationTruth read_orientation_truth(const std::filesystem::path& path);

}  // namespace navbench

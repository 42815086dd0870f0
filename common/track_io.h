#pragma once
// Estimated tracks: estimate.csv (t_s, p_e_m, p_n_m, p_u_m [, qw, qx, qy, qz] [, the
// position covariance var_e_m2 cov_en_m2 cov_eu_m2 var_n_m2 cov_nu_m2 var_u_m2] [, the
// attitude error's var_th_e_rad2 ... var_th_u_rad2]) and TUM ("t x y z qx qy qz qw", no
// covariance). Both are read back for scoring, also from external programs.
#include <filesystem>

#include "common/track.h"

namespace navbench {

void write_track_csv(const std::filesystem::path& path, const Track& track);
void write_track_tum(const std::filesystem::path& path, const Track& track);

// Reads a track from .csv (header as written above) or from .tum (any other extension).
// Malformed content throws InputError naming the file, line and field.
Track read_track(const std::filesystem::path& path);

}  // namespace navbench

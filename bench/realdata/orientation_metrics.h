#pragma once
// BROAD's orientation error (Laidig et al. 2021; ../shared/data/README.md): per sample
// q_err = q_est * conj(q_true) in the earth frame, w first; total 2 acos|w|, heading
// 2 atan|z / w|, inclination 2 acos sqrt(w^2 + z^2); RMSE over the samples the data set
// scores (its movement phases), skipping samples without optical truth.
#include <vector>

#include "common/orientation_truth.h"
#include "common/track.h"

namespace navbench::realdata {

struct OrientationError {
  double total_deg = 0, heading_deg = 0, inclination_deg = 0;
};

OrientationError orientation_error(const Quat& q_est, const Quat& q_true);

struct BroadScores {
  double total_rmse_deg = 0, heading_rmse_deg = 0, inclination_rmse_deg = 0;
  long scored_samples = 0;   // samples with truth, inside the scored phases, with an estimate
  double coverage = 0;       // of the scored samples with truth, the fraction the track had (1)
};

// Estimate samples are matched to truth samples by time (within 1 ms). Throws SolveError
// when the track covers under 90 % of the scored samples.
BroadScores broad_scores(const Track& estimate, const OrientationTruth& truth);

// Per truth sample: error (deg) where both exist, NaN elsewhere (for plots).
std::vector<OrientationError> error_series(const Track& estimate, const OrientationTruth& truth);

}  // namespace navbench::realdata

#pragma once
// The aided INS's typed estimate (estimate.h) from its forward pass and its smoother: the
// causal track (the filter's state at every sample), the smoothed one (every sample's nominal
// state corrected by the smoothed error, interpolated between epochs), and the calibration
// the filter ended with (biases and scales as counts and sensitivities, with 1-sigma).
#include <vector>

#include "common/board_datasheet.h"
#include "common/sample_clock.h"
#include "estimator/estimate.h"
#include "estimator/ins/rts_smoother.h"

namespace navbench::estimator::ins {

struct TraceSample {
  Vec3 p_n = Vec3::Zero();
  Quat q_nb = Quat::Identity();
  Mat3 P_p = Mat3::Zero();   // position covariance (m^2)
  Mat3 P_th = Mat3::Zero();  // attitude covariance, n frame (rad^2)
};
using CausalTrace = std::vector<TraceSample>;

// smoothed empty: the causal track alone (the dead-reckoning baseline, which has nothing to smooth).
Estimate eskf_estimate(const CausalTrace& trace, const std::vector<Epoch>& epochs, const std::vector<SmoothedEpoch>& smoothed,
                       const SampleClock& clock, const BoardDatasheet& sheet);
// The calibration the filter ended with (its last epoch), into the estimate.
Estimate with_calibration(Estimate estimate, const std::vector<Epoch>& epochs, const BoardDatasheet& sheet);

}  // namespace navbench::estimator::ins

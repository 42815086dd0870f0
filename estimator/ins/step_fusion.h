#pragma once
// The walker's step model, the seed's online calibration applied to walking: at each step the
// horizontal speed is the step length times the cadence, h(x) = |v_h| - L f_step = 0, with the
// step length L a state of the filter, learned while GNSS fixes or reference points hold the
// position and then carried through outages. The speed does not say which way: the
// direction comes from the attitude through the sideways constraint (nonholonomic_fusion.h),
// so a walk backwards (the seed's return leg) is modelled as well as forwards.
#include "estimator/ins/measurement.h"

namespace navbench::estimator::ins {

// cadence_hz: steps per second at this step (1/s); sigma: 1-sigma of the speed (m/s).
Measurement step_speed_measurement(const NominalState& x, double cadence_hz, double sigma_mps);

}  // namespace navbench::estimator::ins

#pragma once
// The walker's step model, the seed's online calibration applied to walking: at each step the
// horizontal speed is the step length times the cadence, h(x) = |v_h| - L f_step = 0, with the
// step length L a state of the filter, learned while GNSS fixes or reference points hold the
// position and then carried through outages. The speed does not say which way: the
// direction comes from the attitude through the sideways constraint (nonholonomic_fusion.h),
// so a walk backwards (the seed's return leg) is modelled as well as forwards.
#include <cstddef>

#include "estimator/ins/measurement.h"
#include "estimator/ins/stride_fusion.h"

namespace navbench::estimator::ins {

// cadence_hz: steps per second at this step (1/s); sigma: 1-sigma of the speed (m/s).
Measurement step_speed_measurement(const NominalState& x, double cadence_hz, double sigma_mps);
// The same over the last step: the walker's speed surges and slows within each step (the
// simulated walk's truth: 1.49 m/s where a step is detected, 1.44 m/s 50 ms later, 1.30 m/s on
// the mean), so the speed at one instant is the gait's phase as much as the step length: at
// the epoch after the step the filter learns 0.70 m for the 0.646 m walked. The mean over the
// step's own n samples (one period of the surge) is not; h = |mean_k v_k,h| - L f, the
// velocity error taken as the same over the step (as stride_fusion.h does).
// `motion` holds the recent velocities (stride_fusion.h); n: the step's samples.
Measurement step_mean_speed_measurement(const RecentMotion& motion, std::size_t n, double step_length_m, double cadence_hz,
                                        double sigma_mps);

}  // namespace navbench::estimator::ins

#pragma once
// The aided INS's typed estimate (estimate.h) from its forward pass and its smoother: the
// causal track (the filter's state at every epoch, 10 Hz, with its covariance), the smoothed
// one (each epoch's state corrected by the smoothed error), and the calibration the filter
// ended with (biases and scales as counts and sensitivities, with 1-sigma). Tracks at the
// epoch rate rather than the sample rate keep an hour of a 100 Hz board in tens of MB.
#include <vector>

#include "common/board_datasheet.h"
#include "common/sample_clock.h"
#include "estimator/estimate.h"
#include "estimator/ins/rts_smoother.h"

namespace navbench::estimator::ins {

// The filter's attitude is the accelerometer triad's (gravity is its only tilt reference); the
// board's axes sit off the triad's by the triad's misalignment, which nothing on a board that
// is not turned over observes. The tracks report the board's attitude, so its covariance adds
// that misalignment's (the datasheet's cross-axis sensitivity, isotropic): rad^2.
Mat3 frame_covariance_rad2(const BoardDatasheet& sheet);

// One epoch as a sample of the causal track, and as one of the smoothed track given its
// smoothed error; frame_rad2 is added to the attitude's covariance.
TrackSample causal_sample(const Epoch& e, const SampleClock& clock, const Mat3& frame_rad2);
TrackSample smoothed_sample(const Epoch& e, const SmoothedEpoch& smoothed, const SampleClock& clock, const Mat3& frame_rad2);

// The calibration the filter ended with (its last epoch), into the estimate.
Estimate with_calibration(Estimate estimate, const Epoch& last, const BoardDatasheet& sheet);

}  // namespace navbench::estimator::ins

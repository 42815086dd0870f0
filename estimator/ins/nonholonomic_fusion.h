#pragma once
// Non-holonomic constraints: a wheeled carrier (the trolley, the car) does not slide sideways
// or lift off, so its velocity in the carrier's axes has no y and no z component; a walker
// holding the board along the way it walks has no sideways velocity beyond the gait's sway.
// The board sits with its x axis along the carrier's (the scenarios mount it so; a mount
// misalignment would be one more state). h(x) = e_i^T R_nb^T v_n for i in the chosen axes.
#include "estimator/ins/measurement.h"

namespace navbench::estimator::ins {

// The board's y axis, with 1-sigma sideways_sigma_mps (m/s); with vertical, its z axis too,
// with 1-sigma vertical_sigma_mps (m/s, not read without vertical): along its z a wheeled
// board moves only as the body pitches and the suspension travels, while sideways the board,
// off the axle, swings through turns.
Measurement nonholonomic_measurement(const NominalState& x, bool vertical, double sideways_sigma_mps, double vertical_sigma_mps);

}  // namespace navbench::estimator::ins

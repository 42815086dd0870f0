#pragma once
// Non-holonomic constraints: a wheeled carrier (the trolley, the car) does not slide sideways
// or lift off, so its velocity in the carrier's axes has no y and no z component; a walker
// holding the board along the way it walks has no sideways velocity beyond the gait's sway.
// The board sits with its x axis along the carrier's (the scenarios mount it so; a mount
// misalignment would be one more state). h(x) = e_i^T R_nb^T v_n for i in the chosen axes.
#include "estimator/ins/measurement.h"

namespace navbench::estimator::ins {

// lateral: the board's y axis; vertical: its z axis too. sigma: 1-sigma of each (m/s).
Measurement nonholonomic_measurement(const NominalState& x, bool vertical, double sigma_mps);

}  // namespace navbench::estimator::ins

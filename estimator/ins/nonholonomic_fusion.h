#pragma once
// Non-holonomic constraints: a wheeled carrier (the trolley, the car) does not slide sideways
// or lift off, so its velocity in the carrier's axes has no y and no z component; a walker
// holding the board along the way it walks has no sideways velocity beyond the gait's sway.
// The board sits with its x axis along the carrier's within a pitch the filter estimates
// (NominalState::mount_pitch_rad): the carrier's axes are the board's turned about the board's
// y axis by it, v_c = R_y(m)^T R_nb^T v_n, and h(x) = e_i^T v_c for i in the chosen axes. A
// mount yaw would only turn the loose sideways row and is not modelled.
#include "estimator/ins/measurement.h"

namespace navbench::estimator::ins {

// The carrier's y axis, with 1-sigma sideways_sigma_mps (m/s); with vertical, its z axis too,
// with 1-sigma vertical_sigma_mps (m/s, not read without vertical): along its z a wheeled
// carrier moves only as the body pitches and the suspension travels, while sideways the
// board, off the axle, swings through turns. Without vertical the mount plays no part.
Measurement nonholonomic_measurement(const NominalState& x, bool vertical, double sideways_sigma_mps, double vertical_sigma_mps);

// The carrier's x axis in ENU: the board's x turned by the mount pitch.
Vec3 carrier_forward_n(const NominalState& x);

}  // namespace navbench::estimator::ins

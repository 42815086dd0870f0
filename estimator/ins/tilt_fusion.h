#pragma once
// Gravity as a tilt measurement while the board rests: the accelerometer then reads gravity's
// reaction in board axes, f_meas = (1 + ka) R_nb^T (0, 0, g) + ba. It sees roll, pitch and the
// horizontal accelerometer biases together (which it cannot separate: the ZUPT's velocity
// history and turns do); heading does not enter.
#include "estimator/ins/measurement.h"

namespace navbench::estimator::ins {

// f_meas_b: the mean measured specific force over the still window (m/s^2); gravity_mps2: g
// at the place; sigma: 1-sigma per axis (m/s^2).
Measurement tilt_measurement(const NominalState& x, const Vec3& f_meas_b, double gravity_mps2, double sigma_mps2);

}  // namespace navbench::estimator::ins

#pragma once
// While the board stands still: zero velocity (ZUPT, h(x) = v_n) and zero angular rate (ZARU:
// the gyro then reads its bias, h(x) = bg_b as the measured rate's prediction). Together they
// hold the velocity, and make the gyro bias observable at every stop (the seed's static
// calibration, Table 4.6, repeated whenever the board rests).
#include "estimator/ins/measurement.h"

namespace navbench::estimator::ins {

Measurement zero_velocity_measurement(const NominalState& x, double sigma_mps);
// A walker on level ground: no vertical speed, h(x) = v_up, sigma its 1-sigma (m/s).
Measurement level_walk_measurement(const NominalState& x, double sigma_mps);
// omega_meas_b: the mean measured rate over the still window (rad/s); sigma its 1-sigma (rad/s).
Measurement zero_rate_measurement(const NominalState& x, const Vec3& omega_meas_b, double sigma_rads);

}  // namespace navbench::estimator::ins

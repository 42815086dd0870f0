#pragma once
// While the board stands still: zero velocity (ZUPT, h(x) = v_n) and zero angular rate (ZARU:
// the gyro then reads its bias, h(x) = bg_b as the measured rate's prediction). Together they
// hold the velocity, and make the gyro bias observable at every stop (the seed's static
// calibration, Table 4.6, repeated whenever the board rests).
#include "estimator/ins/measurement.h"

namespace navbench::estimator::ins {

Measurement zero_velocity_measurement(const NominalState& x, double sigma_mps);
// A carrier on level ground (a walker, a trolley on a floor, a car on a flat road): no vertical
// speed, h(x) = v_up, sigma its 1-sigma (m/s).
Measurement level_motion_measurement(const NominalState& x, double sigma_mps);
// A vertical speed that grows with the horizontal one: an angle's 1-sigma (rad, or a slope)
// times the speed, and in quadrature a floor_sigma_mps (m/s) that does not (the suspension).
double speed_scaled_sigma_mps(const NominalState& x, double angle_sigma, double floor_sigma_mps);
// The acceleration along the horizontal track (m/s^2, positive speeding up) that the force
// f_meas_b (m/s^2, as measured) makes at the state, gravity g_n (m/s^2, ENU) taken out; zero
// below 0.1 m/s, where the track has no direction.
double along_track_acceleration_mps2(const NominalState& x, const Vec3& f_meas_b, const Vec3& g_n);
// omega_meas_b: the mean measured rate over the still window (rad/s); sigma its 1-sigma (rad/s).
Measurement zero_rate_measurement(const NominalState& x, const Vec3& omega_meas_b, double sigma_rads);

}  // namespace navbench::estimator::ins

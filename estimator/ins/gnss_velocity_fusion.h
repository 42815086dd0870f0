#pragma once
// The GNSS receiver's velocity over ground (RMC speed and course): a receiver measures it from
// the carrier's Doppler shift, to about 0.1 m/s, with none of the position's slow error. Walking
// or driving, it tells the filter which way the board moves at every fix; with the carrier's
// constraints (the board points where it goes) that is its heading, which holds through an
// outage where the magnetometer's own heading is weak (at high latitudes, near steel).
// h(x) = the horizontal part of v_n, H = [0 I2 0 ...] on the velocity.
#include <Eigen/Core>

#include "estimator/ins/measurement.h"

namespace navbench::estimator::ins {

// The ENU horizontal velocity of a speed over ground (m/s) and a course from north, clockwise (deg).
Eigen::Vector2d velocity_over_ground_en(double speed_mps, double course_deg);

// sigma_mps: 1-sigma of each horizontal component (m/s).
Measurement gnss_velocity_measurement(const NominalState& x, const Eigen::Vector2d& v_meas_en_mps, double sigma_mps);

}  // namespace navbench::estimator::ins

#pragma once
// The magnetometer as a vector: the Earth's field (the World Magnetic Model's at the place
// and date) seen in board axes plus the board's hard iron, h(x) = R_nb^T m_n + h_b. Unlike a
// heading, the vector lets the filter learn the hard iron while the board turns (a phone-like
// board's 5 uT would otherwise turn the heading by up to 15 deg), and its norm and dip are the
// disturbance test: a field whose innovation is too large for the covariance is not fused
// (mag_heading_fusion.h's test_field is the gate before it).
#include "estimator/ins/measurement.h"

namespace navbench::estimator::ins {

// b_meas_b: measured field, board axes (uT); model_field_n_uT: the model's field, ENU (uT);
// sigma: 1-sigma per axis (uT): soft iron and scale errors, not only noise.
Measurement mag_field_measurement(const NominalState& x, const Vec3& b_meas_b, const Vec3& model_field_n_uT, double sigma_uT);

}  // namespace navbench::estimator::ins

#pragma once
// Magnetometer heading: the measured field turned into ENU by the estimated attitude points,
// horizontally, where the World Magnetic Model's field points at the place and date (so the
// declination is in the model, not an error). h(x) = atan2(m_y, m_x) with m = R_nb b_meas,
// counter-clockwise from east; only the heading is taken from the magnetometer, the
// inclination stays the accelerometer's. The field is first tested against the model (its
// norm and its dip below the horizontal): a field that differs is disturbed and not fused.
#include "estimator/ins/measurement.h"

namespace navbench::estimator::ins {

// b_meas_b: measured field, board axes (uT); field_heading_rad: the model's horizontal field
// direction (rad, from east counter-clockwise); sigma (rad).
Measurement mag_heading_measurement(const NominalState& x, const Vec3& b_meas_b, double field_heading_rad, double sigma_rad);

struct FieldTest {
  double norm_ratio = 1.0;    // |b| over the model's |B| (1)
  double dip_error_deg = 0.0; // measured dip minus the model's (deg)
};
// The field against the model, in ENU through the estimated attitude.
FieldTest test_field(const NominalState& x, const Vec3& b_meas_b, const Vec3& model_field_n_uT);

}  // namespace navbench::estimator::ins

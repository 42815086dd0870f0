#pragma once
// A wheeled carrier standing on level ground: its x axis is horizontal. At the static start
// this ties the mount pitch (nonholonomic_fusion.h) to the board's tilt, which gravity then
// measures: the no-vertical-speed constraint while rolling holds the tilt the start had,
// instead of pulling it to the board's own axes (the triad's misalignment, 1 % on the seed's
// board, is 0.1 m/s^2 of gravity along the track: docs/ins.md, "The board's mount").
// h(x) = e_z^T (R_nb R_y(m) e_x), the sine of the carrier's pitch; measured as zero.
#include "estimator/ins/measurement.h"

namespace navbench::estimator::ins {

// grade_sigma: 1-sigma of the ground's slope where the carrier stands (1).
Measurement carrier_level_measurement(const NominalState& x, double grade_sigma);

// The mount pitch that makes the carrier's x axis horizontal at attitude q_nb (rad).
double level_mount_pitch_rad(const Quat& q_nb);

}  // namespace navbench::estimator::ins

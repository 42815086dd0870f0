#pragma once
// Position measurements: a GNSS fix (NMEA converted into ENU through GeographicLib
// LocalCartesian by the recording driver) or a reference point (a known position at a known
// time, the seed's start, end and intermediate points). Both measure p_n directly, so they
// share this one model, h(x) = p_n (+ the receiver's correlated error for a fix), H = [I 0 ...];
// they differ in their noise and in the gate (fixes are tested, reference points are the
// user's ground truth and always taken).
#include "estimator/ins/measurement.h"

namespace navbench::estimator::ins {

// sigma_h_m, sigma_v_m: 1-sigma of the horizontal and vertical coordinates' white error (m);
// receiver: the measurement holds the receiver's correlated error (a GNSS fix).
Measurement position_measurement(const NominalState& x, const Vec3& p_meas_n, double sigma_h_m, double sigma_v_m, bool receiver);

}  // namespace navbench::estimator::ins

#pragma once
// Magnetic disturbances in the scenario: static dipoles, extended structures (lines of
// dipoles), moving sources and magnets carried on the board, each a closed-form dipole
//   B(r) = mu0 / (4 pi) * (3 (m . u) u - m) / |r|^3,  u = r / |r|,  r = p - p_dipole,
// which is 0.1 * (3 (m . u) u - m) / |r|^3 uT for m in A m^2 and r in m. The per-sample
// answer key holds the disturbance field and the heading error it causes for a compass
// that levels itself perfectly (heading of the horizontal field, Earth + disturbance vs Earth).
#include <vector>

#include "common/frames.h"
#include "sensormodel/sensor_spec.h"

namespace navbench::sensormodel {

// Dipole field at p_n (uT, ENU); closer than min_distance_m (a source's size: a car, a
// door frame) the distance is held there.
Vec3 dipole_field_uT(const DipoleSpec& dipole, const Vec3& p_n, double min_distance_m = 0.05);
// Where a moving source is at time t (ENU, m).
Vec3 moving_dipole_position(const MovingDipoleSpec& source, double t_s);
// Every source's field at the board (position p_n, attitude q_nb, time t), ENU (uT).
Vec3 disturbance_field_uT(const MagneticSpec& spec, const Vec3& p_n, double t_s = 0.0, const Quat& q_nb = Quat::Identity());

// Heading change (deg, wrapped to +-180) that a disturbance adds to the local field's (the
// Earth field with the place's own perturbation).
double heading_error_deg(const Vec3& earth_n_uT, const Vec3& disturbance_n_uT);

struct DisturbanceSample {
  double t_s = 0.0;
  Vec3 field_n_uT = Vec3::Zero();        // the sources' field (labelled), ENU (uT)
  Vec3 environment_n_uT = Vec3::Zero();  // the place's own perturbation (not labelled), ENU (uT)
  double heading_error_deg = 0.0;
  bool disturbed = false;
  // what the place's own perturbation alone does to the compass, against the Earth field (deg):
  // not labelled, but where it is over the label threshold the compass is off all the same, so
  // a detector's flag there is neither a hit nor a false alarm (bench/detection_metrics.h)
  double environment_heading_error_deg = 0.0;
  bool environment_off = false;  // environment_heading_error_deg over the label threshold
};

}  // namespace navbench::sensormodel

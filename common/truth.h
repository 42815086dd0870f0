#pragma once
// Ground truth: what really happened to the board. Produced by sim/, consumed by
// sensormodel/ (to make measurements) and bench/ (to score). Never seen by an estimator.
#include <vector>

#include "common/frames.h"
#include "common/geodetic_origin.h"
#include "common/time.h"

namespace navbench {

struct TruthSample {
  TimeNs t_ns = 0;
  Vec3 p_n = Vec3::Zero();        // board position in ENU (m)
  Vec3 v_n = Vec3::Zero();        // board velocity in ENU (m/s)
  Quat q_nb = Quat::Identity();   // board-to-ENU rotation
  Vec3 f_b = Vec3::Zero();        // specific force in the board frame (m/s^2)
  Vec3 omega_b = Vec3::Zero();    // angular rate of the board w.r.t. ENU, board frame (rad/s)
  double temperature_degC = 0.0;  // board temperature (degC)
  bool stationary = false;        // the platform stands still (reference speed zero)
  int floor = 0;                  // storey: round((z - z_start) / floor height)
  double distance_m = 0.0;        // distance the carrier has travelled along its path (m)
};

struct Truth {
  std::vector<TruthSample> samples;  // strictly increasing t_ns
  double gravity_mps2 = 9.80665;     // local gravity magnitude used by the physics (m/s^2)
  double duration_s = 0.0;           // length of the recording the truth covers (s)
  GeodeticOrigin origin;             // where the ENU frame is on Earth
};

// Truth at time t by interpolation between the neighbouring samples: cubic Hermite for
// position (using velocity), linear for the rest, slerp for attitude. t is clamped.
TruthSample interpolate_truth(const Truth& truth, TimeNs t_ns);

// The board's heading at the start: the ENU yaw of its x axis (rad, counter-clockwise from
// east). The sensor model lays path-relative things out from it (the magnetic environment,
// the GNSS receiver's horizontal error), so a scenario turned to face another way meets them
// alike.
double initial_yaw_rad(const Truth& truth);

// The same between two neighbouring samples, a.t_ns <= t_ns <= b.t_ns; exactly a at a.t_ns.
TruthSample interpolate_between(const TruthSample& a, const TruthSample& b, TimeNs t_ns);

}  // namespace navbench

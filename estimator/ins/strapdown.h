#pragma once
// Strapdown mechanisation in ENU for a non-rotating Earth: the simulation's Earth does not
// turn (docs/ins.md), and the boards' gyro noise (0.1-5 deg/s) is far above its 0.004 deg/s,
// so the transport rate and Coriolis terms are left out on purpose. Gravity is normal
// gravity at the session's origin (GeographicLib NormalGravity, common/normal_gravity.h).
//
// One step integrates the corrected rate into the attitude (rotation vector of the
// mid-interval rate) and the specific force, rotated by the mean of the old and new attitude,
// into velocity and position (trapezoidal).
#include "estimator/ins/nav_state.h"

namespace navbench::estimator::ins {

struct ImuReading {
  Vec3 omega_b_rads = Vec3::Zero();  // measured angular rate, nominal calibration (rad/s)
  Vec3 f_b_mps2 = Vec3::Zero();      // measured specific force, nominal calibration (m/s^2)
};

// Advances the nominal state over dt from reading `prev` to reading `next` (s).
void propagate_nominal(NominalState& x, const ImuReading& prev, const ImuReading& next, double dt_s, const Vec3& g_n_mps2);

// The error state's continuous dynamics matrix F at the state and reading (d(dx)/dt = F dx).
// Only the non-zero blocks of the navigation rows (position, velocity, attitude) are written
// into `F` (which the caller zeroes once); the sensor states are constant or random walks,
// and the GNSS error decays on its own (gnss_error_decay).
void error_dynamics(const NominalState& x, const ImuReading& reading, ErrorCov& F);


// Noise densities of the continuous process (each a 1-sigma per sqrt(Hz) or its rate).
struct ProcessNoise {
  double accel_mps2_per_rthz = 0.0;      // velocity random walk (m/s^2/sqrt(Hz))
  double gyro_rads_per_rthz = 0.0;       // angle random walk (rad/s/sqrt(Hz))
  double accel_bias_walk = 0.0;          // (m/s^3/sqrt(Hz))
  double gyro_bias_walk = 0.0;           // (rad/s^2/sqrt(Hz))
  double scale_walk_per_rts = 0.0;       // scale errors (1/sqrt(s))
  double step_length_walk = 0.0;         // (m/sqrt(s))
  double mag_scale_walk_per_rts = 0.0;   // the magnetometer's sensitivity errors (1/sqrt(s))
  double gnss_error_sigma_h_m = 0.0;     // steady 1-sigma of the receiver's correlated error (m)
  double gnss_error_sigma_v_m = 0.0;
  double gnss_error_time_s = 1.0;        // its correlation time (s)
};
// Transitions built by accumulate_transition change only the position, velocity and attitude
// rows; every row below them stays an identity row (the GNSS error's scaled by its decay).
constexpr int kTransitionDenseRows = 9;
// Phi <- (I + F dt) Phi for the F of error_dynamics, using its structure: only the position,
// velocity and attitude rows change, from the velocity, attitude and sensor-error rows (400
// multiply-adds a sample instead of 7,000 for the dense product).
void accumulate_transition(const NominalState& x, const ImuReading& reading, double dt_s, ErrorCov& Phi);
// Phi P Phi^T for a transition built by accumulate_transition (and the GNSS error's decay):
// dense in its first kTransitionDenseRows rows, diagonal below (a third of the dense
// product's cost). The two halves: Phi P, and A Phi^T for A = Phi P.
ErrorCov propagate_covariance(const ErrorCov& Phi, const ErrorCov& P);
ErrorCov transition_times(const ErrorCov& Phi, const ErrorCov& P);
ErrorCov times_transition_transposed(const ErrorCov& A, const ErrorCov& Phi);
// The GNSS error's decay over dt, exp(-dt / tau) (1), applied to its state and its rows of Phi.
double gnss_error_decay(const ProcessNoise& q, double dt_s);
// Adds the process noise over dt to the diagonal blocks of Q (s).
void add_process_noise(const ProcessNoise& q, double dt_s, ErrorCov& Q);

}  // namespace navbench::estimator::ins

#pragma once
// The aided INS's start: the board's readings in SI, what the static start tells (means,
// white noise, the gyro zero with the hand's tilt taken out), the attitude and covariance the
// filter starts from, and the Earth's field it compares the magnetometer with.
#include <vector>

#include "common/board_datasheet.h"
#include "common/recording.h"
#include "estimator/block_average.h"
#include "estimator/ins/eskf_options.h"
#include "estimator/ins/nav_state.h"
#include "estimator/ins/strapdown.h"

namespace navbench::estimator::ins {

// The board's readings in SI, every sample, through the datasheet and eq 4.12.
struct Readings {
  std::vector<ImuReading> imu;
  std::vector<Vec3> b_b;  // field (uT)
};
Readings board_readings(const BoardDatasheet& sheet, const CountRows& rows);

// Means and white noise of the static start.
struct StaticStart {
  Vec3 f_b = Vec3::Zero(), omega_b = Vec3::Zero(), b_b = Vec3::Zero();
  double accel_density = 0.0, gyro_density = 0.0;  // (m/s^2/sqrt(Hz)), (rad/s/sqrt(Hz))
  double gyro_mean_sigma = 0.0;                     // standard error of the gyro zero (rad/s)
  double f_spread_mps2 = 0.0;  // square root of the trace of f's sample covariance (m/s^2): the rest detector's yardstick
};
// Over the first n samples of period dt_s (s).
StaticStart static_start(const Readings& r, std::size_t n, double dt_s, const BoardDatasheet& sheet);

// The attitude at the start: levelled by the mean specific force, its heading the
// magnetometer's against the model (start_frame.h).
Quat start_attitude(const StaticStart& s, const SessionInfo& session);

// The prior 1-sigma of a triad's zero in SI: the datasheet's zero_sigma_counts, else fallback.
double zero_sigma_si(const TriadDatasheet& triad, double fallback);

// How the start heading (rad) moves with a hard iron (uT) the magnetometer reading it held.
Eigen::RowVector3d start_heading_gradient(const StaticStart& s);
// Sets the start heading's variance and its covariance with the hard iron from the hard
// iron's covariance already in P (heading_sigma_rad: the heading's own, the hard iron known).
void correlate_start_heading(ErrorCov& P, const StaticStart& s, double heading_sigma_rad);
// The prior covariance of the error state.
ErrorCov initial_covariance(const EskfOptions& o, const StaticStart& s, const BoardDatasheet& sheet);

// The Earth's field where the session is (the model's); without an origin, the static
// start's own field taken as undisturbed, with magnetic north for north.
struct FieldModel {
  Vec3 field_n_uT = Vec3::Zero();
  double heading_rad = 1.5707963267948966;  // its horizontal direction, from east counter-clockwise (rad)
};
FieldModel field_model(const SessionInfo& session, const StaticStart& s, const Quat& q0);

}  // namespace navbench::estimator::ins

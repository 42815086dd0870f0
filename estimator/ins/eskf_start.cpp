#include "estimator/ins/eskf_start.h"

#include <algorithm>
#include <cmath>

#include "common/earth_field.h"
#include "common/frames.h"
#include "estimator/board_readings.h"
#include "estimator/start_frame.h"

namespace navbench::estimator::ins {

Readings board_readings(const BoardDatasheet& sheet, const CountRows& rows) {
  const BoardReadings nominal(sheet, sheet.gyro.zero_counts);
  Readings r;
  r.imu.reserve(rows.size());
  r.b_b.reserve(rows.size());
  for (const auto& row : rows) {
    r.imu.push_back({sheet.gyro.to_si(nominal.gyro_counts(row)), sheet.accel.to_si(nominal.accel_counts(row))});
    r.b_b.push_back(nominal.b_b(row));
  }
  return r;
}

namespace {

// A hand-held board is never as still as a table: over the seed's one-second "static" start
// the hand tilts it by a degree or more (degrees per second), which the mean rate takes for
// gyro bias and the heading then drifts by as much per second. The accelerometer sees the
// tilting part: gravity's direction in board axes turns by -theta, so between the first and
// the last quarter f_last - f_first = f_first x theta and theta_perp = -f_first x (f_last -
// f_first) / |f|^2. That rate is taken out of the zero; the turn about gravity it cannot see
// is left in the zero's uncertainty, as large as the tilt rate.
void remove_tilt_rate(const Readings& r, std::size_t n, double dt_s, double f_sample_sigma, StaticStart& s) {
  const std::size_t quarter = n / 4;
  if (quarter < 2) return;
  Vec3 first = Vec3::Zero(), last = Vec3::Zero();
  for (std::size_t k = 0; k < quarter; ++k) first += r.imu[k].f_b_mps2, last += r.imu[n - 1 - k].f_b_mps2;
  first /= static_cast<double>(quarter), last /= static_cast<double>(quarter);
  const double span_s = static_cast<double>(n - quarter) * dt_s;
  const Vec3 tilt_rate = -first.cross(last - first) / first.squaredNorm() / span_s;
  s.omega_b -= tilt_rate;
  const double seen_sigma = std::sqrt(2.0 / static_cast<double>(quarter)) * f_sample_sigma / first.norm() / span_s;
  s.gyro_mean_sigma = std::sqrt(s.gyro_mean_sigma * s.gyro_mean_sigma + seen_sigma * seen_sigma + tilt_rate.squaredNorm());
}

}  // namespace

StaticStart static_start(const Readings& r, std::size_t n, double dt_s, const BoardDatasheet& sheet) {
  StaticStart s;
  for (std::size_t k = 0; k < n; ++k) s.f_b += r.imu[k].f_b_mps2, s.omega_b += r.imu[k].omega_b_rads, s.b_b += r.b_b[k];
  const double N = static_cast<double>(n);
  s.f_b /= N, s.omega_b /= N, s.b_b /= N;
  Vec3 var_f = Vec3::Zero(), var_w = Vec3::Zero();
  for (std::size_t k = 0; k < n; ++k) {
    var_f += (r.imu[k].f_b_mps2 - s.f_b).cwiseAbs2();
    var_w += (r.imu[k].omega_b_rads - s.omega_b).cwiseAbs2();
  }
  // a quiet channel still has its quantisation: one count's uniform spread at least
  const double accel_lsb = 1.0 / sheet.accel.counts_per_si(), gyro_lsb = 1.0 / sheet.gyro.counts_per_si();
  const double sf = std::max(std::sqrt(var_f.maxCoeff() / N), accel_lsb / std::sqrt(12.0));
  const double sw = std::max(std::sqrt(var_w.maxCoeff() / N), gyro_lsb / std::sqrt(12.0));
  s.accel_density = sf * std::sqrt(dt_s);
  s.gyro_density = sw * std::sqrt(dt_s);
  s.gyro_mean_sigma = sw / std::sqrt(N);
  if (n > 1) s.f_spread_mps2 = std::sqrt(var_f.sum() / (N - 1.0));
  remove_tilt_rate(r, n, dt_s, sf, s);
  return s;
}

Quat start_attitude(const StaticStart& s, const SessionInfo& session) {
  const Quat q_level = Quat::FromTwoVectors(s.f_b.normalized(), Vec3::UnitZ());
  const Vec3 x_level = q_level * Vec3::UnitX();
  const double heading = start_heading_rad(s.f_b, s.b_b, session, true);
  const double turn = heading - std::atan2(x_level.y(), x_level.x());
  return (Quat(Eigen::AngleAxisd(turn, Vec3::UnitZ())) * q_level).normalized();
}

double zero_sigma_si(const TriadDatasheet& triad, double fallback) {
  return triad.zero_sigma_counts > 0 ? triad.zero_sigma_si() : fallback;
}

// How the start heading's error moves with a hard iron h it did not know of: the heading is
// that of the levelled field L = R_l b (start_heading_rad), and the true one that of
// R_l (b - h), so the attitude error about the vertical is d(atan2(L_y, L_x))/dL R_l h.
Eigen::RowVector3d start_heading_gradient(const StaticStart& s) {
  const Mat3 R_l = Quat::FromTwoVectors(s.f_b.normalized(), Vec3::UnitZ()).toRotationMatrix();
  const Vec3 L = R_l * s.b_b;
  const double horizontal_sq = std::max(L.head<2>().squaredNorm(), 1e-6);
  return Eigen::RowVector3d(-L.y(), L.x(), 0.0) * R_l / horizontal_sq;
}

// The start heading is the magnetometer's, read from the field less the hard iron the filter
// starts from: the hard iron's error d turns it by g d, so the two errors start correlated.
// Set independent, the first field updates would take the same field twice and believe the
// heading known (modern-mems, 5 uT of hard iron: attitude NEES in the hundreds until the
// first turn).
void correlate_start_heading(ErrorCov& P, const StaticStart& s, double heading_sigma_rad) {
  const Eigen::RowVector3d g = start_heading_gradient(s);
  // a sensitivity error d_s reads like a hard iron d_s * b: the heading turns by g (d_s * b)
  const Eigen::RowVector3d g_scale = g.cwiseProduct(s.b_b.transpose());
  const Mat3 P_hard_iron = P.block<3, 3>(kMag, kMag), P_scale = P.block<3, 3>(kMagScale, kMagScale);
  P.row(kTh + 2).setZero();
  P.col(kTh + 2).setZero();
  P(kTh + 2, kTh + 2) = heading_sigma_rad * heading_sigma_rad + (g * P_hard_iron * g.transpose())(0, 0) +
                        (g_scale * P_scale * g_scale.transpose())(0, 0);
  P.block<1, 3>(kTh + 2, kMag) = g * P_hard_iron;
  P.block<3, 1>(kMag, kTh + 2) = P.block<1, 3>(kTh + 2, kMag).transpose();
  P.block<1, 3>(kTh + 2, kMagScale) = g_scale * P_scale;
  P.block<3, 1>(kMagScale, kTh + 2) = P.block<1, 3>(kTh + 2, kMagScale).transpose();
}

ErrorCov initial_covariance(const EskfOptions& o, const StaticStart& s, const BoardDatasheet& sheet) {
  ErrorCov P = ErrorCov::Zero();
  const auto set = [&](int at, int n, double sigma) {
    for (int i = at; i < at + n; ++i) P(i, i) = sigma * sigma;
  };
  set(kP, 3, o.initial_position_sigma_m);
  set(kV, 3, o.initial_velocity_sigma_mps);
  set(kTh, 2, o.initial_tilt_sigma_deg * kRadPerDeg);
  set(kTh + 2, 1, o.initial_heading_sigma_deg * kRadPerDeg);
  set(kBa, 3, zero_sigma_si(sheet.accel, o.accel_bias_sigma_mps2));
  set(kBg, 3, std::hypot(o.gyro_bias_sigma_dps * kRadPerDeg, s.gyro_mean_sigma));
  set(kKa, 3, o.accel_scale_sigma);
  set(kKg, 3, o.gyro_scale_sigma);
  set(kStep, 1, o.step_length_sigma_m);
  set(kGnss, 2, o.gnss_correlated_sigma_h_m);
  set(kGnss + 2, 1, o.gnss_correlated_sigma_v_m);
  // fixed (to rounding) at the board's axes when not estimated: the smoother factorises P
  set(kMount, 1, o.mount_pitch_sigma_deg > 0 ? o.mount_pitch_sigma_deg * kRadPerDeg : 1e-9);
  // the heading-only model estimates no hard iron: its heading prior is the heading sigma alone
  if (o.mag_model == MagModel::kVector) {
    set(kMag, 3, zero_sigma_si(sheet.mag, o.mag_hard_iron_sigma_uT));
    set(kMagScale, 3, sheet.mag.scale_sigma > 0 ? sheet.mag.scale_sigma : o.mag_scale_sigma);
    correlate_start_heading(P, s, o.initial_heading_sigma_deg * kRadPerDeg);
  }
  return P;
}

FieldModel field_model(const SessionInfo& session, const StaticStart& s, const Quat& q0) {
  FieldModel m;
  if (session.has_origin) {
    m.field_n_uT = EarthField().field_n_uT(session.origin_lat_deg, session.origin_lon_deg, session.origin_height_m, session.date_year);
    m.heading_rad = std::atan2(m.field_n_uT.y(), m.field_n_uT.x());
  } else {
    const Vec3 b_n = q0 * s.b_b;
    m.field_n_uT = Vec3(0.0, b_n.head<2>().norm(), b_n.z());
  }
  return m;
}

}  // namespace navbench::estimator::ins

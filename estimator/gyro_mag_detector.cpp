#include "estimator/gyro_mag_detector.h"

#include <cmath>
#include <numbers>

#include "common/error.h"
#include "estimator/temperature_correction.h"

namespace navbench::estimator {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

Vec3 triad(const std::array<std::uint16_t, kLogColumns>& c, LogColumn x, LogColumn y, LogColumn z) {
  return {static_cast<double>(c[static_cast<std::size_t>(x)]), static_cast<double>(c[static_cast<std::size_t>(y)]),
          static_cast<double>(c[static_cast<std::size_t>(z)])};
}

double wrap(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

}  // namespace

void GyroMagDetector::start(const BoardDatasheet& sheet, const SessionInfo& session) {
  sheet_ = sheet;
  session_ = session;
}

void GyroMagDetector::feed_sample(const LogSlot& slot) {
  counts_.push_back(slot.valid ? slot.sample.counts : (counts_.empty() ? slot.sample.counts : counts_.back()));
  valid_.push_back(slot.valid);
}

Estimate GyroMagDetector::finish() {
  const std::size_t n = counts_.size();
  if (n == 0) throw SolveError("gyro-mag-consistency: the board log holds no sample");
  const double dt = session_.duration_s / static_cast<double>(n);
  const auto static_n = static_cast<std::size_t>(options_.static_start_s / dt);
  if (static_n < 10 || static_n >= n) throw SolveError("gyro-mag-consistency: the static start is shorter than 10 samples");
  const int temperature = static_cast<int>(LogColumn::kTemperature);

  // SI readings from the datasheet; gyro offsets from the static start
  auto gyro_counts = [&](std::size_t k) {
    Vec3 g = triad(counts_[k], LogColumn::kGyroX, LogColumn::kGyroY, LogColumn::kGyroZ);
    for (int i = 0; i < 3; ++i) g[i] = temperature_corrected(g[i], counts_[k][temperature], sheet_.gyro);
    return g;
  };
  Vec3 gyro_zero = Vec3::Zero();
  for (std::size_t k = 0; k < static_n; ++k) gyro_zero += gyro_counts(k);
  gyro_zero /= static_cast<double>(static_n);
  auto omega_b = [&](std::size_t k) {
    return Vec3((gyro_counts(k) - gyro_zero).cwiseProduct(sheet_.gyro.axis_sign) / sheet_.gyro_counts_per_rads());
  };
  auto f_b = [&](std::size_t k) {
    return Vec3((triad(counts_[k], LogColumn::kAccelX, LogColumn::kAccelY, LogColumn::kAccelZ) - sheet_.accel.zero_counts)
                    .cwiseProduct(sheet_.accel.axis_sign) / sheet_.accel_counts_per_mps2());
  };
  auto b_b = [&](std::size_t k) {
    return Vec3((triad(counts_[k], LogColumn::kMagX, LogColumn::kMagY, LogColumn::kMagZ) - sheet_.mag.zero_counts)
                    .cwiseProduct(sheet_.mag.axis_sign) / sheet_.mag.counts_per_unit);
  };

  // references from the static start: gravity direction, field magnitude and direction
  Vec3 gravity_b = Vec3::Zero(), field_b = Vec3::Zero();
  for (std::size_t k = 0; k < static_n; ++k) {
    gravity_b += f_b(k);
    field_b += b_b(k);
  }
  field_b /= static_cast<double>(static_n);
  // attitude: level from gravity, heading arbitrary (only changes are tested)
  Quat q_nb = Quat::FromTwoVectors(gravity_b.normalized(), Vec3::UnitZ());
  auto field_angle = [](const Vec3& b_n) { return std::atan2(b_n.y(), b_n.x()); };  // counter-clockwise from east
  const double reference_angle = field_angle(q_nb * field_b);
  const double field_reference_uT = field_b.norm();

  // complementary filter gains: proportional 1 / tau, integral (gyro bias) 1 / (4 tau^2)
  const double kp_tilt = 1.0 / options_.tilt_time_s, ki_tilt = kp_tilt * kp_tilt / 4.0;
  const double kp_heading = 1.0 / options_.correction_time_s, ki_heading = kp_heading * kp_heading / 4.0;
  const double gate = options_.heading_gate_deg / kDeg;
  double flagged_for_s = 0.0;
  Vec3 bias_correction_b = Vec3::Zero();  // integral term: minus the residual gyro bias (rad/s)
  Vec3 previous_omega = omega_b(0), previous_increment = Vec3::Zero();
  Estimate estimate;
  estimate.detections.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    // the magnetometer's heading against the propagated one
    const Vec3 b = b_b(k);
    const double innovation = wrap(field_angle(q_nb * b) - reference_angle);
    const double magnitude_change = std::abs(b.norm() - field_reference_uT);
    const double score = std::max(std::abs(innovation) / gate, magnitude_change / options_.magnitude_gate_uT);
    const bool flagged = score > 1.0;
    // errors as body-frame rotations: tilt from the accelerometer (Mahony's), heading from
    // the magnetometer while it agrees with the gyro (a flagged sample corrects nothing)
    const Vec3 up_b = q_nb.conjugate() * Vec3::UnitZ();
    const Vec3 f = f_b(k);
    const Vec3 tilt_error = f.norm() > 1.0 ? Vec3(f.normalized().cross(up_b)) : Vec3(Vec3::Zero());
    Vec3 heading_error = Vec3::Zero();
    if (!flagged) {
      heading_error = -innovation * up_b;
      flagged_for_s = 0.0;
    } else if ((flagged_for_s += dt) > options_.reanchor_after_s) {
      // the gyro alone has drifted too long: start again from the magnetometer
      q_nb = (Quat(Eigen::AngleAxisd(-innovation, Vec3::UnitZ())) * q_nb).normalized();
      flagged_for_s = 0.0;
    }
    bias_correction_b += (ki_tilt * tilt_error + ki_heading * heading_error) * dt;
    // trapezoidal increments with the two-sample coning correction
    const Vec3 omega = omega_b(k);
    const Vec3 increment = 0.5 * (previous_omega + omega) * dt;
    const Vec3 coning = previous_increment.cross(increment) / 12.0;
    previous_omega = omega;
    previous_increment = increment;
    const Vec3 rotation = increment + coning + (kp_tilt * tilt_error + kp_heading * heading_error + bias_correction_b) * dt;
    if (rotation.norm() > 0) q_nb = (q_nb * Quat(Eigen::AngleAxisd(rotation.norm(), rotation.normalized()))).normalized();
    estimate.detections.push_back({from_seconds((static_cast<double>(k) + 0.5) * dt), score, flagged});
  }
  return estimate;
}

}  // namespace navbench::estimator

#include "estimator/attitude/madgwick_reference.h"

#include <cmath>
#include <numbers>

namespace navbench::estimator {
namespace {

// 1 / sqrt in single precision. The release has the one-step fast inverse square root
// (0.17 % worst error); with it the published totals are missed by up to 0.08 deg (trials 07
// and 15), with an exact one they are met to 0.0001 deg, so the authors' build had an exact one.
float inv_sqrt(float x) { return 1.0f / std::sqrt(x); }

}  // namespace

MadgwickReference::MadgwickReference(const MadgwickOptions& options, double sample_rate_hz)
    : beta_(static_cast<float>(options.beta)), inv_rate_(1.0f / static_cast<float>(sample_rate_hz)), corrected_(options.corrected_field) {}

void MadgwickReference::initialise(const Vec3& f_b, const Vec3& b_b) {
  const Vec3 z = f_b.normalized();
  const Vec3 x = z.cross(-b_b).cross(z).normalized();
  const Vec3 y = z.cross(x);
  Mat3 R;
  R.col(0) = x, R.col(1) = y, R.col(2) = z;
  const Quat q(R);
  q_ = {static_cast<float>(q.w()), static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z())};
}

void MadgwickReference::update(const Vec3& omega_b_rads, const Vec3& f_b, const Vec3& b_b) {
  float q0 = q_[0], q1 = q_[1], q2 = q_[2], q3 = q_[3];
  const float gx = static_cast<float>(omega_b_rads.x()), gy = static_cast<float>(omega_b_rads.y()), gz = static_cast<float>(omega_b_rads.z());
  float ax = static_cast<float>(f_b.x()), ay = static_cast<float>(f_b.y()), az = static_cast<float>(f_b.z());
  float mx = static_cast<float>(b_b.x()), my = static_cast<float>(b_b.y()), mz = static_cast<float>(b_b.z());

  // rate of change of the quaternion from the gyro
  float qd0 = 0.5f * (-q1 * gx - q2 * gy - q3 * gz);
  float qd1 = 0.5f * (q0 * gx + q2 * gz - q3 * gy);
  float qd2 = 0.5f * (q0 * gy - q1 * gz + q3 * gx);
  float qd3 = 0.5f * (q0 * gz + q1 * gy - q2 * gx);

  if (!(ax == 0.0f && ay == 0.0f && az == 0.0f)) {
    float r = inv_sqrt(ax * ax + ay * ay + az * az);
    ax *= r, ay *= r, az *= r;
    r = inv_sqrt(mx * mx + my * my + mz * mz);
    mx *= r, my *= r, mz *= r;

    // The products and the order of the sums follow the release, so that single precision
    // rounds as it did there (fast motion makes the filter sensitive to the last bit).
    const float two_q0mx = 2.0f * q0 * mx, two_q0my = 2.0f * q0 * my, two_q0mz = 2.0f * q0 * mz, two_q1mx = 2.0f * q1 * mx;
    const float two_q0 = 2.0f * q0, two_q1 = 2.0f * q1, two_q2 = 2.0f * q2, two_q3 = 2.0f * q3;
    const float two_q0q2 = 2.0f * q0 * q2, two_q2q3 = 2.0f * q2 * q3;
    const float q0q0 = q0 * q0, q0q1 = q0 * q1, q0q2 = q0 * q2, q0q3 = q0 * q3, q1q1 = q1 * q1, q1q2 = q1 * q2, q1q3 = q1 * q3,
                q2q2 = q2 * q2, q2q3 = q2 * q3, q3q3 = q3 * q3;

    // the measured field in the earth frame, h = q m q*, and the reference b = (|h_xy|, 0, h_z)
    const float hx = mx * q0q0 - two_q0my * q3 + two_q0mz * q2 + mx * q1q1 + two_q1 * my * q2 + two_q1 * mz * q3 - mx * q2q2 - mx * q3q3;
    const float hy = two_q0mx * q3 + my * q0q0 - two_q0mz * q1 + two_q1mx * q2 - my * q1q1 + my * q2q2 + two_q2 * mz * q3 - my * q3q3;
    const float bx = static_cast<float>(std::sqrt(static_cast<double>(hx * hx + hy * hy)));
    const float bz = -two_q0mx * q2 + two_q0my * q1 + mz * q0q0 + two_q1mx * q3 - mz * q1q1 + two_q2 * my * q3 - mz * q2q2 + mz * q3q3;
    // c = "2b" of the paper's objective; the release stores b there (its slip)
    const float cx = corrected_ ? 2.0f * bx : bx, cz = corrected_ ? 2.0f * bz : bz;
    const float c2x = 2.0f * cx, c2z = 2.0f * cz;

    // objective: gravity (0, 0, 1) and the field (cx/2, 0, cz/2) seen in the sensor frame, minus the measurements
    const float fg0 = 2.0f * q1q3 - two_q0q2 - ax;
    const float fg1 = 2.0f * q0q1 + two_q2q3 - ay;
    const float fg2 = 1.0f - 2.0f * q1q1 - 2.0f * q2q2 - az;
    const float fb0 = cx * (0.5f - q2q2 - q3q3) + cz * (q1q3 - q0q2) - mx;
    const float fb1 = cx * (q1q2 - q0q3) + cz * (q0q1 + q2q3) - my;
    const float fb2 = cx * (q0q2 + q1q3) + cz * (0.5f - q1q1 - q2q2) - mz;

    // gradient J^T f
    float s0 = -two_q2 * fg0 + two_q1 * fg1 - cz * q2 * fb0 + (-cx * q3 + cz * q1) * fb1 + cx * q2 * fb2;
    float s1 = two_q3 * fg0 + two_q0 * fg1 - 4.0f * q1 * fg2 + cz * q3 * fb0 + (cx * q2 + cz * q0) * fb1 + (cx * q3 - c2z * q1) * fb2;
    float s2 = -two_q0 * fg0 + two_q3 * fg1 - 4.0f * q2 * fg2 + (-c2x * q2 - cz * q0) * fb0 + (cx * q1 + cz * q3) * fb1 + (cx * q0 - c2z * q2) * fb2;
    float s3 = two_q1 * fg0 + two_q2 * fg1 + (-c2x * q3 + cz * q1) * fb0 + (-cx * q0 + cz * q2) * fb1 + cx * q1 * fb2;
    r = inv_sqrt(s0 * s0 + s1 * s1 + s2 * s2 + s3 * s3);
    s0 *= r, s1 *= r, s2 *= r, s3 *= r;
    qd0 -= beta_ * s0, qd1 -= beta_ * s1, qd2 -= beta_ * s2, qd3 -= beta_ * s3;
  }

  q0 += qd0 * inv_rate_, q1 += qd1 * inv_rate_, q2 += qd2 * inv_rate_, q3 += qd3 * inv_rate_;
  const float r = inv_sqrt(q0 * q0 + q1 * q1 + q2 * q2 + q3 * q3);
  q_ = {q0 * r, q1 * r, q2 * r, q3 * r};
}

Quat MadgwickReference::q_nb_enu() const {
  // NWU to ENU: 90 degrees about up, left-multiplied
  const Quat nwu_to_enu(Eigen::AngleAxisd(std::numbers::pi / 2.0, Vec3::UnitZ()));
  return (nwu_to_enu * Quat(static_cast<double>(q_[0]), static_cast<double>(q_[1]), static_cast<double>(q_[2]), static_cast<double>(q_[3]))).normalized();
}

}  // namespace navbench::estimator

#include "estimator/ins/nav_state.h"

namespace navbench::estimator::ins {

Mat3 skew(const Vec3& v) {
  Mat3 m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

Quat rotation_from_vector(const Vec3& rv) {
  const double angle = rv.norm();
  if (angle < 1e-12) return Quat(1.0, 0.5 * rv.x(), 0.5 * rv.y(), 0.5 * rv.z()).normalized();
  return Quat(Eigen::AngleAxisd(angle, rv / angle));
}

NominalState inject(const NominalState& x, const ErrorVec& dx) {
  NominalState out = x;
  out.p_n += dx.segment<3>(kP);
  out.v_n += dx.segment<3>(kV);
  out.q_nb = (rotation_from_vector(dx.segment<3>(kTh)) * x.q_nb).normalized();
  out.ba_b += dx.segment<3>(kBa);
  out.bg_b += dx.segment<3>(kBg);
  out.ka_b += dx.segment<3>(kKa);
  out.kg_b += dx.segment<3>(kKg);
  out.step_length_m += dx[kStep];
  out.gnss_error_n += dx.segment<3>(kGnss);
  out.hard_iron_b_uT += dx.segment<3>(kMag);
  out.mag_scale_b += dx.segment<3>(kMagScale);
  out.mount_pitch_rad += dx[kMount];
  return out;
}

ErrorVec difference(const NominalState& a, const NominalState& b) {
  ErrorVec d;
  d.segment<3>(kP) = a.p_n - b.p_n;
  d.segment<3>(kV) = a.v_n - b.v_n;
  const Eigen::AngleAxisd turn((a.q_nb * b.q_nb.conjugate()).normalized());
  d.segment<3>(kTh) = turn.angle() * turn.axis();
  d.segment<3>(kBa) = a.ba_b - b.ba_b;
  d.segment<3>(kBg) = a.bg_b - b.bg_b;
  d.segment<3>(kKa) = a.ka_b - b.ka_b;
  d.segment<3>(kKg) = a.kg_b - b.kg_b;
  d[kStep] = a.step_length_m - b.step_length_m;
  d.segment<3>(kGnss) = a.gnss_error_n - b.gnss_error_n;
  d.segment<3>(kMag) = a.hard_iron_b_uT - b.hard_iron_b_uT;
  d.segment<3>(kMagScale) = a.mag_scale_b - b.mag_scale_b;
  d[kMount] = a.mount_pitch_rad - b.mount_pitch_rad;
  return d;
}

}  // namespace navbench::estimator::ins

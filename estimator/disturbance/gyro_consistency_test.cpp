#include "estimator/disturbance/gyro_consistency_test.h"

#include <algorithm>
#include <cmath>

#include "common/frames.h"

namespace navbench::estimator {

namespace {
// near the magnetic poles the compass says nothing: the gate stops shrinking at a tenth
constexpr double kLeastCosDip = 0.1;
}  // namespace

GyroConsistencyTest::GyroConsistencyTest(const GyroConsistencyOptions& options, const PlaceField& place) : options_(options) {
  if (place.dip_deg) place_cos_dip_ = std::max(kLeastCosDip, std::cos(*place.dip_deg * kRadPerDeg));
}

double GyroConsistencyTest::cos_dip(const MagSample& s) {
  if (place_cos_dip_) return *place_cos_dip_;
  if (start_.length_s() < options_.dip_from_start_s) start_.add(s);
  const std::optional<double> sin_dip = start_.sin_dip(s.hard_iron_b_uT);
  return sin_dip ? std::max(kLeastCosDip, std::sqrt(1.0 - *sin_dip * *sin_dip)) : 1.0;
}

double GyroConsistencyTest::update(const MagSample& s) {
  if (s.b_b_uT.squaredNorm() == 0) return 0.0;
  const double cos_dip_now = cos_dip(s);
  const Vec3 measured = s.b_b_uT.normalized();
  if (reference_b_.squaredNorm() == 0) {
    reference_b_ = measured;
    last_hard_iron_b_uT_ = s.hard_iron_b_uT;
    return 0.0;
  }
  // a world-fixed direction seen from a board that turned by q: q^-1 applied to it
  const Mat3 turn = rotation_over_step(s.omega_b_rads, s.dt_s).conjugate().toRotationMatrix();
  reference_b_ = (turn * reference_b_).normalized();
  carried_ = turn * carried_;
  // the hard-iron estimate moved: the reference's measurement is corrected as the field's is
  const Vec3 estimate_change_uT = s.hard_iron_b_uT - last_hard_iron_b_uT_;
  reference_b_ = (reference_b_ * s.b_b_uT.norm() - carried_ * estimate_change_uT).normalized();
  last_hard_iron_b_uT_ = s.hard_iron_b_uT;
  const double k = std::min(1.0, s.dt_s / options_.follow_s);
  recent_rotation_rad_ = (1.0 - k) * recent_rotation_rad_ + s.omega_b_rads.norm() * s.dt_s;
  const double gate_rad = options_.gate_heading_deg * kRadPerDeg * cos_dip_now + options_.gyro_scale_sigma * recent_rotation_rad_;
  // turned with the board like the reference, so the low-pass leaves the gyro's turns alone
  disagreement_ = turn * disagreement_;
  disagreement_ += s.dt_s / (options_.smooth_s + s.dt_s) * ((measured - reference_b_) - disagreement_);
  const double score = disagreement_.norm() / gate_rad;
  if (score <= 1.0) {
    flagged_s_ = 0.0;
    reference_b_ = (reference_b_ + k * (measured - reference_b_)).normalized();
    carried_ += k * (Mat3::Identity() - carried_);
  } else if ((flagged_s_ += s.dt_s) > options_.reanchor_after_s) {
    reference_b_ = measured;
    carried_ = Mat3::Identity();
    flagged_s_ = 0.0;
  }
  return score;
}

}  // namespace navbench::estimator

#include "estimator/disturbance/dip_angle_test.h"

#include <algorithm>
#include <cmath>

#include "common/frames.h"

namespace navbench::estimator {

DipAngleTest::DipAngleTest(const DipAngleOptions& options, const PlaceField& place) : options_(options) {
  if (options_.reference_wmm && place.dip_deg) model_deg_ = *place.dip_deg;
}

namespace {
double dip_deg(const Vec3& up, const Vec3& field) { return std::asin(sin_dip(up, field)) * kDegPerRad; }
}  // namespace

double DipAngleTest::update(const MagSample& s) {
  q_strapdown_ = (q_strapdown_ * rotation_over_step(s.omega_b_rads, s.dt_s)).normalized();
  if (!up_lowpass_) up_lowpass_.emplace(options_.accel_tau_s, s.dt_s > 0 ? s.dt_s : 0.01);
  const Vec3 up = up_lowpass_->step(q_strapdown_ * s.f_b_mps2);
  const Vec3 field = q_strapdown_ * s.b_b_uT;
  if (up.squaredNorm() == 0 || field.squaredNorm() == 0) return 0.0;
  if (!model_deg_ && !started_) {
    start_.add(s);
    started_ = start_.length_s() >= options_.reference_s;
    return 0.0;
  }
  // the start's dip with today's hard-iron estimate removed from the start's field
  const double reference_deg = model_deg_ ? *model_deg_ : std::asin(start_.sin_dip(s.hard_iron_b_uT).value_or(0.0)) * kDegPerRad;
  return std::abs(dip_deg(up, field) - reference_deg) / options_.tolerance_deg;
}

}  // namespace navbench::estimator

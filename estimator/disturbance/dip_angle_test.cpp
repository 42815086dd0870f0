#include "estimator/disturbance/dip_angle_test.h"

#include <algorithm>
#include <cmath>

#include "common/frames.h"

namespace navbench::estimator {

DipAngleTest::DipAngleTest(const DipAngleOptions& options, const PlaceField& place) : options_(options) {
  if (options_.reference_wmm && place.dip_deg) model_deg_ = *place.dip_deg;
}

namespace {
// the field points down by the dip: its component along up is -|B| sin(dip) (deg)
double dip_deg(const Vec3& up, const Vec3& field) {
  return std::asin(std::clamp(-field.dot(up) / (field.norm() * up.norm()), -1.0, 1.0)) * kDegPerRad;
}
}  // namespace

double DipAngleTest::update(const MagSample& s) {
  q_strapdown_ = (q_strapdown_ * rotation_over_step(s.omega_b_rads, s.dt_s)).normalized();
  if (!up_lowpass_) up_lowpass_.emplace(options_.accel_tau_s, s.dt_s > 0 ? s.dt_s : 0.01);
  const Vec3 up = up_lowpass_->step(q_strapdown_ * s.f_b_mps2);
  const Vec3 field = q_strapdown_ * s.b_b_uT;
  if (up.squaredNorm() == 0 || field.squaredNorm() == 0) return 0.0;
  if (!model_deg_ && !started_) {
    start_sum_f_ += s.f_b_mps2 * s.dt_s;
    start_sum_b_uT_ += (s.b_b_uT + s.hard_iron_b_uT) * s.dt_s;
    start_s_ += s.dt_s;
    started_ = start_s_ >= options_.reference_s;
    return 0.0;
  }
  // the start's dip with today's hard-iron estimate removed from the start's field
  const double reference_deg = model_deg_ ? *model_deg_ : dip_deg(start_sum_f_, start_sum_b_uT_ / start_s_ - s.hard_iron_b_uT);
  return std::abs(dip_deg(up, field) - reference_deg) / options_.tolerance_deg;
}

}  // namespace navbench::estimator

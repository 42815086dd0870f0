#include "estimator/disturbance/field_norm_test.h"

#include <algorithm>
#include <cmath>

namespace navbench::estimator {

FieldNormTest::FieldNormTest(const FieldNormOptions& options, const PlaceField& place) : options_(options) {
  if (options_.reference_wmm && place.norm_uT) model_uT_ = *place.norm_uT;
}

double FieldNormTest::update(const MagSample& s) {
  const double norm = s.b_b_uT.norm();
  const double k = options_.smoothing_s > 0 ? std::min(1.0, s.dt_s / options_.smoothing_s) : 1.0;
  smoothed_uT_ = smoothed_uT_ ? *smoothed_uT_ + k * (norm - *smoothed_uT_) : norm;
  if (!model_uT_ && !started_) {
    start_sum_b_uT_ += (s.b_b_uT + s.hard_iron_b_uT) * s.dt_s;
    start_s_ += s.dt_s;
    started_ = start_s_ >= options_.reference_s;
    return 0.0;
  }
  // the start's field as the board would read it now, with today's hard-iron estimate removed
  const double reference_uT = model_uT_ ? *model_uT_ : (start_sum_b_uT_ / start_s_ - s.hard_iron_b_uT).norm();
  return std::abs(*smoothed_uT_ - reference_uT) / options_.tolerance_uT;
}

}  // namespace navbench::estimator

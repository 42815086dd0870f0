#include "estimator/disturbance/disturbance_monitor.h"

#include <algorithm>

namespace navbench::estimator {

DisturbanceMonitor::DisturbanceMonitor(const std::string& test, const DisturbanceTestOptions& options, const PlaceField& place,
                                       double mag_zero_sigma_uT)
    : test_(make_disturbance_test(test, options, place)), hard_iron_(options.hard_iron, mag_zero_sigma_uT), hold_s_(options.hold_s) {}

DisturbanceMonitor::Verdict DisturbanceMonitor::update(const Vec3& omega_b_rads, const Vec3& f_b_mps2, const Vec3& b_b_uT, double dt_s) {
  // the hard iron learns from this sample only when the last verdict trusted the field
  const Vec3 h = hard_iron_.update(omega_b_rads, b_b_uT, dt_s, last_score_ <= 1.0);
  const Vec3 b = b_b_uT - h;
  const double raw = test_->update({omega_b_rads, f_b_mps2, b, dt_s, h});
  t_s_ += dt_s;
  // peak hold: the largest raw score of the last hold_s (a monotonic deque)
  while (!recent_.empty() && recent_.back().second <= raw) recent_.pop_back();
  recent_.emplace_back(t_s_, raw);
  while (recent_.front().first < t_s_ - hold_s_) recent_.pop_front();
  last_score_ = recent_.front().second;
  return {last_score_, b};
}

}  // namespace navbench::estimator

#include "estimator/ins/wheeled_stop.h"

#include <cmath>

namespace navbench::estimator::ins {

void TrackMotionHistory::push(const Entry& e, std::size_t lookback) {
  held_.push_back(e);
  // drop the front while the one after it is also old enough: the newest old one stays
  while (held_.size() >= 2 && held_[1].sample + lookback <= e.sample) held_.pop_front();
}

TrackMotionHistory::Entry TrackMotionHistory::before(std::size_t sample, std::size_t lookback) const {
  if (held_.empty()) return {};
  Entry found = held_.front();
  for (const Entry& e : held_) {
    if (e.sample + lookback > sample) break;
    found = e;
  }
  return found;
}

bool wheeled_stop_credible(double speed_before_mps, double speed_now_mps, double speed_sigma_mps, double braked_mps, double slow_mps,
                           double braking_mps) {
  if (std::abs(speed_now_mps) + 2.0 * speed_sigma_mps < slow_mps) return true;
  // braking slows a carrier going forward (its speed along the track falls) or one known to
  // reverse (it rises): a filter whose forward speed has drifted to zero or below still sees
  // the braking, and one that has sped up from rest has not braked
  return -braked_mps >= braking_mps || (speed_before_mps < -slow_mps && braked_mps >= braking_mps);
}

}  // namespace navbench::estimator::ins

#include "estimator/ins/wheeled_stop.h"

#include <algorithm>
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

bool TrackSpeed::known_slow(double slow_mps) const { return std::abs(mps) + 2.0 * sigma_mps < slow_mps; }

bool wheeled_stop_credible(const TrackSpeed& before, const TrackSpeed& now, double braked_mps, double direction, double slow_mps,
                           double braking_mps, double braking_fraction) {
  if (now.known_slow(slow_mps)) return true;
  if (before.known_slow(slow_mps)) return false;
  return -direction * braked_mps >= std::max(braking_mps, braking_fraction * std::abs(before.mps));
}

void TravelDirection::update(std::size_t sample, bool stopped, double integrated_mps, double braking_mps, std::size_t within) {
  if (stopped) {
    departed_at_mps_ = integrated_mps;
    departed_sample_ = sample;
    known_ = false;
    return;
  }
  if (known_) return;
  // a drift of the force reaches braking_mps too, but slowly: after `within` the departure is
  // over and the direction stays the one before the stop
  if (sample > departed_sample_ + within) {
    known_ = true;
    return;
  }
  const double moved_mps = integrated_mps - departed_at_mps_;
  if (std::abs(moved_mps) >= braking_mps) {
    direction_ = moved_mps > 0 ? 1.0 : -1.0;
    known_ = true;
  }
}

}  // namespace navbench::estimator::ins

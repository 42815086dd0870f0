#pragma once
// A walker's vertical speed over a stride. A hand-held board bobs up and down with every step
// (0.15 m/s RMS in the simulated walks) but on level ground its mean over a stride (two
// steps) is zero to about 0.01 m/s. Fused instant by instant as "no vertical speed", the bob
// is an error that follows the specific force, and the filter learns an accelerometer z
// scale that shrinks the gait: 35 % off after the 12-minute sports-field walk, with a 2 %
// sigma (docs/ins.md, "Walker scale errors"). Fused as the stride's mean, the bob is not in
// the residual.
//
// The mean is over the recent samples of the filter's own nominal velocity (RecentMotion),
// each corrected by every update the filter has made since, and the velocity error is taken
// as constant over the stride (about a second): h(x) = mean_k v_k,up, H = dh/d(dv_up) = 1.
#include <cstddef>
#include <vector>

#include "estimator/ins/measurement.h"

namespace navbench::estimator::ins {

// The last samples' nominal velocities (ENU, m/s), newest last.
class RecentMotion {
 public:
  explicit RecentMotion(std::size_t capacity = 1) : ring_(std::max<std::size_t>(capacity, 1), Vec3::Zero()) {}
  void push(const Vec3& v_n);
  // an update's velocity correction (m/s): the error it removes was in the recent past too
  void correct(const Vec3& dv_n);
  std::size_t size() const { return size_; }
  std::size_t capacity() const { return ring_.size(); }
  // the mean over the newest n samples (at most size(); zero when none is held)
  Vec3 mean_of_newest(std::size_t n) const;

 private:
  std::vector<Vec3> ring_;
  Vec3 corrections_ = Vec3::Zero();  // the sum of every correction so far (m/s)
  std::size_t head_ = 0, size_ = 0;
};

// h = mean of the newest n samples' up velocity; sigma: that mean's 1-sigma (m/s).
Measurement stride_vertical_measurement(const RecentMotion& motion, std::size_t n, double sigma_mps);

}  // namespace navbench::estimator::ins

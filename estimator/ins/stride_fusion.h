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

// The last samples' nominal velocities (ENU, m/s) and the board's y axis in ENU, newest last.
class RecentMotion {
 public:
  explicit RecentMotion(std::size_t capacity = 1)
      : ring_(std::max<std::size_t>(capacity, 1), Vec3::Zero()), side_(ring_.size(), Vec3::Zero()), turn_at_push_(ring_.size(), Vec3::Zero()) {}
  void push(const Vec3& v_n, const Vec3& y_n = Vec3::Zero());
  // an update's velocity (m/s) and attitude (rad, q_nb = Exp(dtheta) q^_nb) corrections: the
  // error they remove was in the recent past too. The held board axes must turn with the
  // attitude's, or every heading correction would be pulled back by the stride's old axes.
  void correct(const Vec3& dv_n, const Vec3& dtheta_n = Vec3::Zero());
  std::size_t size() const { return size_; }
  std::size_t capacity() const { return ring_.size(); }
  // the mean over the newest n samples (at most size(); zero when none is held)
  Vec3 mean_of_newest(std::size_t n) const;
  // the held sample `age` samples before the newest (0: the newest; at most the oldest held),
  // with every correction since: its velocity (ENU, m/s) and the board's y axis in ENU then
  Vec3 velocity(std::size_t age) const;
  Vec3 side_axis(std::size_t age) const;

 private:
  std::size_t index_of_newest(std::size_t i) const { return (head_ + ring_.size() - 1 - i) % ring_.size(); }
  std::vector<Vec3> ring_;
  std::vector<Vec3> side_;  // the board's y axis in ENU at each held sample, as it was then
  std::vector<Vec3> turn_at_push_;  // turns_ when each sample was held
  Vec3 corrections_ = Vec3::Zero();  // the sum of every correction so far (m/s)
  Vec3 turns_ = Vec3::Zero();        // the sum of every attitude correction so far (rad; small angles)
  std::size_t head_ = 0, size_ = 0;
};

// The samples of period dt_s that span duration_s, at least one and at most `capacity`
// (the window's).
std::size_t samples_spanning(double duration_s, double dt_s, std::size_t capacity);
// The samples the stride window spans at a cadence (steps per second; 0: none yet, the
// default stride): what the filter's stride mean and the climb's classification
// (climb_fusion.h) both average over.
std::size_t stride_window(double cadence_hz, double default_stride_s, double dt_s, std::size_t capacity);

// h = mean of the newest n samples' up velocity; sigma: that mean's 1-sigma (m/s).
Measurement stride_vertical_measurement(const RecentMotion& motion, std::size_t n, double sigma_mps);
// The board's sideways speed, as the mean of two samples one step apart. A walker sways from
// foot to foot once a stride (2 cm: 0.13 m/s sideways at 1 Hz in the simulated walks), so
// the instant "no sideways speed" reads the sway as a heading and velocity error and turns
// the heading back and forth a little behind it. That heading, a lagging copy of the sway,
// turns the sway's own acceleration into the walking direction: a steady drag, 1-2 % of the
// speed, that the step length learns from the velocity it slows (docs/ins.md, "The walker's
// sway"). One step (half a stride) apart, the sway is opposite and cancels; so do its odd
// harmonics. The surge's share (once a step) is the same at both and stays: a heading error
// turns the surge's forward speed into a sideways one that changes within each step, which
// only the heading explains (a mean over the whole stride would average that away too).
// h = (y_0 . v_0 + y_a . v_a) / 2, y_k the board's y axis in ENU at sample k. The older
// sample's error is the newest one carried back through the strapdown's own error dynamics
// (dv' = -[R f] x dtheta - R dba, strapdown.h): dv_a = dv_0 + W x dtheta + R tau dba, with W
// the specific force in ENU integrated over the tau between them (the velocity change less
// gravity's). Taking the errors as the same at both, as a first version did, left the tilt
// out: g tau per radian of tilt, 0.09 m/s per degree over a half-second step, read as
// sideways speed, and the heading paid for it (docs/ins.md, "The walker's sway").
//
// step_age: the samples between the two (one step); x: the filter's state at the newest
// sample; dt_s: the sample period (s); g_n: gravity in ENU (m/s^2); sigma: that mean's
// 1-sigma (m/s). Needs at least step_age + 1 samples held.
Measurement step_pair_sideways_measurement(const RecentMotion& motion, std::size_t step_age, const NominalState& x, double dt_s,
                                           const Vec3& g_n, double sigma_mps);

}  // namespace navbench::estimator::ins

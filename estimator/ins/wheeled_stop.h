#pragma once
// Whether a wheeled carrier's stop, as the rest detector reports it, can be one. A cart or car
// rolling at a steady speed on a smooth floor reads like rest to the board: no force but
// gravity, no rate. The rest detector tells them apart only by the wheels' vibration, and on a
// smooth ride (the simulated trolley with `trolley.vibration_rms_mps2: 0.05` instead of 0.3)
// it reads most of every leg as rest, and each zero velocity stops the filter while the cart
// rolls on (docs/ins.md, "A smooth ride"). But to stop, a carrier brakes, and the accelerometer
// sees the braking whatever the filter's speed has drifted to. So a stop is taken where it
// begins only if the force along the track changed the speed by at least a braking's worth
// over the last few seconds, or the filter knows it was slow then. Once taken, a stop lasts as
// long as the detector holds it.
#include <cstddef>
#include <deque>

namespace navbench::estimator::ins {

// Per epoch: its sample, the filter's signed speed along the carrier's forward axis (m/s) and
// the running integral of the force's acceleration along that axis, gravity taken out (m/s),
// for as long back as the test looks (lookback, in samples).
class TrackMotionHistory {
 public:
  struct Entry {
    std::size_t sample = 0;
    double speed_mps = 0.0, integrated_mps = 0.0;
  };
  // keeps what lies within lookback samples of the newest, and the newest older than that
  void push(const Entry& e, std::size_t lookback);
  // the entry lookback samples before `sample`: the newest held at or before that, else the
  // oldest held; a zero entry when none is held
  Entry before(std::size_t sample, std::size_t lookback) const;
  // the newest integral (m/s; 0 when none is held)
  double integrated_mps() const { return held_.empty() ? 0.0 : held_.back().integrated_mps; }

 private:
  std::deque<Entry> held_;
};

// speed_before_mps: the filter's speed along the track lookback ago, speed_now_mps and its
// 1-sigma now (m/s); braked_mps: the force's change of the speed since (m/s, signed along the
// carrier's forward axis). Credible when the filter knows it is slow (|speed now| and twice
// the sigma under slow_mps), or when the force slowed the carrier by at least braking_mps: its
// forward speed fell by that much, or, where it was known to reverse, rose. A filter whose
// speed drifts down while the cart rolls on is slow only within a wide sigma, and the drift's
// force is a fraction of a braking's; a carrier speeding up from rest has not braked.
bool wheeled_stop_credible(double speed_before_mps, double speed_now_mps, double speed_sigma_mps, double braked_mps, double slow_mps,
                           double braking_mps);

}  // namespace navbench::estimator::ins

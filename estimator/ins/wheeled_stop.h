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

// The filter's speed along the track and its 1-sigma (m/s).
struct TrackSpeed {
  double mps = 0.0, sigma_mps = 0.0;
  // it knows it is slow: |speed| and twice the sigma under slow_mps
  bool known_slow(double slow_mps) const;
};

// Per epoch: its sample, the filter's signed speed along the carrier's forward axis and its
// 1-sigma (m/s) and the running integral of the force's acceleration along that axis, gravity
// taken out (m/s), for as long back as the test looks (lookback, in samples).
class TrackMotionHistory {
 public:
  struct Entry {
    std::size_t sample = 0;
    TrackSpeed speed;
    double integrated_mps = 0.0;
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

// Which way the carrier travels along its forward axis (+1 forward, -1 in reverse): the way
// the force moved it by braking_mps within `within` samples of its last stop's end. A carrier
// turns round only through a stop, so this holds until the next one, whatever the filter's
// speed drifts to (through zero too). Forward until a departure says otherwise; a departure
// too gentle to tell keeps the direction before.
class TravelDirection {
 public:
  // each epoch: its sample, whether the carrier stands, and the history's integral of the
  // force (m/s)
  void update(std::size_t sample, bool stopped, double integrated_mps, double braking_mps, std::size_t within);
  double direction() const { return direction_; }

 private:
  double direction_ = 1.0, departed_at_mps_ = 0.0;
  std::size_t departed_sample_ = 0;
  bool known_ = false;
};

// before: the speed along the track lookback ago; now: the speed now; braked_mps: the force's
// change of the speed since (m/s, signed along the carrier's forward axis); direction: the
// carrier's (TravelDirection). Credible when the filter knows it is slow now, or when the force
// slowed the carrier against its direction by at least braking_mps and braking_fraction of the
// speed before. A carrier known to stand before has not braked (it pulled away); a filter whose
// speed drifts down while the cart rolls on is slow only within a wide sigma, and the drift's
// force is a fraction of a braking's; one whose speed has drifted through zero still sees the
// braking, since the direction is the departure's, not the filter's speed's.
bool wheeled_stop_credible(const TrackSpeed& before, const TrackSpeed& now, double braked_mps, double direction, double slow_mps,
                           double braking_mps, double braking_fraction);

}  // namespace navbench::estimator::ins

#pragma once
// Estimator "pdr": pedestrian dead reckoning, the simplest thing a walker's board can do and
// the baseline that shows what the aided INS buys. Each detected step (ins/motion_detectors.h)
// moves the position by a fixed step length along the board's x axis, levelled, as the
// orientation filter (attitude/attitude_core.h, 9D: magnetometer heading with disturbance
// rejection) points it; the World Magnetic Model's declination turns magnetic north into
// north. No fix is used after the start: it extrapolates from the first known position.
#include <vector>

#include "estimator/attitude/attitude_core.h"
#include "estimator/estimator.h"
#include "estimator/held_samples.h"
#include "estimator/ins/motion_detectors.h"

namespace navbench::estimator {

struct PdrOptions {
  double step_length_m = 0.7;     // every step's length (m): a typical adult's, not learned
  double static_start_s = 1.0;    // the recording starts at rest this long: the gyro zero (s)
  ins::StepDetectorOptions steps;
  AttitudeCoreOptions attitude;
  template <class V> void visit(V& v) {
    v("step_length_m", step_length_m, "every step's length (m)", 0.1, 3.0);
    v("static_start_s", static_start_s, "the recording starts at rest this long (s)", 0.05, 600.0);
    v("steps", steps, "step detection");
    v("attitude", attitude, "the orientation filter");
  }
};

class Pdr final : public Estimator {
 public:
  explicit Pdr(const PdrOptions& options) : options_(options) {}
  void start(const BoardDatasheet& sheet, const SessionInfo& session) override;
  void feed_sample(const LogSlot& slot) override { samples_.feed(slot); }
  void feed_reference(const ReferencePoint& point) override { references_.push_back(point); }
  Estimate finish() override;

 private:
  PdrOptions options_;
  BoardDatasheet sheet_;
  SessionInfo session_;
  HeldSamples samples_;
  std::vector<ReferencePoint> references_;
};

}  // namespace navbench::estimator

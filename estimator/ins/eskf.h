#pragma once
// Estimator "eskf": an aided inertial navigator on the board's counts. Strapdown
// mechanisation (strapdown.h) of the datasheet-calibrated, temperature-corrected readings; a
// 32-state error-state Kalman filter over position, velocity, attitude, accelerometer and
// gyro bias and scale, the walker's step length, the receiver's correlated error and the
// magnetometer's hard iron and sensitivity, and a wheeled carrier's mount pitch (nav_state.h); measurement models one
// per file (*_fusion.h); a Rauch-Tung-Striebel smoother over the whole recording
// (rts_smoother.h). It reports both tracks: causal (the filter: what it knew at each moment,
// up to the rest detector's quarter-second look-ahead) and smoothed.
//
// What it uses, and when:
//  - the static start: levelling, the magnetometer's start heading against the World Magnetic
//    Model, the gyro zero (the seed's Table 4.6) and the white noise of every channel;
//  - reference points (always) and GNSS fixes (innovation-gated) as positions;
//  - at rest: zero velocity, zero rate (for a walker only to the hand's 1 deg/s), gravity as
//    tilt; a walker standing: zero velocity and tilt;
//  - a wheeled carrier (recording.json "carrier"): no sideways or vertical speed; a
//    pedestrian: no sideways speed, and at each step the speed is step length times cadence;
//  - the magnetometer's field (or its heading alone: mag_model), when the field's norm and
//    dip agree with the model's or a disturbance test passes it (mag_gate).
#include <optional>
#include <string>
#include <vector>

#include "estimator/estimator.h"
#include "estimator/held_samples.h"
#include "estimator/ins/eskf_options.h"

namespace navbench::estimator {

// Why a magnetometer gate's name is not one the filter knows (EskfOptions::mag_gate); empty when it is.
std::string mag_gate_error(const std::string& gate);

class Eskf final : public Estimator {
 public:
  explicit Eskf(const ins::EskfOptions& options);  // throws InputError for an unknown mag_gate
  void start(const BoardDatasheet& sheet, const SessionInfo& session) override;
  void feed_sample(const LogSlot& slot) override { samples_.feed(slot); }
  void feed_reference(const ReferencePoint& point) override { references_.push_back(point); }
  void feed_gnss(const GnssPosition& fix) override {
    if (options_.use_gnss) gnss_.push_back(fix);
  }
  Estimate finish() override;
  bool carry_in(const CarriedCalibration& calibration) override {
    carried_ = calibration;
    return true;
  }
  // A study's perfect detector: these verdicts (true = keep this board sample's field out),
  // one per board-log sample, take the place of the gate's. The disturbance study sets them
  // from the answer key to measure what gating could buy at best; run and estimate never do.
  void override_mag_verdicts(std::vector<bool> disturbed) { verdicts_override_ = std::move(disturbed); }

 private:
  ins::EskfOptions options_;
  BoardDatasheet sheet_;
  SessionInfo session_;
  HeldSamples samples_;
  std::vector<ReferencePoint> references_;
  std::vector<GnssPosition> gnss_;
  std::optional<CarriedCalibration> carried_;
  std::optional<std::vector<bool>> verdicts_override_;
};

}  // namespace navbench::estimator

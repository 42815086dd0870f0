#pragma once
// "dip-angle": the angle between gravity (from the accelerometer) and the field, against the
// place's inclination. Unlike the norm it sees a source that turns the field; like the norm it
// sees disturbances whatever the board does. Walking shakes the accelerometer by several
// m/s^2, so gravity is the specific force low-passed in the gyro's strapdown frame, where the
// board's turns are taken out and the filter removes accelerations only (the VQF idea,
// attitude/attitude_core.h).
#include <optional>

#include "estimator/attitude/butterworth_lowpass.h"
#include "estimator/disturbance/disturbance_test.h"

namespace navbench::estimator {

struct DipAngleOptions {
  double tolerance_deg = 3.0;   // dip this far from the reference scores 1 (deg)
  double accel_tau_s = 1.0;     // time constant of the specific force's low-pass in the strapdown frame (s)
  bool reference_wmm = false;   // reference dip from the magnetic model (true) or from the recording's start (false)
  double reference_s = 1.0;     // the start (at rest) whose mean gravity and field give the reference (s); the score is 0 meanwhile
  template <class V> void visit(V& v) {
    v("tolerance_deg", tolerance_deg, "deviation of the dip from the reference that scores 1 (deg)", 0.01, 90.0);
    v("accel_tau_s", accel_tau_s, "time constant of the specific force's low-pass in the strapdown frame (s)", 0.01, 100.0);
    v("reference_wmm", reference_wmm, "reference dip from WMM at the origin (true) or from the recording's start (false)");
    v("reference_s", reference_s, "length of the start whose mean dip is the reference (s)", 0.01, 600.0);
  }
};

class DipAngleTest final : public DisturbanceTest {
 public:
  DipAngleTest(const DipAngleOptions& options, const PlaceField& place);
  double update(const MagSample& sample) override;

 private:
  DipAngleOptions options_;
  std::optional<double> model_deg_;  // the magnetic model's dip, when it is the reference
  StartField start_;  // the start's gravity and field, the reference unless the model's is
  bool started_ = false;
  Quat q_strapdown_ = Quat::Identity();  // board to the gyro's strapdown frame
  std::optional<ButterworthLowpass<3>> up_lowpass_;
};

}  // namespace navbench::estimator

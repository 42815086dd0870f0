#pragma once
// Estimator "gyro-mag-consistency": the seed's proposal (BOARD.md sec 8) that "a large
// magnetometer angle change that the gyro does not confirm is a disturbance", done as a
// filter. The attitude is propagated with the gyro, its tilt slowly corrected by the
// accelerometer (a levelled accelerometer alone tilts by degrees while walking, and at a
// 63.5 deg dip each degree of tilt is two of heading); the magnetometer's heading is an
// innovation against the propagated one. Within
// the gate the magnetometer slowly corrects the propagated heading; outside it, or when the
// field magnitude leaves its reference, the sample is flagged and the gyro carries on alone.
// The gyro offsets come from the static start of the recording (the seed's Table 4.6
// procedure); everything else from the datasheet.
#include "estimator/estimator.h"

namespace navbench::estimator {

struct GyroMagOptions {
  double static_start_s = 1.0;          // the recording starts at rest for this long (s)
  double heading_gate_deg = 3.0;        // innovation that flags a sample (deg); chosen on seed 1 of walk_magnetic_disturbances
  double magnitude_gate_uT = 1.5;       // field-magnitude change that flags a sample (uT)
  double correction_time_s = 2.0;       // time constant of the magnetometer's correction (s)
  double tilt_time_s = 5.0;             // time constant of the accelerometer's tilt correction (s)
  double reanchor_after_s = 10.0;       // flagged this long: trust the magnetometer again (s)
  template <class V> void visit(V& v) {
    v("static_start_s", static_start_s, "the recording starts at rest for this long (s)", 0.1, 600.0);
    v("heading_gate_deg", heading_gate_deg, "heading innovation that flags a sample (deg)", 0.01, 90.0);
    v("magnitude_gate_uT", magnitude_gate_uT, "field-magnitude change that flags a sample (uT)", 0.01, 100.0);
    v("correction_time_s", correction_time_s, "time constant of the magnetometer's correction (s)", 0.01, 1000.0);
    v("tilt_time_s", tilt_time_s, "time constant of the accelerometer's tilt correction (s)", 0.01, 1000.0);
    v("reanchor_after_s", reanchor_after_s, "flagged this long: re-anchor on the magnetometer (s)", 0.1, 1e6);
  }
};

class GyroMagDetector final : public Estimator {
 public:
  explicit GyroMagDetector(GyroMagOptions options = {}) : options_(options) {}
  void start(const BoardDatasheet& sheet, const SessionInfo& session) override;
  void feed_sample(const LogSlot& slot) override;
  void feed_reference(const ReferencePoint&) override {}
  Estimate finish() override;

 private:
  GyroMagOptions options_;
  BoardDatasheet sheet_;
  SessionInfo session_;
  std::vector<std::array<std::uint16_t, kLogColumns>> counts_;  // 24 bytes a sample
  std::vector<bool> valid_;
};

}  // namespace navbench::estimator

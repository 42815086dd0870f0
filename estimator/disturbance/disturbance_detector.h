#pragma once
// The disturbance tests (disturbance_tests.h) as estimators that read the board log: every
// sample converted through the datasheet (the gyro zero from the static start, the seed's
// Table 4.6 procedure) and handed to the named test; each sample's score becomes a detection,
// flagged when it is over 1. `navbench run --estimators field-norm,...` scores them against
// the answer key's labels; `navbench study disturbance` sweeps their thresholds.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "estimator/disturbance/disturbance_tests.h"
#include "estimator/estimator.h"

namespace navbench::estimator {

struct DisturbanceDetectorOptions {
  double static_start_s = 1.0;  // the recording starts at rest for this long (s): the gyro zero
  double flag_threshold = 1.0;  // a sample is flagged when its score exceeds this (1 = the test's own gate)
  DisturbanceTestOptions tests;
  template <class V> void visit(V& v) {
    v("static_start_s", static_start_s, "the recording starts at rest for this long (s)", 0.1, 600.0);
    v("flag_threshold", flag_threshold, "a sample is flagged when its score exceeds this (1 = the test's own gate)", 0.01, 100.0);
    v("tests", tests, "the tests' parameters");
  }
};

// The place's field from WMM when the session says where and when (else unknown).
PlaceField place_field(const SessionInfo& session);

class DisturbanceDetector final : public Estimator {
 public:
  DisturbanceDetector(std::string test, DisturbanceDetectorOptions options);
  void start(const BoardDatasheet& sheet, const SessionInfo& session) override;
  void feed_sample(const LogSlot& slot) override;
  void feed_reference(const ReferencePoint&) override {}
  Estimate finish() override;

 private:
  std::string test_;
  DisturbanceDetectorOptions options_;
  BoardDatasheet sheet_;
  SessionInfo session_;
  std::vector<std::array<std::uint16_t, kLogColumns>> counts_;
};

}  // namespace navbench::estimator

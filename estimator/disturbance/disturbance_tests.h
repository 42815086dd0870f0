#pragma once
// The disturbance tests by name, with one options struct for all of them (each test's own
// under its name), and "combined": the largest of the chosen tests' scores, so it flags when
// any of them does and a threshold sweep moves all their gates together.
#include <memory>
#include <string>
#include <vector>

#include "estimator/disturbance/dip_angle_test.h"
#include "estimator/disturbance/disturbance_test.h"
#include "estimator/disturbance/field_norm_test.h"
#include "estimator/disturbance/gyro_consistency_test.h"
#include "estimator/disturbance/hard_iron_tracker.h"
#include "estimator/disturbance/quasi_static_test.h"

namespace navbench::estimator {

struct DisturbanceTestOptions {
  FieldNormOptions field_norm;
  DipAngleOptions dip_angle;
  QuasiStaticOptions quasi_static;
  GyroConsistencyOptions gyro_consistency;
  std::vector<std::string> combined = {"field-norm", "dip-angle", "gyro-consistency"};  // the tests "combined" joins
  HardIronOptions hard_iron;  // the gyro-aided hard-iron estimate removed before any test (disturbance_monitor.h)
  double hold_s = 0.3;        // a score is held this long (s): one alarm per passing source, not one per flicker
  template <class V> void visit(V& v) {
    v("hard_iron", hard_iron, "the gyro-aided hard-iron estimate removed from the field before the test");
    v("hold_s", hold_s, "the score is held at its peak for this long (s)", 0.0, 60.0);
    v("field_norm", field_norm, "the field-norm test");
    v("dip_angle", dip_angle, "the dip-angle test");
    v("quasi_static", quasi_static, "the quasi-static test");
    v("gyro_consistency", gyro_consistency, "the gyro-consistency test");
    v("combined", combined, "the tests the combined test joins (largest score)");
  }
};

// field-norm, dip-angle, quasi-static, gyro-consistency, combined.
const std::vector<std::string>& disturbance_test_names();
bool is_disturbance_test(const std::string& name);

// InputError for an unknown name (naming the known ones).
std::unique_ptr<DisturbanceTest> make_disturbance_test(const std::string& name, const DisturbanceTestOptions& options,
                                                       const PlaceField& place);

}  // namespace navbench::estimator

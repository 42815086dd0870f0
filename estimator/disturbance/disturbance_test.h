#pragma once
// Magnetic-disturbance tests (issue 17). Each reads the board's samples in SI units, one at a
// time and in time order, and returns a score: the evidence that the magnetometer does not
// read the place's undisturbed field, scaled so that 1 is the test's own gate (score > 1:
// disturbed). A threshold sweep (bench/disturbance_study.h) moves the gate by comparing the
// score with other values than 1, so a score must grow with the evidence.
// The tests are used twice: as detectors scored against the answer key's labels
// (disturbance_detector.h), and as the gate of the orientation filter's heading correction
// (attitude/attitude_core.h).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/frames.h"

namespace navbench::estimator {

// One board sample: angular rate with the gyro zero removed (rad/s), specific force (m/s^2),
// magnetic field with the hard-iron estimate removed (uT), all in board axes, the time since
// the previous sample (s), and that hard-iron estimate (uT, board axes; hard_iron_tracker.h),
// which a test whose reference was measured before it was known applies to that reference.
struct MagSample {
  Vec3 omega_b_rads = Vec3::Zero();
  Vec3 f_b_mps2 = Vec3::Zero();
  Vec3 b_b_uT = Vec3::Zero();
  double dt_s = 0.0;
  Vec3 hard_iron_b_uT = Vec3::Zero();
};

// What a test may know of the place's field before it starts: the magnetic model's (WMM)
// at the recording's origin, when the recording says where and when it was made.
struct PlaceField {
  std::optional<double> norm_uT;
  std::optional<double> dip_deg;  // inclination, positive when the field points down (deg)
};

class DisturbanceTest {
 public:
  virtual ~DisturbanceTest() = default;
  virtual double update(const MagSample& sample) = 0;
};

// The rotation of the board over one sample from the rate (rad/s) and step (s).
Quat rotation_over_step(const Vec3& omega_b_rads, double dt_s);

// The angle between two vectors (rad), robust for small angles.
double angle_between(const Vec3& a, const Vec3& b);

// The sine of the field's dip below the plane normal to `up` (positive when it points down).
double sin_dip(const Vec3& up, const Vec3& field);

// The start of a recording, at rest, as a test that takes the place's field from it sees it:
// the specific force and the field as read (before any hard-iron estimate) summed over time.
class StartField {
 public:
  void add(const MagSample& sample);
  double length_s() const { return length_s_; }
  // the sine of the start field's dip against its gravity, today's hard-iron estimate (uT)
  // taken out of the field (nothing known yet: nullopt)
  std::optional<double> sin_dip(const Vec3& hard_iron_b_uT) const;

 private:
  Vec3 sum_f_ = Vec3::Zero(), sum_b_uT_ = Vec3::Zero();
  double length_s_ = 0.0;
};

}  // namespace navbench::estimator

#pragma once
// Madgwick's gradient-descent AHRS as in its author's original single-precision C release
// (MadgwickAHRS.c, 2011), the filter BROAD's authors ran: it lets the bench check itself
// against their published numbers. Written from the algorithm (S. Madgwick, "An efficient
// orientation filter for inertial and inertial/magnetic sensor arrays", 2010), keeping the
// release's arithmetic: float throughout, its order of operations, Euler integration.
//
// The release's slip is kept in the reference variant: the variables it names _2bx and _2bz
// (twice the reference field's components) hold bx and bz, so the magnetic objective pulls
// towards a field half as long as the measured one. The corrected variant uses 2bx, 2bz.
//
// The filter's earth frame is North-West-Up; it starts from the first accelerometer and
// magnetometer sample (BROAD's procedure, ../shared/data/README.md) and its output is turned
// into ENU by the 90 degree rotation about up.
#include <array>

#include "common/frames.h"

namespace navbench::estimator {

struct MadgwickOptions {
  double beta = 0.12;          // gradient step gain (rad/s); BROAD's tuned value over its 39 trials
  bool corrected_field = false;  // true: reference field 2bx, 2bz as the paper has it

  template <class V> void visit(V& v) {
    v("beta", beta, "gradient step gain (rad/s); BROAD's tuned value over its 39 trials is 0.12", 0.0, 100.0);
    v("corrected_field", corrected_field, "use the reference field as the paper has it (2bx, 2bz), not the release's bx, bz");
  }
};

class MadgwickReference {
 public:
  MadgwickReference(const MadgwickOptions& options, double sample_rate_hz);
  // First sample: R = [x y z] with z = acc, x = (z x (-mag)) x z, y = z x x, taken as the
  // quaternion exactly as BROAD's procedure states it. That start is not level-with-north
  // (the field lands some 80 deg off); the filter settles from it during the trials' opening
  // rest, and this start is what reproduces the published numbers to 1e-4 deg.
  void initialise(const Vec3& f_b, const Vec3& b_b);
  void update(const Vec3& omega_b_rads, const Vec3& f_b, const Vec3& b_b);
  Quat q_nb_enu() const;  // sensor to ENU

 private:
  float beta_, inv_rate_;
  bool corrected_;
  std::array<float, 4> q_{1.0f, 0.0f, 0.0f, 0.0f};  // w x y z, sensor to North-West-Up (the release's q0..q3)
};

}  // namespace navbench::estimator

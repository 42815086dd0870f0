#pragma once
// Decides whether the magnetometer may correct the heading. The field in the levelled frame
// has a norm and a dip; while both stay near the accepted reference the field is
// undisturbed and the reference follows slowly. A field that differs but stays
// self-consistent in norm and dip while the sensor turns (a new room, a magnet fixed far
// away: a homogeneous field) becomes the new reference after a while; a magnet on the
// sensor or a moving one never is self-consistent while turning. (Disturbance rejection
// after the VQF paper, Laidig and Seel 2023, sec 3.4.)
#include "common/frames.h"
#include "estimator/attitude/butterworth_lowpass.h"

namespace navbench::estimator {

struct MagneticReferenceOptions {
  double current_tau_s = 0.05;        // low-pass of the measured norm and dip (s)
  double reference_tau_s = 20.0;      // how slowly an accepted reference follows (s)
  double norm_tolerance = 0.1;        // undisturbed: |norm - reference| below this fraction of the reference (1)
  double dip_tolerance_deg = 10.0;    // undisturbed: |dip - reference| below this (deg)
  double new_field_time_s = 20.0;     // a self-consistent field while turning this long becomes the reference (s)
  double first_field_time_s = 5.0;    // the same for the very first reference (s)
  double new_field_min_rate_dps = 20.0;  // turning at least this fast counts towards new_field_time_s (deg/s)
  double min_undisturbed_s = 0.5;     // undisturbed this long before the magnetometer is trusted again (s)

  template <class V> void visit(V& v) {
    v("current_tau_s", current_tau_s, "low-pass of the measured norm and dip (s)", 0.0, 100.0);
    v("reference_tau_s", reference_tau_s, "how slowly an accepted reference follows (s)", 0.0, 1e6);
    v("norm_tolerance", norm_tolerance, "undisturbed: |norm - reference| below this fraction of the reference (1)", 0.0, 10.0);
    v("dip_tolerance_deg", dip_tolerance_deg, "undisturbed: |dip - reference| below this (deg)", 0.0, 180.0);
    v("new_field_time_s", new_field_time_s, "a self-consistent field while turning this long becomes the reference (s)", 0.0, 1e6);
    v("first_field_time_s", first_field_time_s, "the same for the very first reference (s)", 0.0, 1e6);
    v("new_field_min_rate_dps", new_field_min_rate_dps, "turning at least this fast counts towards new_field_time_s (deg/s)", 0.0, 1e4);
    v("min_undisturbed_s", min_undisturbed_s, "undisturbed this long before the magnetometer is trusted again (s)", 0.0, 1e3);
  }
};

class MagneticReference {
 public:
  MagneticReference(const MagneticReferenceOptions& options, double dt_s);
  // field_n: the magnetometer in the levelled frame (any unit); rate_rads: |low-passed gyro|.
  void update(const Vec3& field_n, double rate_rads);
  // Starts with this field as the accepted reference (the first sample at rest).
  void accept(const Vec3& field_n);
  bool disturbed() const { return disturbed_; }
  // How far the field is from the reference, in tolerances: the larger of the norm's and the
  // dip's deviation over their tolerances (1 = on the edge).
  double deviation() const { return deviation_; }
  double reference_norm() const { return ref_norm_; }

 private:
  MagneticReferenceOptions options_;
  double dt_s_, k_ref_;
  ButterworthLowpass<2> current_lp_;
  double ref_norm_ = 0.0, ref_dip_ = 0.0, undisturbed_s_ = 0.0;
  double candidate_norm_ = -1.0, candidate_dip_ = 0.0, candidate_s_ = 0.0;
  bool disturbed_ = true;
  double deviation_ = 0.0;
};

}  // namespace navbench::estimator

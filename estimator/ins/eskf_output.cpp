#include "estimator/ins/eskf_output.h"

#include <cmath>

namespace navbench::estimator::ins {
namespace {

TriadCalibration triad_calibration(const TriadDatasheet& sheet, const Vec3& bias_si, const Vec3& scale_error, const ErrorCov& P,
                                   int bias_at, int scale_at) {
  TriadCalibration c;
  const double cps = sheet.counts_per_si();
  for (int i = 0; i < 3; ++i) {
    c.bias_counts[i] = sheet.zero_counts[i] + sheet.axis_sign[i] * bias_si[i] * cps;
    c.bias_sigma_counts[i] = std::sqrt(P(bias_at + i, bias_at + i)) * cps;
    c.scale_si_per_count[i] = 1.0 / (cps * (1.0 + scale_error[i]));
    c.scale_sigma_si_per_count[i] = std::sqrt(P(scale_at + i, scale_at + i)) / (cps * std::pow(1.0 + scale_error[i], 2));
  }
  c.datum = BiasDatum::kZeroInput;
  return c;
}

}  // namespace

Mat3 frame_covariance_rad2(const BoardDatasheet& sheet) {
  return Mat3::Identity() * sheet.accel.misalignment_sigma_rad * sheet.accel.misalignment_sigma_rad;
}

TrackSample causal_sample(const Epoch& e, const SampleClock& clock, const Mat3& frame_rad2) {
  // two blocks of the covariance, once an epoch: read from the packed triangle, not unpacked
  return {clock.sample_time_ns(e.sample), e.x.p_n, e.x.q_nb, e.P.block3(kP), (e.P.block3(kTh) + frame_rad2).eval()};
}

TrackSample smoothed_sample(const Epoch& e, const SmoothedEpoch& smoothed, const SampleClock& clock, const Mat3& frame_rad2) {
  const ErrorVec& d = smoothed.error;
  return {clock.sample_time_ns(e.sample), e.x.p_n + d.segment<3>(kP), (rotation_from_vector(d.segment<3>(kTh)) * e.x.q_nb).normalized(),
          smoothed.P_p, (smoothed.P_th + frame_rad2).eval()};
}

Estimate with_calibration(Estimate estimate, const Epoch& last, const BoardDatasheet& sheet) {
  const ErrorCov P = last.P.unpacked();
  estimate.calibration.accel = triad_calibration(sheet.accel, last.x.ba_b, last.x.ka_b, P, kBa, kKa);
  estimate.calibration.gyro = triad_calibration(sheet.gyro, last.x.bg_b, last.x.kg_b, P, kBg, kKg);
  return estimate;
}

}  // namespace navbench::estimator::ins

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

TrackSample corrected_sample(TimeNs t, const TraceSample& s, const ErrorVec& e, const ErrorCov& P) {
  return {t, s.p_n + e.segment<3>(kP), (rotation_from_vector(e.segment<3>(kTh)) * s.q_nb).normalized(),
          P.block<3, 3>(kP, kP), P.block<3, 3>(kTh, kTh)};
}

}  // namespace


Estimate eskf_estimate(const CausalTrace& trace, const std::vector<Epoch>& epochs, const std::vector<SmoothedEpoch>& smoothed,
                       const SampleClock& clock, const BoardDatasheet& sheet) {
  const bool with_smoother = !smoothed.empty();
  Estimate estimate;
  Track& causal = estimate.causal.emplace();
  causal.samples.reserve(trace.size());
  for (std::size_t k = 0; k < trace.size(); ++k)
    causal.samples.push_back({clock.sample_time_ns(k), trace[k].p_n, trace[k].q_nb, trace[k].P_p, trace[k].P_th});
  if (!with_smoother) return with_calibration(std::move(estimate), epochs, sheet);
  Track& smooth = estimate.smoothed.emplace();
  smooth.samples.reserve(trace.size());
  // between epochs j and j+1 the error goes from e_j (after j's updates) to e_{j+1} plus
  // the correction j+1 folded in (the error of the nominal state propagated up to it)
  std::size_t j = 0;
  for (std::size_t k = 0; k < trace.size(); ++k) {
    while (j + 1 < epochs.size() && epochs[j + 1].sample < k) ++j;
    ErrorVec e = smoothed[j].error;
    if (k != epochs[j].sample && j + 1 < epochs.size()) {
      const double a = static_cast<double>(k - epochs[j].sample) / static_cast<double>(epochs[j + 1].sample - epochs[j].sample);
      const ErrorVec end = k == epochs[j + 1].sample ? smoothed[j + 1].error : ErrorVec(smoothed[j + 1].error + epochs[j + 1].correction);
      e = (1.0 - a) * smoothed[j].error + a * end;
    }
    // the covariance of the nearer epoch: it changes little over one
    const bool nearer_next = j + 1 < epochs.size() && 2 * k > epochs[j].sample + epochs[j + 1].sample;
    smooth.samples.push_back(corrected_sample(clock.sample_time_ns(k), trace[k], e, smoothed[nearer_next ? j + 1 : j].P));
  }
  return with_calibration(std::move(estimate), epochs, sheet);
}

Estimate with_calibration(Estimate estimate, const std::vector<Epoch>& epochs, const BoardDatasheet& sheet) {
  const Epoch& last = epochs.back();
  const ErrorCov P = last.P.cast<double>();
  estimate.calibration.accel = triad_calibration(sheet.accel, last.x.ba_b, last.x.ka_b, P, kBa, kKa);
  estimate.calibration.gyro = triad_calibration(sheet.gyro, last.x.bg_b, last.x.kg_b, P, kBg, kKg);
  return estimate;
}

}  // namespace navbench::estimator::ins

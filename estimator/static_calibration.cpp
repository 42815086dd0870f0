#include "estimator/static_calibration.h"

#include "common/sample_clock.h"

#include <cmath>

#include "common/error.h"
#include "estimator/temperature_correction.h"

namespace navbench::estimator {

ChannelMean channel_mean(const BoardLog& log, LogColumn column, const TriadDatasheet* model) {
  double sum = 0, sum_sq = 0;
  long n = 0;
  for (const auto& slot : log.slots) {
    if (!slot.valid) continue;
    double v = slot.sample[column];
    if (model) v = temperature_corrected(v, slot.sample[LogColumn::kTemperature], *model);
    sum += v;
    sum_sq += v * v;
    ++n;
  }
  if (n < 2) throw SolveError("a static calibration needs at least two valid samples");
  const double mean = sum / static_cast<double>(n);
  const double variance = std::max(0.0, (sum_sq - static_cast<double>(n) * mean * mean) / static_cast<double>(n - 1));
  return {mean, std::sqrt(variance / static_cast<double>(n)), n};
}

TemperatureCoefficient temperature_coefficient(const ChannelMean& a1, const ChannelMean& t1, const ChannelMean& a2,
                                               const ChannelMean& t2, double tc) {
  const double denominator = (t1.counts - tc) * a1.counts - (t2.counts - tc) * a2.counts;
  if (std::abs(t1.counts - t2.counts) < 10.0)
    throw SolveError("the two recordings are at the same temperature: the coefficient is undetermined");
  const double c = (a2.counts - a1.counts) / denominator;
  // first-order propagation of the four means' standard errors
  const double h = 1e-6;
  auto f = [&](double x1, double y1, double x2, double y2) { return (x2 - x1) / ((y1 - tc) * x1 - (y2 - tc) * x2); };
  const double values[4] = {a1.counts, t1.counts, a2.counts, t2.counts};
  const double sigmas[4] = {a1.sigma_counts, t1.sigma_counts, a2.sigma_counts, t2.sigma_counts};
  double variance = 0;
  for (int i = 0; i < 4; ++i) {
    double up[4], down[4];
    for (int j = 0; j < 4; ++j) up[j] = down[j] = values[j];
    const double step = h * std::max(1.0, std::abs(values[i]));
    up[i] += step;
    down[i] -= step;
    const double d = (f(up[0], up[1], up[2], up[3]) - f(down[0], down[1], down[2], down[3])) / (2 * step);
    variance += d * d * sigmas[i] * sigmas[i];
  }
  return {c, std::sqrt(variance)};
}

TurnAngle gyro_turn_angle(const BoardLog& log, LogColumn gyro, double duration_s, double offset_counts, const BoardDatasheet& sheet) {
  const auto n = static_cast<double>(log.slots.size());
  if (n < 2) throw SolveError("gyro angle: the log holds fewer than two samples");
  // the seed's angle is in the sensitivity's unit (deg): counts over counts per deg/s
  const double dt = SampleClock(duration_s, log.slots.size()).dt_s(), sensitivity = sheet.gyro.counts_per_unit;
  TurnAngle out;
  double rate_sum = 0.0;        // sum of (g - offset) dt / sensitivity: the angle (deg)
  double double_sum = 0.0;      // sum over k of that: the seed's double integral (deg, mislabelled)
  double raw_weighted = 0.0;    // sum (k - i + 1) g_i, for the offset that gives 90 deg
  double previous = offset_counts;
  long k = 0;
  for (const auto& slot : log.slots) {
    const double g = slot.valid ? temperature_corrected(slot.sample[gyro], slot.sample[LogColumn::kTemperature], sheet.gyro) : previous;
    previous = g;
    ++k;
    rate_sum += (g - offset_counts) * dt / sensitivity;
    double_sum += rate_sum * dt;
    raw_weighted += g * (n - static_cast<double>(k) + 1.0);
    out.t_s.push_back(static_cast<double>(k) * dt);
    out.single_path_deg.push_back(rate_sum);
    out.seed_path_deg.push_back(double_sum);
  }
  out.single_deg = rate_sum;
  out.seed_double_deg = double_sum;
  // eq 4.23 set to 90 deg: dt^2 / s (sum (k - i + 1) g_i - N (N + 1) / 2 offset) = 90
  out.offset_for_90_counts = (raw_weighted - 90.0 * sensitivity / (dt * dt)) / (n * (n + 1) / 2.0);
  return out;
}

}  // namespace navbench::estimator

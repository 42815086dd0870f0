#include "estimator/pdr.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/error.h"
#include "common/sample_clock.h"
#include "estimator/board_readings.h"
#include "estimator/start_frame.h"

namespace navbench::estimator {

void Pdr::start(const BoardDatasheet& sheet, const SessionInfo& session) {
  sheet_ = sheet;
  session_ = session;
}

Estimate Pdr::finish() {
  if (!samples_.any_valid()) throw SolveError("pdr: the board log holds no valid sample");
  if (session_.carrier == Carrier::kWheeled) throw SolveError("pdr counts steps: recording.json says the board rides on wheels");
  const auto& rows = samples_.rows();
  const SampleClock clock(session_.duration_s, rows.size());
  const std::size_t static_n = static_start_samples(rows.size(), session_.duration_s, options_.static_start_s, "pdr");
  const BoardReadings readings(sheet_, static_gyro_zero(sheet_, rows, static_n));
  std::vector<Vec3> f(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) f[k] = readings.f_b(rows[k]);
  // |f| against what this board reads at rest (its zeros and scales are the datasheet's, not the truth)
  double rest_norm = 0.0;
  for (std::size_t k = 0; k < static_n; ++k) rest_norm += f[k].norm() / static_cast<double>(static_n);
  const std::vector<ins::Step> steps = ins::detect_steps(f, clock.dt_s(), rest_norm, options_.steps);

  // the orientation filter's north is magnetic north; the model's field direction turns it
  const Quat q_declination(Eigen::AngleAxisd(field_direction_enu_rad(session_) - std::numbers::pi / 2, Vec3::UnitZ()));
  AttitudeCore attitude(options_.attitude, clock.dt_s());
  const auto first_known = std::min_element(references_.begin(), references_.end(), [](const auto& a, const auto& b) { return a.t_ns < b.t_ns; });
  Vec3 p_n = first_known != references_.end() ? first_known->p_n : Vec3::Zero();
  Estimate estimate;
  Track& track = estimate.causal.emplace();
  track.samples.reserve(rows.size());
  std::size_t next_step = 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const Vec3 b = readings.b_b(rows[k]);
    attitude.update(readings.omega_b(rows[k]), f[k], &b, clock.dt_s());
    const Quat q_nb = (q_declination * attitude.q_nb()).normalized();
    for (; next_step < steps.size() && steps[next_step].sample <= k; ++next_step) {
      Vec3 forward = q_nb * Vec3::UnitX();
      forward.z() = 0.0;
      if (forward.norm() > 1e-6) p_n += options_.step_length_m * forward.normalized();
    }
    track.samples.push_back({clock.sample_time_ns(k), p_n, q_nb});
  }
  return estimate;
}

}  // namespace navbench::estimator

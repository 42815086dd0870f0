#include "bench/metrics.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace navbench::bench {

PositionErrors position_errors(const Track& track, const Truth& truth) {
  PositionErrors out;
  for (const auto& s : track.samples) {
    out.t_ns.push_back(s.t_ns);
    out.error_m.push_back((s.p_n - interpolate_truth(truth, s.t_ns).p_n).norm());
  }
  return out;
}

Metrics position_metrics(const Track& track, const Truth& truth) {
  if (track.samples.empty()) throw InputError("estimate holds no track samples");
  const PositionErrors e = position_errors(track, truth);
  double sum_sq = 0.0, max_error = 0.0;
  for (double v : e.error_m) {
    sum_sq += v * v;
    max_error = std::max(max_error, v);
  }
  double excursion = 0.0;
  for (const auto& s : track.samples) excursion = std::max(excursion, std::abs(s.p_n.x() - track.samples.front().p_n.x()));
  double truth_excursion = 0.0;
  for (const auto& s : truth.samples)
    truth_excursion = std::max(truth_excursion, std::abs(s.p_n.x() - truth.samples.front().p_n.x()));
  return {{"ate_rmse_m", std::sqrt(sum_sq / static_cast<double>(e.error_m.size()))},
          {"max_error_m", max_error},
          {"final_error_m", e.error_m.back()},
          {"max_excursion_x_m", excursion},
          {"truth_max_excursion_x_m", truth_excursion}};
}

}  // namespace navbench::bench

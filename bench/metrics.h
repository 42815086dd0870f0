#pragma once
// Metrics, defined once. Position error e(t) = |p_est(t) - p_true(t)| in the local ENU
// frame, with no alignment (the fixes give the frame); truth is interpolated at the
// estimate's times (cubic Hermite on the 100 Hz truth).
#include <string>
#include <utility>
#include <vector>

#include "common/track.h"
#include "common/truth.h"

namespace navbench::bench {

// Metrics of one run, in a fixed order; names carry their unit.
using Metrics = std::vector<std::pair<std::string, double>>;

struct PositionErrors {
  std::vector<TimeNs> t_ns;
  std::vector<double> error_m;
};

PositionErrors position_errors(const Track& track, const Truth& truth);

// ate_rmse_m, max_error_m, final_error_m, max_excursion_x_m (largest |x - x_start| of the
// estimate: the seed reports about 30 m for its 10 m walk), truth_max_excursion_x_m.
Metrics position_metrics(const Track& track, const Truth& truth);

}  // namespace navbench::bench

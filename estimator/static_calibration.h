#pragma once
// The seed's chapter-4 calibrations on board logs, and its gyro angle computation.
//  - static offsets (Table 4.6): the mean of each channel over a recording at rest, with the
//    standard error of the mean;
//  - temperature coefficient (eq 4.8-4.11, 4.19-4.20): two recordings at rest at two
//    temperatures, the same power-up (the board carried outdoors running):
//    c (T1 - Tc) a1 + a1 = c (T2 - Tc) a2 + a2  =>  c = (a2 - a1) / ((T1 - Tc) a1 - (T2 - Tc) a2);
//  - gyro angle by single integration of the rate (correct), and by the seed's double
//    integration (eq 4.23/4.24, the rate taken for an angular acceleration), with the
//    offset that would have made the seed's result 90 deg (Table 4.8).
#include <vector>

#include "common/board_datasheet.h"
#include "common/board_log.h"

namespace navbench::estimator {

struct ChannelMean {
  double counts = 0.0;        // mean (counts)
  double sigma_counts = 0.0;  // standard error of the mean (counts)
  long samples = 0;
};

// Mean of one log column over the valid slots (optionally temperature-corrected with `sheet`).
ChannelMean channel_mean(const BoardLog& log, LogColumn column, const TriadDatasheet* temperature_model = nullptr);

struct TemperatureCoefficient {
  double per_count = 0.0;  // c of eq 4.7 (1/count)
  double sigma = 0.0;      // from the means' standard errors (1/count)
};
TemperatureCoefficient temperature_coefficient(const ChannelMean& a1, const ChannelMean& t1, const ChannelMean& a2,
                                               const ChannelMean& t2, double t_cal_counts);

struct TurnAngle {
  double single_deg = 0.0;         // sum of (g - offset) / sensitivity * dt
  double seed_double_deg = 0.0;    // eq 4.24 with the sensitivity: dt^2 sum (k - i + 1) (g_i - offset) / sensitivity
  double offset_for_90_counts = 0.0;  // offset that makes the seed's double integration 90 deg (Table 4.8)
  std::vector<double> t_s, single_path_deg, seed_path_deg;
};
// `duration_s` over the log's slots gives dt, as the seed's importer did.
TurnAngle gyro_turn_angle(const BoardLog& log, LogColumn gyro, double duration_s, double offset_counts, const BoardDatasheet& sheet);

}  // namespace navbench::estimator

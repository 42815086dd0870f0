#pragma once
// The seed's temperature correction (eq 4.7 / 4.12, eq 4.18): corrected = (1 + c (T - T_cal)) raw,
// with T the raw temperature reading in counts. It scales the whole raw count, offset included.
#include "common/board_datasheet.h"

namespace navbench::estimator {

inline double temperature_corrected(double raw_counts, double temperature_counts, const TriadDatasheet& sheet) {
  return (1.0 + sheet.temp_coeff_per_count * (temperature_counts - sheet.temp_cal_counts)) * raw_counts;
}

}  // namespace navbench::estimator

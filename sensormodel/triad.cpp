#include "sensormodel/triad.h"

namespace navbench::sensormodel {

Triad::Triad(const TriadDatasheet& sheet, const TriadErrors& errors, RandomStream& turn_on, RandomStream& scale)
    : temp_coeff_per_count_(sheet.temp_coeff_per_count), temp_cal_counts_(sheet.temp_cal_counts) {
  for (int i = 0; i < 3; ++i) {
    truth_.zero_counts[i] = sheet.zero_counts[i] + errors.turn_on_bias_sigma_counts * turn_on.normal();
    truth_.counts_per_unit[i] =
        sheet.axis_sign[i] * sheet.counts_per_unit * (1.0 + errors.scale_error_sigma * scale.normal());
  }
  truth_.noise_sigma_counts = errors.noise_sigma_counts;
}

Vec3 Triad::counts(const Vec3& input, double temperature_counts, RandomStream& noise) const {
  // eq 4.7 corrects a raw reading by (1 + c (T - T_cal)); the sensor produces its inverse
  const double temperature_gain = 1.0 / (1.0 + temp_coeff_per_count_ * (temperature_counts - temp_cal_counts_));
  Vec3 out;
  for (int i = 0; i < 3; ++i) {
    const double corrected = truth_.zero_counts[i] + truth_.counts_per_unit[i] * input[i] +
                             truth_.noise_sigma_counts * noise.normal();
    out[i] = corrected * temperature_gain;
  }
  return out;
}

}  // namespace navbench::sensormodel

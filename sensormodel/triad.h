#pragma once
// One analog sensor triad as the board really is: realised zero offsets and sensitivities
// (nominal plus this power-up's errors) and white noise, read through the seed's
// multiplicative temperature model (eq 4.7, inverted) into ADC codes.
#include "common/board_datasheet.h"
#include "common/random_stream.h"
#include "sensormodel/board_preset.h"

namespace navbench::sensormodel {

struct TriadTruth {
  Vec3 zero_counts = Vec3::Zero();      // realised output at zero input (counts)
  Vec3 counts_per_unit = Vec3::Zero();  // realised signed sensitivity (counts per unit)
  double noise_sigma_counts = 0.0;      // white noise (counts)
};

class Triad {
 public:
  // Draws this power-up's errors from `turn_on` (offsets) and `scale` (sensitivities).
  Triad(const TriadDatasheet& sheet, const TriadErrors& errors, RandomStream& turn_on, RandomStream& scale);

  // Real-valued counts for an input (unit of the sensor) at a raw temperature reading,
  // before quantisation. Noise is drawn from `noise`.
  Vec3 counts(const Vec3& input, double temperature_counts, RandomStream& noise) const;

  const TriadTruth& truth() const { return truth_; }

 private:
  TriadTruth truth_;
  double temp_coeff_per_count_;
  double temp_cal_counts_;
};

}  // namespace navbench::sensormodel

#pragma once
// One sensor triad as the board really is: realised zero offsets and sensitivities (nominal
// plus this power-up's errors), axis misalignment and cross-axis coupling, soft and hard iron
// (magnetometer), g-sensitivity (gyro), quadratic nonlinearity, a first-order bandwidth,
// bias processes (white noise from a density, flicker bias instability, random walk),
// linear temperature coefficients and white count noise, read through the seed's
// multiplicative temperature model (eq 4.7, inverted) into ADC codes (real-valued here;
// the board quantises and clips).
//
// Flicker bias is the sum of seven Gauss-Markov processes one decade apart (0.1 s to
// 1e5 s) with equal variance: their Allan deviations add to a floor flat within 2 % from
// 1 s to 1e4 s, at 0.775 sigma; sigma = 0.664 B / 0.775 puts the floor at 0.664 B, the
// flicker level of IEEE Std 952.
#include <array>
#include <string>

#include "common/board_datasheet.h"
#include "common/random_stream.h"
#include "sensormodel/board_preset.h"

namespace navbench::sensormodel {

struct TriadTruth {
  Vec3 zero_counts = Vec3::Zero();      // realised output at zero input (counts)
  Vec3 counts_per_unit = Vec3::Zero();  // realised signed sensitivity (counts per unit)
  double noise_sigma_counts = 0.0;      // white noise (counts)
  Mat3 misalignment = Mat3::Identity(); // axis misalignment, I + off-diagonal terms (1)
  Mat3 soft_iron = Mat3::Identity();    // magnetometer soft iron, symmetric (1)
  Mat3 input_matrix = Mat3::Identity(); // misalignment x soft iron: sensed = M input (1)
  Vec3 input_offset = Vec3::Zero();     // hard iron (input units)
  Mat3 g_sensitivity = Mat3::Zero();    // gyro: added rate per specific force (deg/s per g)
  Vec3 nonlinearity = Vec3::Zero();     // k2: v + k2 v^2 (1 / input unit)
  Vec3 bias_temp_coeff = Vec3::Zero();  // (input units per degC)
  Vec3 scale_temp_coeff = Vec3::Zero(); // (1 per degC)
  Vec3 temp_coeff_per_count = Vec3::Zero();  // realised eq 4.7 coefficient per axis (1 per temperature count)
  double noise_density = 0.0, bias_instability = 0.0, random_walk = 0.0, bandwidth_hz = 0.0;  // as configured
};

// What a triad senses in one sample.
struct TriadInput {
  Vec3 value = Vec3::Zero();           // the true input (input units)
  Vec3 specific_force_g = Vec3::Zero();  // for the gyro's g-sensitivity (g)
  double temperature_counts = 0.0;     // raw temperature reading, for eq 4.7 (counts)
  double temperature_degC = 25.0;      // board temperature, for the linear coefficients (degC)
};

class Triad {
 public:
  // Draws the board's manufacturing errors (sensitivities, misalignment, iron, temperature
  // coefficients) from streams "<name>.<source>" of the unit's seed, and this power-up's
  // turn-on bias and the bias processes from the recording's seed; dt_s is the sample period.
  Triad(const TriadDatasheet& sheet, const TriadErrors& errors, const RecordingSeeds& seeds, const std::string& name, double dt_s);

  // Real-valued counts for one sample, before quantisation. White count noise from `noise`.
  Vec3 counts(const TriadInput& in, RandomStream& noise);

  const TriadTruth& truth() const { return truth_; }

 private:
  static constexpr int kFlickerTerms = 7;
  Vec3 bias(double temperature_degC);  // input units
  TriadTruth truth_;
  double temp_cal_counts_, temp_ref_degC_, dt_s_;
  RandomStream density_, flicker_, walk_;
  std::array<Vec3, kFlickerTerms> flicker_state_{};
  std::array<double, kFlickerTerms> flicker_phi_{}, flicker_drive_{};
  Vec3 walk_state_ = Vec3::Zero();
  Vec3 filtered_ = Vec3::Zero();
  bool have_filtered_ = false;
  double filter_alpha_ = 1.0;
};

}  // namespace navbench::sensormodel

#include "sensormodel/triad.h"

#include <cmath>
#include <numbers>

namespace navbench::sensormodel {
namespace {

constexpr double kFlickerSigmaPerB = 0.664 / 0.775;  // see triad.h

Vec3 normal3(RandomStream& rng) { return {rng.normal(), rng.normal(), rng.normal()}; }

// I + E with E's elements drawn N(0, sigma); symmetric when asked (soft iron).
Mat3 perturbed_identity(RandomStream& rng, double sigma, bool symmetric, bool off_diagonal_only) {
  Mat3 m = Mat3::Identity();
  if (sigma <= 0) return m;
  for (int r = 0; r < 3; ++r)
    for (int c = symmetric ? r : 0; c < 3; ++c) {
      if (off_diagonal_only && r == c) continue;
      const double e = sigma * rng.normal();
      m(r, c) += e;
      if (symmetric && r != c) m(c, r) += e;
    }
  return m;
}

}  // namespace

Triad::Triad(const TriadDatasheet& sheet, const TriadErrors& errors, const RecordingSeeds& seeds, const std::string& name, double dt_s)
    : temp_cal_counts_(sheet.temp_cal_counts),
      temp_ref_degC_(errors.temp_ref_degC),
      dt_s_(dt_s),
      density_(seeds.recording, name + ".noise_density"),
      flicker_(seeds.recording, name + ".bias_instability"),
      walk_(seeds.recording, name + ".random_walk") {
  // each error from its own stream (NAME.misalignment, NAME.soft_iron, ...), so that enabling
  // one term leaves every other term's draws as they were; manufacturing errors from the
  // unit's seed, what changes at each power-up from the recording's
  auto unit = [&](const char* term) { return RandomStream(seeds.unit, name + "." + term); };
  RandomStream turn_on(seeds.recording, name + ".turn_on_bias"), scale = unit("scale_error");
  for (int i = 0; i < 3; ++i) {
    truth_.zero_counts[i] = sheet.zero_counts[i] + errors.turn_on_bias_sigma_counts * turn_on.normal();
    truth_.counts_per_unit[i] = sheet.axis_sign[i] * sheet.counts_per_unit * (1.0 + errors.scale_error_sigma * scale.normal());
  }
  RandomStream misalignment = unit("misalignment"), soft_iron = unit("soft_iron"), hard_iron = unit("hard_iron"),
               g_sensitivity = unit("g_sensitivity"), nonlinearity = unit("nonlinearity"), bias_temp = unit("bias_temp_coeff"),
               scale_temp = unit("scale_temp_coeff"), temp_coeff = unit("temp_coeff_per_count");
  // the eq 4.7 coefficient of this board, drawn around the datasheet's (which estimators get)
  truth_.temp_coeff_per_count = Vec3::Constant(sheet.temp_coeff_per_count);
  if (errors.temp_coeff_rel_sigma > 0)
    truth_.temp_coeff_per_count = sheet.temp_coeff_per_count * (Vec3::Ones() + errors.temp_coeff_rel_sigma * normal3(temp_coeff));
  truth_.noise_sigma_counts = errors.noise_sigma_counts;
  truth_.misalignment = perturbed_identity(misalignment, errors.misalignment_sigma_rad, false, true);
  truth_.soft_iron = perturbed_identity(soft_iron, errors.soft_iron_sigma, true, false);
  truth_.input_matrix = truth_.misalignment * truth_.soft_iron;
  if (errors.hard_iron_sigma > 0) truth_.input_offset = errors.hard_iron_sigma * normal3(hard_iron);
  if (errors.g_sensitivity > 0)
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) truth_.g_sensitivity(r, c) = errors.g_sensitivity * g_sensitivity.normal();
  if (errors.nonlinearity_rel > 0 && sheet.range > 0) truth_.nonlinearity = errors.nonlinearity_rel / sheet.range * normal3(nonlinearity);
  if (errors.bias_temp_coeff > 0) truth_.bias_temp_coeff = errors.bias_temp_coeff * normal3(bias_temp);
  truth_.scale_temp_coeff = Vec3::Constant(errors.scale_temp_coeff_mean);
  if (errors.scale_temp_coeff > 0) truth_.scale_temp_coeff += errors.scale_temp_coeff * normal3(scale_temp);
  truth_.noise_density = errors.noise_density;
  truth_.bias_instability = errors.bias_instability;
  truth_.random_walk = errors.random_walk;
  truth_.bandwidth_hz = errors.bandwidth_hz;
  if (errors.bandwidth_hz > 0) filter_alpha_ = 1.0 - std::exp(-2.0 * std::numbers::pi * errors.bandwidth_hz * dt_s);
  // flicker: stationary Gauss-Markov processes, T = 0.1 s ... 1e5 s, started in equilibrium
  const double sigma = kFlickerSigmaPerB * errors.bias_instability;
  for (int k = 0; k < kFlickerTerms; ++k) {
    const double T = 0.1 * std::pow(10.0, k);
    flicker_phi_[k] = std::exp(-dt_s / T);
    flicker_drive_[k] = sigma * std::sqrt(1.0 - flicker_phi_[k] * flicker_phi_[k]);
    if (sigma > 0) flicker_state_[k] = sigma * normal3(flicker_);
  }
}

Vec3 Triad::bias(double temperature_degC) {
  Vec3 b = truth_.bias_temp_coeff * (temperature_degC - temp_ref_degC_);
  if (truth_.noise_density > 0) b += truth_.noise_density / std::sqrt(dt_s_) * normal3(density_);
  if (truth_.bias_instability > 0)
    for (int k = 0; k < kFlickerTerms; ++k) {
      flicker_state_[k] = flicker_phi_[k] * flicker_state_[k] + flicker_drive_[k] * normal3(flicker_);
      b += flicker_state_[k];
    }
  if (truth_.random_walk > 0) {
    walk_state_ += truth_.random_walk * std::sqrt(dt_s_) * normal3(walk_);
    b += walk_state_;
  }
  return b;
}

Vec3 Triad::counts(const TriadInput& in, RandomStream& noise) {
  // the sensor's own bandwidth acts on what it senses
  if (!have_filtered_ || filter_alpha_ >= 1.0)
    filtered_ = in.value;
  else
    filtered_ += filter_alpha_ * (in.value - filtered_);
  have_filtered_ = true;
  Vec3 v = truth_.input_matrix * filtered_ + truth_.input_offset + truth_.g_sensitivity * in.specific_force_g;
  v += truth_.nonlinearity.cwiseProduct(v.cwiseAbs2());
  v += bias(in.temperature_degC);
  // eq 4.7 corrects a raw reading by (1 + c (T - T_cal)); the sensor produces its inverse
  Vec3 out;
  for (int i = 0; i < 3; ++i) {
    const double temperature_gain = 1.0 / (1.0 + truth_.temp_coeff_per_count[i] * (in.temperature_counts - temp_cal_counts_));
    const double sensitivity = truth_.counts_per_unit[i] * (1.0 + truth_.scale_temp_coeff[i] * (in.temperature_degC - temp_ref_degC_));
    const double counts = truth_.zero_counts[i] + sensitivity * v[i] + truth_.noise_sigma_counts * noise.normal();
    out[i] = counts * temperature_gain;
  }
  return out;
}

}  // namespace navbench::sensormodel

// The triad's error terms draw from one named stream each: switching one term off (or on)
// leaves every other term's realised value as it was.
#include "sensormodel/triad.h"

#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/random_stream.h"

namespace navbench::sensormodel {
namespace {

TriadErrors every_term() {
  TriadErrors e;
  e.turn_on_bias_sigma_counts = 3.0;
  e.scale_error_sigma = 0.02;
  e.misalignment_sigma_rad = 0.005;
  e.soft_iron_sigma = 0.03;
  e.hard_iron_sigma = 2.0;
  e.g_sensitivity = 0.1;
  e.nonlinearity_rel = 0.002;
  e.bias_temp_coeff = 0.01;
  e.scale_temp_coeff = 1e-4;
  e.temp_coeff_rel_sigma = 0.2;
  return e;
}

TriadTruth draw(const TriadErrors& errors, std::uint64_t seed) {
  TriadDatasheet sheet;
  sheet.counts_per_unit = 140;
  sheet.range = 5;
  sheet.temp_coeff_per_count = 2e-5;
  return Triad(sheet, errors, {seed, seed}, "t", 0.01).truth();
}

// Every term's realised value, by name.
std::vector<std::pair<std::string, std::function<bool(const TriadTruth&, const TriadTruth&)>>> terms() {
  return {{"turn_on_bias", [](const TriadTruth& a, const TriadTruth& b) { return a.zero_counts == b.zero_counts; }},
          {"scale_error", [](const TriadTruth& a, const TriadTruth& b) { return a.counts_per_unit == b.counts_per_unit; }},
          {"misalignment", [](const TriadTruth& a, const TriadTruth& b) { return a.misalignment == b.misalignment; }},
          {"soft_iron", [](const TriadTruth& a, const TriadTruth& b) { return a.soft_iron == b.soft_iron; }},
          {"hard_iron", [](const TriadTruth& a, const TriadTruth& b) { return a.input_offset == b.input_offset; }},
          {"g_sensitivity", [](const TriadTruth& a, const TriadTruth& b) { return a.g_sensitivity == b.g_sensitivity; }},
          {"nonlinearity", [](const TriadTruth& a, const TriadTruth& b) { return a.nonlinearity == b.nonlinearity; }},
          {"bias_temp_coeff", [](const TriadTruth& a, const TriadTruth& b) { return a.bias_temp_coeff == b.bias_temp_coeff; }},
          {"scale_temp_coeff", [](const TriadTruth& a, const TriadTruth& b) { return a.scale_temp_coeff == b.scale_temp_coeff; }},
          {"temp_coeff_per_count", [](const TriadTruth& a, const TriadTruth& b) { return a.temp_coeff_per_count == b.temp_coeff_per_count; }}};
}

void switch_off(TriadErrors& e, const std::string& term) {
  if (term == "turn_on_bias") e.turn_on_bias_sigma_counts = 0;
  if (term == "scale_error") e.scale_error_sigma = 0;
  if (term == "misalignment") e.misalignment_sigma_rad = 0;
  if (term == "soft_iron") e.soft_iron_sigma = 0;
  if (term == "hard_iron") e.hard_iron_sigma = 0;
  if (term == "g_sensitivity") e.g_sensitivity = 0;
  if (term == "nonlinearity") e.nonlinearity_rel = 0;
  if (term == "bias_temp_coeff") e.bias_temp_coeff = 0;
  if (term == "scale_temp_coeff") e.scale_temp_coeff = 0;
  if (term == "temp_coeff_per_count") e.temp_coeff_rel_sigma = 0;
}

TEST(Triad, SwitchingOneTermOffLeavesEveryOtherTermsDraws) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const TriadTruth all = draw(every_term(), seed);
    for (const auto& [off, off_equal] : terms()) {
      TriadErrors errors = every_term();
      switch_off(errors, off);
      const TriadTruth without = draw(errors, seed);
      EXPECT_FALSE(off_equal(all, without)) << off << " was switched off but did not change";
      for (const auto& [other, equal] : terms())
        if (other != off) {
          EXPECT_TRUE(equal(all, without)) << "switching off " << off << " changed " << other << " (seed " << seed << ")";
        }
    }
    EXPECT_EQ(all.input_matrix, all.misalignment * all.soft_iron);
  }
}

// One board unit, two power-ups: the manufacturing errors stay, the turn-on bias moves; a
// second unit is another board.
TEST(Triad, OneUnitKeepsItsManufacturingErrorsAndDrawsItsTurnOnBiasAtEachPowerUp) {
  TriadDatasheet sheet;
  sheet.counts_per_unit = 140;
  sheet.range = 5;
  sheet.temp_coeff_per_count = 2e-5;
  const TriadErrors errors = every_term();
  const RecordingSeeds first = recording_seeds("gyro_static_calibration", "lab-board", 4);
  const RecordingSeeds second = recording_seeds("gyro_turn_20s", "lab-board", 4);
  const RecordingSeeds other_unit = recording_seeds("gyro_turn_20s", "other-board", 4);
  const TriadTruth a = Triad(sheet, errors, first, "t", 0.01).truth();
  const TriadTruth b = Triad(sheet, errors, second, "t", 0.01).truth();
  const TriadTruth c = Triad(sheet, errors, other_unit, "t", 0.01).truth();
  for (const auto& [term, equal] : terms()) {
    if (term == "turn_on_bias") {
      EXPECT_FALSE(equal(a, b)) << "the turn-on bias did not move between power-ups";
      EXPECT_EQ(b.zero_counts, c.zero_counts) << "the turn-on bias belongs to the recording, whichever board";
    } else {
      EXPECT_TRUE(equal(a, b)) << term << " changed between two recordings of one unit";
      EXPECT_FALSE(equal(b, c)) << term << " is the same on two units";
    }
  }
  // without a unit, each recording has a board of its own
  const TriadTruth own_a = Triad(sheet, errors, recording_seeds("walk_rectangle", "", 4), "t", 0.01).truth();
  const TriadTruth own_b = Triad(sheet, errors, recording_seeds("walk_circle", "", 4), "t", 0.01).truth();
  EXPECT_NE(own_a.counts_per_unit, own_b.counts_per_unit);
}

}  // namespace
}  // namespace navbench::sensormodel

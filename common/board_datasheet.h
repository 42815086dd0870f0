#pragma once
// A board's nominal description: what its datasheets and the seed's published calibration
// say. This is all an estimator knows about the hardware; the true, realised errors stay
// in the sensor model and the answer key. Vectors are in board-axis order (x, y, z).
#include <filesystem>
#include <string>

#include "common/frames.h"

namespace navbench {

struct AdcDatasheet {
  int bits = 12;               // resolution (bit)
  double full_scale_V = 2.5;   // input range 0..full_scale (V)
  template <class V> void visit(V& v) {
    v("bits", bits, "ADC resolution (bit)", 8, 24);
    v("full_scale_V", full_scale_V, "ADC input range 0..full_scale (V)", 0.1, 10.0);
  }
  double volts_per_count() const { return full_scale_V / static_cast<double>(1 << bits); }
  int max_code() const { return (1 << bits) - 1; }
};

// AD22103 ratiometric temperature sensor (BOARD.md sec 2, eq 4.1-4.3).
struct TemperatureSensorDatasheet {
  double supply_V = 2.597;          // Vs at the sensor (V), Table 4.1
  double ground_offset_V = 0.613;   // ADC reads Vout + this (V), Table 4.1
  double offset_V = 0.25;           // Vout at 0 degC for Vs = 3.3 V (V), eq 4.1
  double slope_V_per_degC = 0.028;  // for Vs = 3.3 V (V/degC), eq 4.1
  double reference_supply_V = 3.3;  // supply the two values above refer to (V)
  template <class V> void visit(V& v) {
    v("supply_V", supply_V, "sensor supply Vs (V)", 0.0, 10.0);
    v("ground_offset_V", ground_offset_V, "ADC reading of the sensor ground (V)", -5.0, 5.0);
    v("offset_V", offset_V, "output at 0 degC for the reference supply (V)", -5.0, 5.0);
    v("slope_V_per_degC", slope_V_per_degC, "output slope for the reference supply (V/degC)", 0.0, 1.0);
    v("reference_supply_V", reference_supply_V, "supply the offset and slope refer to (V)", 0.1, 10.0);
  }
};

constexpr double kStandardGravity_mps2 = 9.80665;

// An analog inertial or magnetic triad read through the ADC.
// counts = zero_counts + axis_sign * sensitivity * value, then the seed's temperature model.
// to_unit / to_si are the one conversion of counts into the sensitivity's unit and into SI
// through the nominal zero, polarity and sensitivity; every reader of the log uses them.
struct TriadDatasheet {
  Vec3 zero_counts = Vec3::Constant(2048);  // output at zero input (counts)
  double counts_per_unit = 1.0;             // nominal sensitivity (counts per unit, see sensor)
  Vec3 axis_sign = Vec3::Ones();            // +1/-1: wiring polarity of each axis
  double temp_coeff_per_count = 0.0;        // seed eq 4.7: a_corr = (1 + c (T - T_cal)) a (1/count)
  double temp_cal_counts = 0.0;             // T_cal of eq 4.7, raw temperature counts
  double range = 1e9;                       // measurement range +- (unit of the sensor)
  // how well the user knows the zero above, 1 sigma (counts): a zero calibrated on the board
  // is good to its calibration, a part's nominal zero to the datasheet's offset spread; 0 = not stated
  double zero_sigma_counts = 0.0;
  // how far the triad's axes may sit off the board's, 1 sigma (rad): the datasheet's cross-axis
  // sensitivity; 0 = not stated. No measurement on a board that is not turned over sees it.
  double misalignment_sigma_rad = 0.0;
  // how well the user knows the sensitivity above, 1 sigma relative (1): the datasheet's
  // tolerance, or a rough derivation's uncertainty; 0 = not stated
  double scale_sigma = 0.0;
  // the SI value of one unit of the sensitivity: 9.80665 m/s^2 (g), pi/180 rad/s (deg/s),
  // 1 uT (uT); not in the file: BoardDatasheet sets it per triad
  double si_per_unit = 1.0;

  double to_unit(double counts, int axis) const {
    return (counts - zero_counts[axis]) * axis_sign[axis] / counts_per_unit;
  }
  double to_si(double counts, int axis) const { return to_unit(counts, axis) * si_per_unit; }
  // counts per SI unit (counts per m/s^2, per rad/s, per uT)
  double counts_per_si() const { return counts_per_unit / si_per_unit; }
  // zero_sigma_counts in SI (m/s^2, rad/s, uT); 0 = not stated
  double zero_sigma_si() const { return zero_sigma_counts / counts_per_si(); }
  // SI values of three counts relative to `zero` (the nominal zero, or one measured at rest)
  Vec3 to_si(const Vec3& counts, const Vec3& zero) const { return (counts - zero).cwiseProduct(axis_sign) / counts_per_si(); }
  Vec3 to_si(const Vec3& counts) const { return to_si(counts, zero_counts); }
  template <class V> void visit(V& v) {
    v("zero_counts", zero_counts, "output at zero input, x y z (counts)");
    v("counts_per_unit", counts_per_unit, "nominal sensitivity (counts per g, deg/s or uT)", 1e-9, 1e9);
    v("axis_sign", axis_sign, "wiring polarity of each axis (+1 or -1)");
    v("temp_coeff_per_count", temp_coeff_per_count, "seed eq 4.7 temperature coefficient (1/count)");
    v("temp_cal_counts", temp_cal_counts, "seed eq 4.7 calibration temperature (counts)");
    v("range", range, "measurement range +- (g, deg/s or uT)", 0.0, 1e9);
    v("zero_sigma_counts", zero_sigma_counts, "how well the zero is known, 1 sigma (counts); 0 = not stated", 0.0, 1e9);
    v("scale_sigma", scale_sigma, "how well the sensitivity is known, 1 sigma relative (1); 0 = not stated", 0.0, 1.0);
    v("misalignment_sigma_rad", misalignment_sigma_rad, "the axes' misalignment to the board's, 1 sigma (rad): the cross-axis sensitivity; 0 = not stated", 0.0, 1.0);
  }
};

struct BoardDatasheet {
  std::string name;
  double sample_rate_hz = 74.4;  // nominal sample rate (Hz)
  AdcDatasheet adc;
  TemperatureSensorDatasheet temperature;
  TriadDatasheet accel = in_unit(kStandardGravity_mps2);  // counts_per_unit in counts per standard g
  TriadDatasheet gyro = in_unit(0.017453292519943295);   // counts_per_unit in counts per deg/s (pi / 180 rad/s)
  TriadDatasheet mag = in_unit(1.0);                     // counts_per_unit in counts per uT
  template <class V> void visit(V& v) {
    v("sample_rate_hz", sample_rate_hz, "nominal sample rate (Hz)", 0.1, 1e5);
    v("adc", adc, "analog-to-digital converter");
    v("temperature", temperature, "temperature sensor (AD22103 model)");
    v("accel", accel, "accelerometer triad; sensitivity in counts per g");
    v("gyro", gyro, "rate gyro triad; sensitivity in counts per deg/s");
    v("mag", mag, "magnetometer triad; sensitivity in counts per uT");
  }

  // AD22103 (eq 4.1, 4.3): temperature counts <-> degC.
  double temperature_counts_to_degC(double counts) const;
  double degC_to_temperature_counts(double degC) const;
  // Accelerometer sensitivity in counts per m/s^2.
  double accel_counts_per_mps2() const { return accel.counts_per_si(); }
  // Gyro sensitivity in counts per rad/s.
  double gyro_counts_per_rads() const { return gyro.counts_per_si(); }

 private:
  static TriadDatasheet in_unit(double si_per_unit) {
    TriadDatasheet t;
    t.si_per_unit = si_per_unit;
    return t;
  }
};

// Reads the `datasheet` section of a board preset file (sensormodel/boards/NAME.yaml).
BoardDatasheet load_board_datasheet(const std::filesystem::path& preset_file);
// By preset name, from the shipped presets.
BoardDatasheet load_board_datasheet_by_name(const std::string& name);
std::filesystem::path board_preset_path(const std::string& name);
// The same, or InputError "unknown board preset" when no such file is shipped.
std::filesystem::path existing_board_preset_path(const std::string& name);

}  // namespace navbench

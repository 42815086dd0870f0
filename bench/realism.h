#pragma once
// How untidy a recording is, beside real data and published ranges (issue 15): the gait's
// cadence, vertical acceleration peaks and harmonic content, the stair step rate, the
// stationary fraction, the magnetic field's spread along the path, and the noise correlation
// between two recordings. Read from a simulation folder (recording/ and answer/): the
// accelerometer through the datasheet (imu.csv, what a user sees), the answer key for what
// only the world knows (where the board stood or climbed, the field at the board).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace navbench::bench {

struct RealismStats {
  double duration_s = 0.0;
  double stationary_fraction = 0.0;        // of the samples, where the answer says the carrier stands (1)
  double cadence_hz = 0.0;                 // step frequency of |f| on level ground while moving (Hz); 0: not measured
  double fundamental_share = 0.0;          // of |f|'s power 0.3-20 Hz, within 12 % of the cadence (1)
  double harmonic_share = 0.0;             // at twice and three times the cadence (1)
  double above_5hz_share = 0.0;            // above 5 Hz (1)
  double kurtosis = 0.0;                   // of |f| while moving on level ground (1; a sine's is 1.5)
  double flight_fraction = 0.0;            // of the time moving on level ground with |f| below 0.3 g: a runner's flight (1)
  double peak_g = 0.0;                     // median over steps of the largest |f| per step (g)
  double stair_step_rate_hz = 0.0;         // step frequency of |f| on flights (Hz); 0: no flights
  double stair_to_level_rms = 0.0;         // RMS of |f| - g on flights over that on level ground (1)
  double field_p1_uT = 0.0, field_p99_uT = 0.0;  // 1st and 99th percentile of |B| at the board (uT)
  double environment_std_uT = 0.0;         // per-component standard deviation of the place's own perturbation (uT)
  double level_speed_mps = 0.0;            // cruise (90th percentile) horizontal speed on level ground (m/s)
  std::optional<double> noise_correlation;  // largest |correlation| of the noise channels with another recording (1)
  long noise_samples = 0;                  // samples the correlation is over
};

RealismStats realism_stats(const std::filesystem::path& simulation_dir, const std::filesystem::path& other_dir = {});

// |B| 1st-99th percentile of each undisturbed BROAD trial found in broad_dir (uT).
struct FieldRange {
  std::string trial;
  double p1_uT = 0.0, p99_uT = 0.0;
};
std::vector<FieldRange> broad_undisturbed_field_ranges(const std::filesystem::path& broad_dir);

// The table: each statistic beside the real or published range and whether it is inside.
std::string realism_table(const RealismStats& stats, const std::vector<FieldRange>& broad, const std::string& kind);
nlohmann::ordered_json realism_json(const RealismStats& stats, const std::vector<FieldRange>& broad, const std::string& kind);

}  // namespace navbench::bench

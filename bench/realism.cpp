#include "bench/realism.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "bench/pipeline.h"
#include "bench/realdata/broad_import.h"
#include "common/board_datasheet.h"
#include "common/board_log.h"
#include "common/csv.h"
#include "common/error.h"
#include "common/imu_io.h"
#include "common/json_file.h"
#include "common/recording_io.h"
#include "common/truth_io.h"

namespace navbench::bench {
namespace {

namespace fs = std::filesystem;
constexpr double kG = 9.80665;
constexpr double kFlightSpeed_mps = 0.15;  // a vertical speed above this is a flight of stairs

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double x = q * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(x);
  const double f = x - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

// Periodogram of x (sampled at rate_hz, mean removed, zero where `use` is false) at the
// frequencies f_lo..f_hi in steps of df: plain DFT sums, by a rotating phasor.
struct Spectrum {
  std::vector<double> f_hz, power;
  double band(double lo, double hi) const {
    double s = 0;
    for (std::size_t i = 0; i < f_hz.size(); ++i)
      if (f_hz[i] >= lo && f_hz[i] <= hi) s += power[i];
    return s;
  }
  double peak(double lo, double hi) const {
    double best = 0, at = 0;
    for (std::size_t i = 0; i < f_hz.size(); ++i)
      if (f_hz[i] >= lo && f_hz[i] <= hi && power[i] > best) best = power[i], at = f_hz[i];
    return at;
  }
};

Spectrum spectrum(const std::vector<double>& x, const std::vector<bool>& use, double rate_hz, double f_lo, double f_hi, double df) {
  double mean = 0;
  long n = 0;
  for (std::size_t k = 0; k < x.size(); ++k)
    if (use[k]) mean += x[k], ++n;
  Spectrum s;
  if (n < 16) return s;
  mean /= static_cast<double>(n);
  for (double f = f_lo; f <= f_hi + 1e-9; f += df) {
    const double w = 2.0 * std::numbers::pi * f / rate_hz;
    const double c = std::cos(w), sn = std::sin(w);
    double re = 0, im = 0, pr = 1, pi = 0;  // phasor exp(-i w k)
    for (std::size_t k = 0; k < x.size(); ++k) {
      if (use[k]) re += (x[k] - mean) * pr, im += (x[k] - mean) * pi;
      const double r = pr * c + pi * sn;
      pi = pi * c - pr * sn;
      pr = r;
    }
    s.f_hz.push_back(f);
    s.power.push_back((re * re + im * im) / static_cast<double>(n));
  }
  return s;
}

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const std::size_t n = std::min(a.size(), b.size());
  if (n < 16) return 0.0;
  double ma = 0, mb = 0;
  for (std::size_t k = 0; k < n; ++k) ma += a[k], mb += b[k];
  ma /= static_cast<double>(n);
  mb /= static_cast<double>(n);
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t k = 0; k < n; ++k) {
    sab += (a[k] - ma) * (b[k] - mb);
    saa += (a[k] - ma) * (a[k] - ma);
    sbb += (b[k] - mb) * (b[k] - mb);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0.0;
}

// The noise channels of a board log: both gas sensors (white noise about a mean, nothing
// else), so a correlation between two logs is a correlation of their noise streams.
std::vector<std::vector<double>> noise_channels(const fs::path& recording_dir) {
  const SessionInfo session = read_session_info(recording_dir / "recording.json");
  const BoardLog log = read_board_log(recording_dir / "board.log", load_board_datasheet_by_name(session.board).adc.bits);
  std::vector<std::vector<double>> out(2);
  for (std::size_t k = 0; k < log.slots.size(); ++k) {
    const auto& s = log.slots[k];
    if (!s.valid) continue;
    out[0].push_back(s.sample[LogColumn::kGas1]);
    out[1].push_back(s.sample[LogColumn::kGas2]);
  }
  return out;
}

void gait_stats(const std::vector<double>& norm_g, const std::vector<bool>& level, const std::vector<bool>& flight, double rate_hz,
                RealismStats& out) {
  const Spectrum s = spectrum(norm_g, level, rate_hz, 0.3, std::min(20.0, 0.45 * rate_hz), 0.01);
  if (s.f_hz.empty()) return;
  const double f = s.peak(1.0, 3.6);
  const double total = s.band(0.3, 20.0);
  out.cadence_hz = f;
  if (total > 0 && f > 0) {
    auto around = [&](double c) { return s.band(0.88 * c, 1.12 * c); };
    out.fundamental_share = around(f) / total;
    out.harmonic_share = (around(2 * f) + around(3 * f)) / total;
    out.above_5hz_share = s.band(5.0, 20.0) / total;
  }
  // kurtosis and the per-step peaks of |f| while moving on level ground
  double m = 0, n = 0;
  for (std::size_t k = 0; k < norm_g.size(); ++k)
    if (level[k]) m += norm_g[k], n += 1;
  m /= n;
  double m2 = 0, m4 = 0, level_ss = 0;
  for (std::size_t k = 0; k < norm_g.size(); ++k)
    if (level[k]) {
      const double d = norm_g[k] - m;
      m2 += d * d, m4 += d * d * d * d;
      level_ss += (norm_g[k] - 1.0) * (norm_g[k] - 1.0);
    }
  out.kurtosis = m2 > 0 ? (m4 / n) / ((m2 / n) * (m2 / n)) : 0.0;
  double light = 0;
  for (std::size_t k = 0; k < norm_g.size(); ++k) light += level[k] && norm_g[k] < 0.3;
  out.flight_fraction = light / n;
  const auto per_step = static_cast<std::size_t>(std::max(1.0, std::round(rate_hz / f)));
  std::vector<double> peaks;
  for (std::size_t k = 0; k + per_step <= norm_g.size(); k += per_step) {
    double best = 0;
    bool all = true;
    for (std::size_t j = k; j < k + per_step; ++j) all = all && level[j], best = std::max(best, norm_g[j]);
    if (all) peaks.push_back(best);
  }
  out.peak_g = quantile(peaks, 0.5);
  // flights of stairs
  const Spectrum fs_ = spectrum(norm_g, flight, rate_hz, 0.5, 4.0, 0.01);
  if (!fs_.f_hz.empty()) {
    out.stair_step_rate_hz = fs_.peak(1.0, 3.0);
    double flight_ss = 0, nf = 0;
    for (std::size_t k = 0; k < norm_g.size(); ++k)
      if (flight[k]) flight_ss += (norm_g[k] - 1.0) * (norm_g[k] - 1.0), nf += 1;
    if (level_ss > 0) out.stair_to_level_rms = std::sqrt(flight_ss / nf) / std::sqrt(level_ss / n);
  }
}

void field_stats(const fs::path& answer_dir, RealismStats& out) {
  const auto meta = read_json_file(answer_dir / "meta.json");
  const auto& e = meta.at("answer_key").at("earth_field_n_uT");
  const Vec3 earth(e.at(0).get<double>(), e.at(1).get<double>(), e.at(2).get<double>());
  const fs::path key = answer_dir / "disturbance.csv";
  std::vector<double> norm;
  double env_ss = 0;
  long count = 0;
  if (!fs::exists(key)) {
    out.field_p1_uT = out.field_p99_uT = earth.norm();
    return;
  }
  const CsvTable t = read_csv(key);
  const int dx = t.column("b_dist_e_uT"), dy = t.column("b_dist_n_uT"), dz = t.column("b_dist_u_uT");
  const int ex = t.column("b_env_e_uT"), ey = t.column("b_env_n_uT"), ez = t.column("b_env_u_uT");
  for (const auto& row : t.rows) {
    auto at = [&](int c) { return row[static_cast<std::size_t>(c)]; };
    const Vec3 env(at(ex), at(ey), at(ez));
    norm.push_back((earth + env + Vec3(at(dx), at(dy), at(dz))).norm());
    env_ss += env.squaredNorm();
    ++count;
  }
  out.field_p1_uT = quantile(norm, 0.01);
  out.field_p99_uT = quantile(norm, 0.99);
  out.environment_std_uT = count > 0 ? std::sqrt(env_ss / (3.0 * static_cast<double>(count))) : 0.0;
}

}  // namespace

RealismStats realism_stats(const fs::path& simulation_dir, const fs::path& other_dir) {
  const fs::path recording = resolve_recording_dir(simulation_dir), answer = resolve_answer_dir(simulation_dir);
  if (!fs::exists(recording / "imu.csv"))
    throw InputError((recording / "imu.csv").string(), 0, "", "missing: realism reads the accelerometer in SI units (simulate writes imu.csv)");
  const auto imu = read_imu_csv(recording / "imu.csv");
  const Truth truth = read_truth_csv(answer / "truth.csv");
  RealismStats out;
  out.duration_s = truth.duration_s > 0 ? truth.duration_s : to_seconds(truth.samples.back().t_ns);
  if (imu.size() < 2) throw InputError((recording / "imu.csv").string(), 0, "", "holds fewer than two samples");
  const double rate_hz = static_cast<double>(imu.size() - 1) / to_seconds(imu.back().t_ns - imu.front().t_ns);
  std::vector<double> norm_g;
  std::vector<bool> level, flight;
  long standing = 0;
  std::vector<double> level_speeds;
  for (const auto& s : imu) {
    const TruthSample x = interpolate_truth(truth, s.t_ns);
    norm_g.push_back(s.f_b_mps2.norm() / kG);
    const bool moving = !x.stationary && x.v_n.head<2>().norm() > 0.3;
    // climbing: the height's change over a second, so that the gait's bob is not a flight
    const double dz = interpolate_truth(truth, s.t_ns + from_seconds(0.5)).p_n.z() - interpolate_truth(truth, s.t_ns - from_seconds(0.5)).p_n.z();
    const bool climbing = std::abs(dz) > kFlightSpeed_mps;
    if (moving && !climbing) level_speeds.push_back(x.v_n.head<2>().norm());
    level.push_back(s.valid && moving && !climbing);
    flight.push_back(s.valid && climbing);
    standing += x.stationary;
  }
  out.stationary_fraction = static_cast<double>(standing) / static_cast<double>(imu.size());
  out.level_speed_mps = quantile(level_speeds, 0.9);  // the legs' cruise, not their ramps
  const auto session = read_json_file(recording / "recording.json");
  const std::string carrier = session.value("carrier", "");
  if (carrier.rfind("pedestrian", 0) == 0) gait_stats(norm_g, level, flight, rate_hz, out);
  field_stats(answer, out);
  if (!other_dir.empty()) {
    const auto a = noise_channels(recording), b = noise_channels(resolve_recording_dir(other_dir));
    double worst = 0;
    for (std::size_t c = 0; c < a.size(); ++c) worst = std::max(worst, std::abs(correlation(a[c], b[c])));
    out.noise_correlation = worst;
    out.noise_samples = static_cast<long>(std::min(a[0].size(), b[0].size()));
  }
  return out;
}

std::vector<FieldRange> broad_undisturbed_field_ranges(const fs::path& broad_dir) {
  std::vector<FieldRange> out;
  if (!fs::is_directory(broad_dir)) return out;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(broad_dir))
    if (entry.path().extension() == ".hdf5" && entry.path().filename().string().find("_undisturbed_") != std::string::npos)
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for (const auto& file : files) {
    const auto trial = realdata::read_broad_trial(file);
    std::vector<double> norm;
    for (const auto& s : trial.recording.samples)
      if (s.b_b_uT) norm.push_back(s.b_b_uT->norm());
    out.push_back({file.stem().string(), quantile(norm, 0.01), quantile(norm, 0.99)});
  }
  return out;
}

namespace {

struct Row {
  std::string name, value, reference;
  std::optional<bool> inside;
};

std::vector<Row> rows(const RealismStats& s, const std::vector<FieldRange>& broad, const std::string& environment) {
  std::vector<Row> r;
  auto in = [](double x, double lo, double hi) { return std::optional<bool>(x >= lo && x <= hi); };
  r.push_back({"stationary fraction", fmt::format("{:.3f}", s.stationary_fraction), "the scenario's plan", std::nullopt});
  if (s.cadence_hz > 0) {
    const bool running = s.cadence_hz > 2.45;
    // walking: the published range 1.6-2.2 Hz at 0.8-1.6 m/s, as the power law through its
    // ends (f = 2.2 Hz (v / 1.6 m/s)^0.46) at this walk's speed, +-10 % for people's spread
    const double expected = 2.2 * std::pow(std::max(s.level_speed_mps, 0.3) / 1.6, 0.46);
    r.push_back({"cadence (Hz)", fmt::format("{:.2f} at {:.2f} m/s", s.cadence_hz, s.level_speed_mps),
                 running ? "running 2.5-3.4 Hz (DESIGN.md)"
                         : fmt::format("walking {:.2f}-{:.2f} Hz (1.6-2.2 Hz at 0.8-1.6 m/s)", 0.9 * expected, 1.1 * expected),
                 running ? in(s.cadence_hz, 2.5, 3.4) : in(s.cadence_hz, 0.9 * expected, 1.1 * expected)});
    r.push_back({"|f| power at the cadence", fmt::format("{:.2f}", s.fundamental_share), "< 0.90: gait is not one sine (a sine's: 1.0)",
                 in(s.fundamental_share, 0.0, 0.9)});
    r.push_back({"|f| power at 2f and 3f", fmt::format("{:.3f}", s.harmonic_share), ">= 0.05: step harmonics (trunk accelerations)",
                 in(s.harmonic_share, 0.05, 1.0)});
    r.push_back({"|f| power above 5 Hz", fmt::format("{:.3f}", s.above_5hz_share), ">= 0.01: foot-strike transients", in(s.above_5hz_share, 0.01, 1.0)});
    if (running)
      r.push_back({"flight: |f| < 0.3 g", fmt::format("{:.2f}", s.flight_fraction), "0.2-0.45 of the time at 3-4 m/s (both feet off the ground)",
                   in(s.flight_fraction, 0.2, 0.45)});
    else
      r.push_back({"kurtosis of |f|", fmt::format("{:.2f}", s.kurtosis), ">= 1.8 (a sine's is 1.5): peaked by impacts", in(s.kurtosis, 1.8, 100.0)});
    r.push_back({"peak |f| per step (g)", fmt::format("{:.2f}", s.peak_g), running ? "running 2.0-3.5 g (ground reaction 2.5-2.8 body weights)" : "walking 1.05-1.8 g (slow to brisk)",
                 running ? in(s.peak_g, 2.0, 3.5) : in(s.peak_g, 1.05, 1.8)});
  }
  if (s.stair_step_rate_hz > 0) {
    r.push_back({"stair steps per second", fmt::format("{:.2f}", s.stair_step_rate_hz), "1.5-2.0 on flights", in(s.stair_step_rate_hz, 1.5, 2.0)});
    r.push_back({"|f| RMS, flights / level", fmt::format("{:.2f}", s.stair_to_level_rms), ">= 1.0: stairs shake at least as much as level walking",
                 in(s.stair_to_level_rms, 1.0, 100.0)});
  }
  r.push_back({"|B| 1st-99th percentile (uT)", fmt::format("{:.1f}-{:.1f} ({:.1f})", s.field_p1_uT, s.field_p99_uT, s.field_p99_uT - s.field_p1_uT),
               "", std::nullopt});
  for (const auto& b : broad)
    r.push_back({"  BROAD " + b.trial, fmt::format("{:.1f}-{:.1f} ({:.1f})", b.p1_uT, b.p99_uT, b.p99_uT - b.p1_uT), "real data (lab, hand-held)", std::nullopt});
  if (environment == "indoor")
    r.push_back({"place's field, std per component (uT)", fmt::format("{:.2f}", s.environment_std_uT),
                 "1.2 (room centres) - 2.6 (corners): 55 UK homes", in(s.environment_std_uT, 1.0, 3.0)});
  else if (environment == "outdoor")
    r.push_back({"place's field, std per component (uT)", fmt::format("{:.2f}", s.environment_std_uT), "<= 0.5 outdoors", in(s.environment_std_uT, 0.0, 0.5)});
  else
    r.push_back({"place's field, std per component (uT)", fmt::format("{:.2f}", s.environment_std_uT), "environment '" + environment + "'", std::nullopt});
  if (s.noise_correlation) {
    // two independent white sequences of N samples correlate by chance within 3.5 / sqrt(N) (both channels, 1e-3)
    const double chance = std::max(0.05, 3.5 / std::sqrt(static_cast<double>(std::max(s.noise_samples, 1L))));
    r.push_back({"noise correlation with the other", fmt::format("{:.3f} over {}", *s.noise_correlation, s.noise_samples),
                 fmt::format("< {:.3f}: independent (shared streams: 1.0)", chance), in(*s.noise_correlation, 0.0, chance)});
  }
  return r;
}

}  // namespace

std::string realism_table(const RealismStats& stats, const std::vector<FieldRange>& broad, const std::string& environment) {
  std::string text = fmt::format("{:<40} {:>22}  {:<58} {}\n", "statistic", "this recording", "real data / published", "inside");
  for (const auto& r : rows(stats, broad, environment))
    text += fmt::format("{:<40} {:>22}  {:<58} {}\n", r.name, r.value, r.reference, r.inside ? (*r.inside ? "yes" : "NO") : "");
  return text;
}

nlohmann::ordered_json realism_json(const RealismStats& s, const std::vector<FieldRange>& broad, const std::string& environment) {
  nlohmann::ordered_json j = {{"duration_s", s.duration_s},
                              {"stationary_fraction", s.stationary_fraction},
                              {"cadence_hz", s.cadence_hz},
                              {"fundamental_share", s.fundamental_share},
                              {"harmonic_share", s.harmonic_share},
                              {"above_5hz_share", s.above_5hz_share},
                              {"kurtosis", s.kurtosis},
                              {"flight_fraction", s.flight_fraction},
                              {"peak_g", s.peak_g},
                              {"stair_step_rate_hz", s.stair_step_rate_hz},
                              {"stair_to_level_rms", s.stair_to_level_rms},
                              {"field_p1_uT", s.field_p1_uT},
                              {"field_p99_uT", s.field_p99_uT},
                              {"environment", environment},
                              {"environment_std_uT", s.environment_std_uT}};
  if (s.noise_correlation) j["noise_correlation"] = *s.noise_correlation;
  nlohmann::ordered_json b = nlohmann::ordered_json::array();
  for (const auto& r : broad) b.push_back({{"trial", r.trial}, {"p1_uT", r.p1_uT}, {"p99_uT", r.p99_uT}});
  j["broad_undisturbed"] = b;
  nlohmann::ordered_json checks = nlohmann::ordered_json::array();
  for (const auto& r : rows(s, broad, environment))
    if (r.inside) checks.push_back({{"statistic", r.name}, {"value", r.value}, {"reference", r.reference}, {"inside", *r.inside}});
  j["checks"] = checks;
  return j;
}

}  // namespace navbench::bench

#include "sensormodel/board_model.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "common/atomic_file.h"
#include "common/board_log.h"
#include "common/csv.h"
#include "common/frames.h"
#include "common/recording_io.h"
#include "common/earth_field.h"
#include "common/sample_clock.h"
#include "common/error.h"

namespace navbench::sensormodel {
namespace {

// Noise streams of one recording, one per source (the triads hold their own).
struct Streams {
  explicit Streams(std::uint64_t seed)
      : accel_noise(seed, "accel.white_noise"), gyro_noise(seed, "gyro.white_noise"), mag_noise(seed, "mag.white_noise"),
        temperature_noise(seed, "temperature.white_noise"), gas_noise(seed, "gas.white_noise"),
        reference_points(seed, "reference_points") {}
  RandomStream accel_noise, gyro_noise, mag_noise;
  RandomStream temperature_noise, gas_noise, reference_points;
};

std::uint16_t quantise(double counts, int max_code) {
  const double rounded = std::nearbyint(counts);
  return static_cast<std::uint16_t>(std::clamp(rounded, 0.0, static_cast<double>(max_code)));
}

// One board sample and the disturbance the magnetometer saw in it.
struct Sampled {
  BoardSample sample;
  DisturbanceSample disturbance;
};

class BoardSampler {
 public:
  BoardSampler(const BoardPreset& preset, const Truth& truth, Streams& streams, const Vec3& field_n_uT,
               const MagneticSpec& magnetic, const RecordingSeeds& seeds, double dt_s)
      : sheet_(preset.datasheet), errors_(preset.errors), truth_(truth), streams_(streams),
        accel_(sheet_.accel, errors_.accel, seeds, "accel", dt_s),
        gyro_(sheet_.gyro, errors_.gyro, seeds, "gyro", dt_s),
        mag_(sheet_.mag, errors_.mag, seeds, "mag", dt_s),
        field_n_uT_(field_n_uT), magnetic_(magnetic),
        environment_(magnetic.environment.resolved(), truth.samples.front().p_n, initial_yaw_rad(truth), field_n_uT.head<2>().norm(),
                     keyed_seed(seeds.recording, "magnetic.environment")) {}

  Sampled at(TimeNs t_ns) {
    const TruthSample s = interpolate_truth(truth_, t_ns);
    const Vec3 disturbance_n = disturbance_field_uT(magnetic_, s.p_n, to_seconds(t_ns), s.q_nb);
    const Vec3 environment_n = environment_.field_uT(s.p_n);
    const Vec3 local_n_uT = field_n_uT_ + environment_n;
    Sampled result;
    result.disturbance = {to_seconds(t_ns), disturbance_n, environment_n, heading_error_deg(local_n_uT, disturbance_n), false,
                          heading_error_deg(field_n_uT_, environment_n)};
    result.disturbance.disturbed = std::abs(result.disturbance.heading_error_deg) > magnetic_.label_threshold_deg;
    result.disturbance.environment_off = std::abs(result.disturbance.environment_heading_error_deg) > magnetic_.label_threshold_deg;
    BoardSample& out = result.sample;
    const int max_code = sheet_.adc.max_code();
    const double temperature_counts = sheet_.degC_to_temperature_counts(s.temperature_degC);
    const Vec3 f_g = s.f_b / kStandardGravity_mps2;
    const Vec3 accel = accel_.counts({f_g, f_g, temperature_counts, s.temperature_degC}, streams_.accel_noise);
    const Vec3 gyro = gyro_.counts({s.omega_b * kDegPerRad, f_g, temperature_counts, s.temperature_degC}, streams_.gyro_noise);
    const Vec3 mag = mag_.counts({s.q_nb.conjugate() * (local_n_uT + disturbance_n), f_g, temperature_counts, s.temperature_degC},
                                 streams_.mag_noise);
    out[LogColumn::kTemperature] =
        quantise(temperature_counts + errors_.temperature.noise_sigma_counts * streams_.temperature_noise.normal(), max_code);
    out[LogColumn::kAccelX] = quantise(accel.x(), max_code);
    out[LogColumn::kAccelY] = quantise(accel.y(), max_code);
    out[LogColumn::kAccelZ] = quantise(accel.z(), max_code);
    out[LogColumn::kGyroX] = quantise(gyro.x(), max_code);
    out[LogColumn::kGyroY] = quantise(gyro.y(), max_code);
    out[LogColumn::kGyroZ] = quantise(gyro.z(), max_code);
    out[LogColumn::kMagX] = quantise(mag.x(), max_code);
    out[LogColumn::kMagY] = quantise(mag.y(), max_code);
    out[LogColumn::kMagZ] = quantise(mag.z(), max_code);
    for (int i = 0; i < 2; ++i)
      out.counts[static_cast<int>(LogColumn::kGas1) + i] = quantise(
          errors_.gas.mean_counts[static_cast<std::size_t>(i)] + errors_.gas.noise_sigma_counts * streams_.gas_noise.normal(),
          max_code);
    return result;
  }

  AnswerKey key() const {
    AnswerKey k;
    k.accel = accel_.truth();
    k.gyro = gyro_.truth();
    k.mag = mag_.truth();
    k.earth_field_n_uT = field_n_uT_;
    k.gravity_mps2 = truth_.gravity_mps2;
    k.temperature_counts = sheet_.degC_to_temperature_counts(truth_.samples.front().temperature_degC);
    return k;
  }

 private:
  const BoardDatasheet& sheet_;
  const BoardErrors& errors_;
  const Truth& truth_;
  Streams& streams_;
  Triad accel_, gyro_, mag_;
  Vec3 field_n_uT_;
  const MagneticSpec& magnetic_;
  MagneticEnvironment environment_;
};

std::vector<ReferencePoint> reference_points(const UserFacts& user, const Truth& truth, RandomStream& rng) {
  std::vector<ReferencePoint> points;
  for (const auto& spec : user.reference_points) {
    ReferencePoint p;
    p.t_ns = from_seconds(spec.t_s);
    p.sigma_m = spec.sigma_m;
    p.p_n = interpolate_truth(truth, p.t_ns).p_n;
    for (int i = 0; i < 3; ++i) p.p_n[i] += spec.sigma_m * rng.normal();
    points.push_back(p);
  }
  return points;
}

// The recorder garbles a line now and then: cut short, a digit that is not hexadecimal, or a
// field lost. Line numbers count the cut first line as line 1.
void damage_lines(double rate, std::uint64_t seed, SensorRecording& out) {
  if (rate <= 0) return;
  RandomStream rng(seed, "recorder.damage");
  for (std::size_t k = 0; k < out.samples.size(); ++k) {
    if (rng.uniform() >= rate) continue;
    std::string line = format_board_line(out.samples[k]);
    line.resize(line.size() - 2);  // without CR LF
    const double kind = rng.uniform();
    if (kind < 1.0 / 3) {
      line.resize(line.size() / 2);
    } else if (kind < 2.0 / 3) {
      line[static_cast<std::size_t>(rng.uniform() * static_cast<double>(line.size()))] = 'G';
    } else {
      line.erase(line.rfind(','));
    }
    out.damaged[k] = line + "\r\n";
    out.key.damaged_lines.push_back(static_cast<long>(k) + 2);
  }
}

std::string imu_csv(const SensorRecording& rec, const BoardDatasheet& sheet) {
  // the log through the datasheet, as a driver converts it; time t_k = (k + 0.5) duration / N
  std::string text = "# navbench imu.csv: the board log in SI units through the datasheet (nominal zero and sensitivity)\n";
  text += csv_line({"t_s", "f_x_mps2", "f_y_mps2", "f_z_mps2", "omega_x_rads", "omega_y_rads", "omega_z_rads", "b_x_uT", "b_y_uT",
                    "b_z_uT", "temperature_degC", "valid"});
  const SampleClock clock(rec.session.duration_s, rec.samples.size());
  auto si = [](const BoardSample& s, LogColumn c, int axis, const TriadDatasheet& t) { return t.to_si(s[c], axis); };
  for (std::size_t k = 0; k < rec.samples.size(); ++k) {
    const BoardSample& s = rec.samples[k];
    const bool valid = !rec.damaged.count(k);
    text += csv_line({csv_number(clock.sample_time_s(k)), csv_number(si(s, LogColumn::kAccelX, 0, sheet.accel)),
                      csv_number(si(s, LogColumn::kAccelY, 1, sheet.accel)), csv_number(si(s, LogColumn::kAccelZ, 2, sheet.accel)),
                      csv_number(si(s, LogColumn::kGyroX, 0, sheet.gyro)), csv_number(si(s, LogColumn::kGyroY, 1, sheet.gyro)),
                      csv_number(si(s, LogColumn::kGyroZ, 2, sheet.gyro)), csv_number(si(s, LogColumn::kMagX, 0, sheet.mag)),
                      csv_number(si(s, LogColumn::kMagY, 1, sheet.mag)), csv_number(si(s, LogColumn::kMagZ, 2, sheet.mag)),
                      csv_number(sheet.temperature_counts_to_degC(s[LogColumn::kTemperature])), valid ? "1" : "0"});
  }
  return text;
}

}  // namespace

SensorRecording record(const SensorSpec& sensors, const UserFacts& user, const Truth& truth, const BoardPreset& preset,
                       const RecordingSeeds& seeds) {
  const std::uint64_t seed = seeds.recording;
  if (!(truth.duration_s > 0)) throw InputError("sensor model: the truth states no recording duration (Truth::duration_s)");
  Streams streams(seed);
  const auto& o = truth.origin;
  const Vec3 field_n_uT = EarthField().field_n_uT(o.lat_deg, o.lon_deg, o.height_m, sensors.date_year);
  // the board's clock: off by a drawn ppm error, each instant jittered
  const ClockErrors& clock = preset.errors.clock;
  RandomStream clock_rate(seed, "clock.rate"), clock_jitter(seed, "clock.jitter");
  const double ppm = clock.rate_ppm_sigma > 0 ? clock.rate_ppm_sigma * clock_rate.normal() : 0.0;
  const double rate_hz = clock.rate_ppm_sigma > 0 ? preset.datasheet.sample_rate_hz * (1.0 + 1e-6 * ppm) : preset.datasheet.sample_rate_hz;
  BoardSampler sampler(preset, truth, streams, field_n_uT, sensors.magnetic, seeds, 1.0 / rate_hz);
  SensorRecording out;
  const auto count = static_cast<long>(std::llround(truth.duration_s * rate_hz));
  auto sample_time = [&](long k) {
    const double jitter = clock.jitter_s > 0 ? clock.jitter_s * clock_jitter.normal() : 0.0;
    return from_seconds((static_cast<double>(k) + 0.5) / rate_hz + jitter);
  };
  // the recorder's cut first line: the end of the line before the first complete one
  const std::string before = format_board_line(sampler.at(sample_time(-1)).sample);
  out.head_fragment = before.substr(before.size() / 2);
  out.samples.reserve(static_cast<std::size_t>(count));
  for (long k = 0; k < count; ++k) {
    const Sampled s = sampler.at(sample_time(k));
    out.samples.push_back(s.sample);
    out.disturbance.push_back(s.disturbance);  // all undisturbed without dipoles: false alarms still count
  }
  const std::string after = format_board_line(sampler.at(sample_time(count)).sample);
  out.tail_fragment = after.substr(0, after.size() / 3);
  out.reference_points = reference_points(user, truth, streams.reference_points);
  out.gnss = simulate_gnss(sensors, truth, seed);
  out.session.board = preset.name;
  out.session.duration_s = truth.duration_s;
  out.session.v0_n = user.v0_mps;
  out.session.has_origin = true;
  out.session.origin_lat_deg = truth.origin.lat_deg;
  out.session.origin_lon_deg = truth.origin.lon_deg;
  out.session.origin_height_m = truth.origin.height_m;
  out.session.start_utc_s = sensors.gnss.start_utc_s;
  out.session.date_year = sensors.date_year;
  out.key = sampler.key();
  out.key.sample_rate_hz = rate_hz;
  out.key.clock_ppm = ppm;
  damage_lines(sensors.recorder.damaged_line_rate, seed, out);
  if (sensors.recorder.imu_csv) out.imu_csv_sheet = preset.datasheet;
  return out;
}

void write_disturbance_key(const std::string& dir, const SensorRecording& recording) {
  if (recording.disturbance.empty()) return;
  std::string text = csv_line({"t_s", "b_dist_e_uT", "b_dist_n_uT", "b_dist_u_uT", "heading_error_deg", "disturbed", "b_env_e_uT",
                                "b_env_n_uT", "b_env_u_uT", "environment_heading_error_deg", "environment_off"});
  for (const auto& d : recording.disturbance)
    text += csv_line({csv_number(d.t_s), csv_number(d.field_n_uT.x()), csv_number(d.field_n_uT.y()), csv_number(d.field_n_uT.z()),
                      csv_number(d.heading_error_deg), d.disturbed ? "1" : "0", csv_number(d.environment_n_uT.x()),
                      csv_number(d.environment_n_uT.y()), csv_number(d.environment_n_uT.z()),
                      csv_number(d.environment_heading_error_deg), d.environment_off ? "1" : "0"});
  write_file_atomic(std::filesystem::path(dir) / "disturbance.csv", text);
}

void write_recording(const std::string& dir, const SensorRecording& recording) {
  const std::filesystem::path root(dir);
  std::string log = recording.head_fragment;
  log.reserve(recording.samples.size() * 48);
  for (std::size_t k = 0; k < recording.samples.size(); ++k) {
    const auto damaged = recording.damaged.find(k);
    log += damaged == recording.damaged.end() ? format_board_line(recording.samples[k]) : damaged->second;
  }
  log += recording.tail_fragment;
  write_file_atomic(root / "board.log", log);
  write_reference_points(root / "reference_points.csv", recording.reference_points);
  write_session_info(root / "recording.json", recording.session);
  if (recording.imu_csv_sheet) write_file_atomic(root / "imu.csv", imu_csv(recording, *recording.imu_csv_sheet));
  if (!recording.gnss.fixes.empty()) {
    std::string nmea;
    for (const auto& fix : recording.gnss.fixes) nmea += format_gga(fix) + format_rmc(fix);
    write_file_atomic(root / "gnss.nmea", nmea);
  }
}

}  // namespace navbench::sensormodel

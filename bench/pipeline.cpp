#include "bench/pipeline.h"

#include "bench/stopwatch.h"
#include "bench/track_scoring.h"

#include <chrono>
#include <utility>
#include <cmath>
#include <fstream>
#include <memory>
#include <mutex>

#include "bench/calibration_errors.h"
#include "bench/detection_metrics.h"
#include "bench/track_scoring.h"
#include "common/atomic_file.h"
#include "common/board_datasheet.h"
#include "common/error.h"
#include "common/track_io.h"
#include "common/truth_io.h"
#include "estimator/carried_calibration_io.h"
#include "estimator/estimate_io.h"
#include "estimator/recording_driver.h"
#include "estimator/registry.h"
#include "common/yaml_options.h"
#include "sensormodel/board_model.h"
#include "sensormodel/board_preset.h"
#include "sim/simulate.h"

namespace navbench::bench {
namespace {

nlohmann::ordered_json vec_json(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
nlohmann::ordered_json mat_json(const Mat3& m) { return {vec_json(m.row(0)), vec_json(m.row(1)), vec_json(m.row(2))}; }

nlohmann::ordered_json triad_json(const sensormodel::TriadTruth& t) {
  return {{"zero_counts", vec_json(t.zero_counts)},
          {"counts_per_unit", vec_json(t.counts_per_unit)},
          {"noise_sigma_counts", t.noise_sigma_counts},
          {"misalignment", mat_json(t.misalignment)},
          {"soft_iron", mat_json(t.soft_iron)},
          {"input_matrix", mat_json(t.input_matrix)},
          {"input_offset", vec_json(t.input_offset)},
          {"g_sensitivity", mat_json(t.g_sensitivity)},
          {"nonlinearity_per_unit", vec_json(t.nonlinearity)},
          {"bias_temp_coeff_per_degC", vec_json(t.bias_temp_coeff)},
          {"scale_temp_coeff_per_degC", vec_json(t.scale_temp_coeff)},
          {"temp_coeff_per_count", vec_json(t.temp_coeff_per_count)},
          {"noise_density", t.noise_density},
          {"bias_instability", t.bias_instability},
          {"random_walk", t.random_walk},
          {"bandwidth_hz", t.bandwidth_hz}};
}

nlohmann::ordered_json gnss_json(const bench::Scenario& scenario, const sensormodel::SensorRecording& rec) {
  nlohmann::ordered_json outages = nlohmann::ordered_json::array();
  if (scenario.gnss.enabled)
    for (const auto& o : scenario.gnss.outages) outages.push_back({o.start_s, o.end_s});
  double sum_sq = 0.0;
  for (const auto& e : rec.gnss.error_n) sum_sq += e.head<2>().squaredNorm();
  return {{"enabled", scenario.gnss.enabled},
          {"rate_hz", scenario.gnss.rate_hz},
          {"fixes", rec.gnss.fixes.size()},
          {"horizontal_error_rms_m", rec.gnss.fixes.empty() ? 0.0 : std::sqrt(sum_sq / static_cast<double>(rec.gnss.fixes.size()))},
          {"latency_s", scenario.gnss.latency_s},
          {"outages", outages}};
}

nlohmann::ordered_json environment_json(const sensormodel::EnvironmentSpec& spec) {
  const sensormodel::EnvironmentParams p = spec.resolved();
  return {{"kind", enum_name(spec.kind)}, {"spread_uT", p.spread_uT}, {"spacing_m", p.spacing_m}, {"distance_m", p.distance_m},
          {"storey_m", p.storey_m}};
}

nlohmann::ordered_json meta_json(const bench::Scenario& scenario, std::uint64_t seed,
                                 const sensormodel::SensorRecording& rec) {
  const auto& k = rec.key;
  return {{"scenario", scenario.name},
          {"seed", seed},
          {"board", rec.session.board},
          {"board_unit", scenario.board.unit},
          {"duration_s", scenario.duration_s},
          {"sample_rate_hz", k.sample_rate_hz},
          {"samples", rec.samples.size()},
          {"floor_height_m", scenario.floor_height_m},
          {"answer_key",
           {{"accel", triad_json(k.accel)},
            {"gyro", triad_json(k.gyro)},
            {"mag", triad_json(k.mag)},
            {"accel_scale_mps2_per_count",
             {kStandardGravity_mps2 / k.accel.counts_per_unit.x(), kStandardGravity_mps2 / k.accel.counts_per_unit.y(),
              kStandardGravity_mps2 / k.accel.counts_per_unit.z()}},
            {"gravity_mps2", k.gravity_mps2},
            {"earth_field_n_uT", {k.earth_field_n_uT.x(), k.earth_field_n_uT.y(), k.earth_field_n_uT.z()}},
            {"temperature_counts", k.temperature_counts},
            {"clock_ppm", k.clock_ppm},
            {"damaged_lines", k.damaged_lines}}},
          {"gnss", gnss_json(scenario, rec)},
          {"magnetic_environment", environment_json(scenario.magnetic.environment)}};
}

// What recording.json tells the user's estimator about the carrier (common/recording.h).
Carrier carrier_of(const bench::Scenario& scenario) {
  if (scenario.platform == sim::Platform::kTrolley || scenario.platform == sim::Platform::kCar) return Carrier::kWheeled;
  return scenario.walker.hold == sim::Hold::kFree ? Carrier::kPedestrianFree : Carrier::kPedestrian;
}

}  // namespace

SimulationDirs simulation_dirs(const std::filesystem::path& dir) { return {dir / "recording", dir / "answer"}; }

std::filesystem::path resolve_recording_dir(const std::filesystem::path& dir) {
  if (std::filesystem::exists(dir / "board.log")) return dir;
  if (std::filesystem::exists(dir / "recording" / "board.log")) return dir / "recording";
  throw InputError(dir.string(), 0, "", "holds no board.log (nor recording/board.log): not a recording folder");
}

std::filesystem::path resolve_answer_dir(const std::filesystem::path& dir) {
  if (std::filesystem::exists(dir / "truth.csv")) return dir;
  if (std::filesystem::exists(dir / "answer" / "truth.csv")) return dir / "answer";
  if (std::filesystem::exists(dir.parent_path() / "answer" / "truth.csv")) return dir.parent_path() / "answer";
  throw InputError(dir.string(), 0, "", "holds no truth.csv (nor answer/truth.csv, nor ../answer/truth.csv): not an answer folder");
}

SimulateResult simulate_to_dir(const bench::Scenario& scenario, std::uint64_t seed, const std::filesystem::path& out) {
  const SimulationDirs dirs = simulation_dirs(out);
  SimulateResult result;
  auto start = std::chrono::steady_clock::now();
  // keyed by the scenario: no two recordings share noise (common/random_stream.h)
  const RecordingSeeds seeds = recording_seeds(scenario.name, scenario.board.unit, seed);
  Truth truth = sim::simulate(scenario, seeds.recording);
  result.physics_s = seconds_since(start);

  start = std::chrono::steady_clock::now();
  const auto preset = sensormodel::load_board_preset_by_name(scenario.board.preset);
  auto recording = sensormodel::record(scenario, scenario, truth, preset, seeds);
  recording.session.carrier = carrier_of(scenario);  // a user knows what carries the board
  result.sensors_s = seconds_since(start);
  result.samples = static_cast<long>(recording.samples.size());

  start = std::chrono::steady_clock::now();
  // both folders are written aside and moved in whole: a full disk leaves the earlier ones
  StagedFolders staging(out);
  const SimulationDirs staged{staging.staged(dirs.recording.filename()), staging.staged(dirs.answer.filename())};
  std::filesystem::create_directories(staged.recording);
  std::filesystem::create_directories(staged.answer);
  sensormodel::write_recording(staged.recording.string(), recording);
  sensormodel::write_disturbance_key(staged.answer.string(), recording);
  const Truth truth_out = sim::decimate(std::move(truth), scenario.truth_rate());  // the recording is made
  write_truth_files(staged.answer / "truth.csv", staged.answer / "truth.tum", truth_out);
  write_file_atomic(staged.answer / "meta.json", meta_json(scenario, seed, recording).dump(2) + "\n");
  staging.commit({dirs.recording.filename(), dirs.answer.filename()});
  result.write_s = seconds_since(start);
  return result;
}

EstimateResult estimate_dir(const std::string& name, const std::filesystem::path& recording_dir,
                            const std::filesystem::path& out_dir, const std::filesystem::path& options_file,
                            const estimator::ProgressReport& progress, const CalibrationFiles& calibration) {
  const auto start = std::chrono::steady_clock::now();
  YAML::Node options;
  if (!options_file.empty()) options = load_yaml_file(options_file);
  const auto estimator = estimator::make_estimator(name, options, options_file.string());
  if (!calibration.in.empty() && !estimator->carry_in(estimator::read_carried_calibration(calibration.in)))
    throw InputError(calibration.in.string(), 0, "", fmt::format("estimator '{}' cannot start from a carried calibration (eskf can)", name));
  auto result = estimator::run_on_recording(*estimator, recording_dir, progress);
  EstimateResult out{0.0, result.log_report, result.gnss_fixes, result.gnss_damaged, result.gnss_damage, {}};
  if (progress) progress("writing", 0.0);
  write_estimate(out_dir, result.estimate);
  if (!calibration.out.empty()) {
    if (!result.estimate.carried)
      throw InputError(calibration.out.string(), 0, "", fmt::format("estimator '{}' learns no calibration to carry (eskf does)", name));
    estimator::write_carried_calibration(calibration.out, *result.estimate.carried);
  }
  if (progress) progress("writing", 1.0);
  const auto& diagnostics = result.estimate.diagnostics;
  if (diagnostics.converged && !*diagnostics.converged)
    out.solver_warning = fmt::format(
        "{}: the solver stopped at its step limit (solver.max_iterations) before converging, {} steps in all; the path "
        "and calibration are its last step's, not the least-squares solution",
        name, diagnostics.iterations.value_or(0));
  out.wall_s = seconds_since(start);
  return out;
}

void write_estimate(const std::filesystem::path& out_dir, const estimator::Estimate& estimate) {
  std::filesystem::create_directories(out_dir);
  if (const Track* primary = estimate.primary_track()) {
    write_track_csv(out_dir / "estimate.csv", *primary);
    write_track_tum(out_dir / "estimate.tum", *primary);
  }
  if (estimate.causal && estimate.smoothed) {
    write_track_csv(out_dir / "estimate_causal.csv", *estimate.causal);
    write_track_tum(out_dir / "estimate_causal.tum", *estimate.causal);
  }
  if (!estimate.detections.empty()) write_detections(out_dir / "detections.csv", estimate.detections);
  write_file_atomic(out_dir / "estimate.json", estimator::estimate_json(estimate).dump(2) + "\n");
}

std::vector<Interval> read_outages(const std::filesystem::path& meta_file) {
  std::vector<Interval> outages;
  std::ifstream in(meta_file);
  if (!in) return outages;
  const auto meta = nlohmann::json::parse(in, nullptr, false);
  if (meta.is_discarded()) throw InputError(meta_file.string(), 0, "", "not valid JSON");
  if (meta.contains("gnss"))
    for (const auto& o : meta["gnss"]["outages"]) outages.push_back({o[0].get<double>(), o[1].get<double>()});
  return outages;
}

namespace {

// A JSON file's content, or null when it is absent or not valid JSON (the scores that need it
// are then left out).
nlohmann::json read_json_or_null(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) return nullptr;
  auto j = nlohmann::json::parse(in, nullptr, false);
  return j.is_discarded() ? nlohmann::json(nullptr) : j;
}

// Calibration against the answer key, where the estimator reports one (calibration_errors.h):
// cal_{accel,gyro,mag}_{x,y,z}_scale_err_pct (relative to the true scale; in its place
// cal_..._scale_undetermined = 1 where the estimator's own sigma says the data did not
// determine it) and cal_..._offset_err_counts (against the true zero, plus the mean input
// where the bias is counted from it: a parallel board's accelerometer offsets).
Metrics calibration_metrics(const estimator::Calibration& calibration, const nlohmann::json& meta, const MeanInputs& truth) {
  Metrics m;
  for (const auto& e : calibration_errors(calibration, meta, truth)) {
    if (e.scale_determined())
      m.emplace_back(fmt::format("cal_{}_{}_scale_err_pct", e.triad, e.axis), e.scale_err_pct());
    else
      m.emplace_back(fmt::format("cal_{}_{}_scale_undetermined", e.triad, e.axis), 1.0);
    m.emplace_back(fmt::format("cal_{}_{}_offset_err_counts", e.triad, e.axis), e.bias_err_counts());
  }
  return m;
}

// The solver's own account, where the estimator reports one: solver_iterations (steps) and
// solver_converged (1, or 0 when it stopped at its step limit: the path is then the last
// step's, not the least-squares solution).
Metrics solver_metrics(const estimator::Diagnostics& diagnostics) {
  Metrics m;
  if (diagnostics.iterations) m.emplace_back("solver_iterations", *diagnostics.iterations);
  if (diagnostics.converged) m.emplace_back("solver_converged", *diagnostics.converged ? 1.0 : 0.0);
  return m;
}

double floor_height_of(const nlohmann::json& meta) { return meta.is_object() ? meta.value("floor_height_m", 3.0) : 3.0; }

// The track file of a kind in `dir` (CSV preferred), or empty.
std::filesystem::path track_file(const std::filesystem::path& dir, const std::string& stem) {
  for (const char* ext : {".csv", ".tum"})
    if (std::filesystem::exists(dir / (stem + ext))) return dir / (stem + ext);
  return {};
}

// A truth cut short would score an estimate over the part it covers only: the truth must
// reach the end of the recording its meta.json states (within a truth sample or two).
void check_truth_covers_the_recording(const TruthSummary& truth, const nlohmann::json& meta, const std::filesystem::path& file) {
  if (!meta.is_object() || !meta.contains("duration_s") || !meta["duration_s"].is_number()) return;
  const double duration_s = meta["duration_s"].get<double>();
  const double first_s = to_seconds(truth.first_t_ns), last_s = to_seconds(truth.last_t_ns);
  constexpr double kSlack_s = 0.05;
  if (first_s > kSlack_s || last_s < duration_s - kSlack_s)
    throw InputError(file.string(), 0, "t_s",
                     fmt::format("the truth covers {:.3f}-{:.3f} s of a {:.3f} s recording (meta.json duration_s)", first_s, last_s, duration_s));
}

// One pass over truth.csv per track (bench/track_scoring.h): no whole truth in memory; or
// over the truth already read.
TrackScores scored_track(const std::filesystem::path& file, const std::filesystem::path& truth_csv, const nlohmann::json& meta,
                         const std::vector<Interval>& outages, const Truth* loaded) {
  const Track track = read_track(file);
  if (track.samples.empty()) throw InputError(file.string(), 0, "", "holds no track samples");
  std::unique_ptr<TruthSource> truth;
  if (loaded) truth = std::make_unique<TruthInMemory>(*loaded);
  else truth = std::make_unique<TruthFromFile>(truth_csv);
  TrackScores scores = score_track(track, *truth, {floor_height_of(meta), outages, 1.0});
  check_truth_covers_the_recording(scores.truth, meta, truth_csv);
  if (scores.coverage < kMinTrackCoverage)
    throw InputError(file.string(), 0, "",
                     fmt::format("the track covers {:.0f} % of the recording's time (a sample within 1 s of each truth "
                                 "sample); at least {:.0f} % is needed to be scored",
                                 100.0 * scores.coverage, 100.0 * kMinTrackCoverage));
  return scores;
}

Metrics track_metrics(const TrackScores& scores) {
  Metrics metrics = scores.position;
  for (const Metrics* part : {&scores.vertical_and_attitude, &scores.outages, &scores.consistency})
    metrics.insert(metrics.end(), part->begin(), part->end());
  return metrics;
}

}  // namespace

LoadedAnswer load_answer(const std::filesystem::path& answer_dir) {
  LoadedAnswer a;
  a.truth = read_truth_csv(answer_dir / "truth.csv");
  a.has_disturbance_key = std::filesystem::exists(answer_dir / "disturbance.csv");
  if (a.has_disturbance_key) a.disturbance = read_disturbance_key(answer_dir / "disturbance.csv");
  return a;
}

std::vector<TrackScore> score_estimate(const std::filesystem::path& answer_dir, const std::filesystem::path& estimate_dir,
                                       const LoadedAnswer* loaded) {
  const auto primary = track_file(estimate_dir, "estimate"), causal = track_file(estimate_dir, "estimate_causal");
  const auto detections = estimate_dir / "detections.csv";
  if (primary.empty() && !std::filesystem::exists(detections))
    throw InputError(estimate_dir.string(), 0, "", "holds no estimate.csv, estimate.tum or detections.csv");
  // without estimate.json (an external program's bare track) the track counts as smoothed
  estimator::EstimateFile file;
  if (std::filesystem::exists(estimate_dir / "estimate.json")) file = estimator::read_estimate_json(estimate_dir / "estimate.json");
  if (!causal.empty() && file.primary != estimator::TrackKind::kSmoothed)
    throw InputError((estimate_dir / "estimate.json").string(), 0, "track",
                     "estimate_causal.* is given, so estimate.csv must be the smoothed track");
  std::vector<TrackScore> scores(1);
  scores[0].kind = file.primary;
  if (!primary.empty()) {
    const auto truth_csv = answer_dir / "truth.csv";
    const auto meta = read_json_or_null(answer_dir / "meta.json");
    const auto outages = read_outages(answer_dir / "meta.json");  // once for every track
    const Truth* truth = loaded ? &loaded->truth : nullptr;
    const TrackScores primary_scores = scored_track(primary, truth_csv, meta, outages, truth);
    scores[0].metrics = track_metrics(primary_scores);
    const MeanInputs mean_in{primary_scores.truth.mean_f_b_mps2, primary_scores.truth.mean_omega_b_rads};
    for (auto& m : calibration_metrics(file.calibration, meta, mean_in)) scores[0].metrics.push_back(std::move(m));
    for (auto& m : solver_metrics(file.diagnostics)) scores[0].metrics.push_back(std::move(m));
    if (!causal.empty())
      scores.push_back({estimator::TrackKind::kCausal, track_metrics(scored_track(causal, truth_csv, meta, outages, truth))});
  }
  const auto key = answer_dir / "disturbance.csv";
  if (std::filesystem::exists(detections) && (loaded ? loaded->has_disturbance_key : std::filesystem::exists(key))) {
    const auto read = loaded ? std::vector<DisturbanceLabel>() : read_disturbance_key(key);
    for (auto& m : detection_metrics(loaded ? loaded->disturbance : read, read_detections(detections))) scores[0].metrics.push_back(std::move(m));
  }
  return scores;
}

Metrics score_dirs(const std::filesystem::path& answer_dir, const std::filesystem::path& estimate_dir) {
  return score_estimate(answer_dir, estimate_dir).front().metrics;
}

nlohmann::ordered_json metrics_json(const Metrics& metrics) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [name, value] : metrics) j[name] = value;
  return j;
}

}  // namespace navbench::bench

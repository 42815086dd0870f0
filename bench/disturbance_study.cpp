#include "bench/disturbance_study.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <thread>

#include <fmt/format.h>
#include <tbb/global_control.h>

#include "bench/detection_metrics.h"
#include "bench/disturbance_study_report.h"
#include "bench/pipeline.h"
#include "bench/progress_bar.h"
#include "bench/realdata/broad_import.h"
#include "bench/realdata/orientation_metrics.h"
#include "bench/realdata/real_suite.h"
#include "bench/scenario.h"
#include "bench/scenario_transform.h"
#include "bench/svg_plot.h"
#include "common/atomic_file.h"
#include "common/board_datasheet.h"
#include "common/board_log.h"
#include "common/earth_field.h"
#include "common/error.h"
#include "common/recording_io.h"
#include "common/sample_clock.h"
#include "common/truth_io.h"
#include "common/yaml_options.h"
#include "estimator/attitude/attitude_core.h"
#include "estimator/board_readings.h"
#include "estimator/disturbance/disturbance_detector.h"
#include "estimator/disturbance/disturbance_tests.h"
#include "estimator/imu_registry.h"
#include "estimator/ins/eskf.h"
#include "estimator/recording_driver.h"
#include "estimator/registry.h"
#include "sensormodel/magnetic_environment.h"

namespace navbench::bench {
namespace {

constexpr double kStaticStart_s = 1.0;  // every study scenario starts at rest this long (the gyro zero)

// The gates the attitude core's heading correction is run with: none, its own, every test.
std::vector<std::string> gate_names() {
  std::vector<std::string> gates = {"none", "builtin"};
  for (const auto& t : estimator::disturbance_test_names()) gates.push_back(t);
  return gates;
}

// A perfect detector: the answer key's labelled samples kept out of the heading. It bounds
// what any gate can buy on the synthetic walks (real recordings have no labels).
constexpr const char* kOracleGate = "oracle";

std::vector<std::string> synthetic_gate_names() {
  auto gates = gate_names();
  gates.push_back(kOracleGate);
  return gates;
}

struct StudyJob {
  std::string scenario, board;
  std::uint64_t seed = 0;
  bool control = false;  // no magnetic source: every flag is a false alarm
  std::string environment;  // the place's own field (magnetic.environment's kind): none, outdoor, indoor, industrial
};

struct StudyJobResult {
  // [detector][threshold]
  std::vector<std::vector<DetectionCounts>> counts;
  std::vector<double> heading_rmse_deg;  // [gate]: over the whole walk after the static start
  std::vector<double> heading_rmse_disturbed_deg;  // [gate]: over the labelled samples and the 10 s after each
  struct Aided {
    double heading_rmse_deg = kNaN, heading_rmse_disturbed_deg = kNaN;  // the causal track's, as above
    double causal_max_error_m = kNaN, smoothed_max_error_m = kNaN;      // position, whole walk
  };
  std::vector<Aided> aided;  // [gate]: the aided INS (eskf) with its magnetometer gated so
};

// Heading RMSE of the whole walk and of its disturbed part (deg).
struct HeadingRmse {
  double whole_deg = 0.0, disturbed_deg = 0.0;
};

bool has_sources(const Scenario& s) {
  return !s.magnetic.dipoles.empty() || !s.magnetic.structures.empty() || !s.magnetic.moving.empty() || !s.magnetic.board_magnets.empty();
}

// How long after a labelled sample the heading still counts as disturbed (s): the heading
// correction's time constant, within which a pulled heading returns.
constexpr double kAfterDisturbance_s = 10.0;

// A recording as every gate's attitude core sees it, read once per recording: the board log
// in SI units (datasheet calibration, gyro zero from the static start), and beside each sample
// what scoring needs (the true attitude, turned into the core's frame, and whether the sample
// counts as disturbed).
struct GateInputs {
  std::vector<Vec3> omega_b_rads, f_b_mps2, b_b_uT;
  std::vector<Quat> q_nb_true;    // the truth at each sample
  std::vector<Vec3> p_n_true;
  Quat to_enu = Quat::Identity();  // the core's frame (north the field's) to ENU
  std::vector<bool> disturbed;    // labelled, or within kAfterDisturbance_s after
  std::vector<bool> labelled;      // the answer key's disturbed samples (the oracle gate's verdicts)
  std::size_t static_samples = 0;
  double dt_s = 0.0;
  double mag_zero_sigma_uT = 0.0;  // the board's datasheet zero of the magnetometer (uT): the gates' hard-iron prior
};

GateInputs gate_inputs(const std::filesystem::path& recording, const Truth& truth, const std::vector<DisturbanceLabel>& labels) {
  const SessionInfo session = read_session_info(recording / "recording.json");
  const BoardDatasheet sheet = load_board_datasheet_by_name(session.board);
  const BoardLog log = read_board_log(recording / "board.log", sheet.adc.bits);
  std::vector<std::array<std::uint16_t, kLogColumns>> counts;
  counts.reserve(log.slots.size());
  for (const auto& slot : log.slots) counts.push_back(slot.valid || counts.empty() ? slot.sample.counts : counts.back());
  const SampleClock clock(session.duration_s, counts.size());
  GateInputs in;
  in.dt_s = clock.dt_s();
  in.mag_zero_sigma_uT = sheet.mag.zero_sigma_si();
  in.static_samples = estimator::static_start_samples(counts.size(), session.duration_s, kStaticStart_s, "study disturbance");
  const estimator::BoardReadings readings(sheet, estimator::static_gyro_zero(sheet, counts, in.static_samples));
  // the core's north is the field's: WMM's declination at the origin relates it to ENU
  double declination_rad = 0.0;
  if (session.has_origin) {
    const Vec3 b_n = EarthField().field_n_uT(session.origin_lat_deg, session.origin_lon_deg, session.origin_height_m, session.date_year);
    declination_rad = std::atan2(b_n.x(), b_n.y());
  }
  in.to_enu = Quat(Eigen::AngleAxisd(-declination_rad, Vec3::UnitZ()));
  std::size_t label = 0;
  double last_disturbed_s = -1e9;
  for (std::size_t k = 0; k < counts.size(); ++k) {
    const estimator::CountRow row = estimator::as_count_row(counts[k]);
    in.omega_b_rads.push_back(readings.omega_b(row));
    in.f_b_mps2.push_back(readings.f_b(row));
    in.b_b_uT.push_back(readings.b_b(row));
    const TimeNs t_ns = clock.sample_time_ns(k);
    const TruthSample true_k = interpolate_truth(truth, t_ns);
    in.q_nb_true.push_back(true_k.q_nb);
    in.p_n_true.push_back(true_k.p_n);
    while (label + 1 < labels.size() && labels[label + 1].t_ns <= t_ns) ++label;
    if (!labels.empty() && labels[label].disturbed) last_disturbed_s = to_seconds(t_ns);
    in.labelled.push_back(!labels.empty() && labels[label].disturbed);
    in.disturbed.push_back(to_seconds(t_ns) - last_disturbed_s <= kAfterDisturbance_s);
  }
  return in;
}

// The attitude core with its heading correction gated by `gate` (the oracle: paused on the
// labelled samples): heading RMSE (deg) against the truth after the static start, over the
// whole walk and over its disturbed part.
HeadingRmse gated_heading_rmse(const GateInputs& in, const std::string& gate, const estimator::DisturbanceTestOptions& tests) {
  estimator::AttitudeCoreOptions options;
  const bool oracle = gate == kOracleGate;
  options.gate = oracle ? "none" : gate;
  options.gate_tests = tests;
  estimator::AttitudeCore core(options, in.dt_s, in.mag_zero_sigma_uT);
  double sum_sq = 0.0, disturbed_sq = 0.0;
  long n = 0, n_disturbed = 0;
  for (std::size_t k = 0; k < in.b_b_uT.size(); ++k) {
    const bool field_out = oracle && in.labelled[k];  // as a paused heading correction
    core.update(in.omega_b_rads[k], in.f_b_mps2[k], field_out ? nullptr : &in.b_b_uT[k], in.dt_s);
    if (k < in.static_samples) continue;
    const double e = realdata::orientation_error(in.to_enu * core.q_nb(), in.q_nb_true[k]).heading_deg;
    sum_sq += e * e, ++n;
    if (in.disturbed[k]) disturbed_sq += e * e, ++n_disturbed;
  }
  return {n ? std::sqrt(sum_sq / static_cast<double>(n)) : kNaN, n_disturbed ? std::sqrt(disturbed_sq / static_cast<double>(n_disturbed)) : kNaN};
}

// The aided INS with its magnetometer gated by `gate` (EskfOptions::mag_gate, with the test's
// options from the study's file; the oracle: the labelled samples as its verdicts): its
// causal heading RMSE after the static start, over the walk and its disturbed part, and the
// largest position error of each track. The tracks meet the truth at the board's sample
// nearest their times.
StudyJobResult::Aided gated_aided_ins(const std::filesystem::path& recording, const GateInputs& in, const std::string& gate,
                                      const estimator::DisturbanceTestOptions& tests) {
  const bool oracle = gate == kOracleGate;
  estimator::ins::EskfOptions options;
  options.mag_gate = oracle ? "none" : gate;
  options.mag_gate_tests = tests;
  estimator::Eskf eskf(options);
  if (oracle) eskf.override_mag_verdicts(in.labelled);
  const estimator::Estimate estimate = estimator::run_on_recording(eskf, recording).estimate;
  const auto sample_of = [&](TimeNs t_ns) {
    const auto k = static_cast<long>(std::llround(to_seconds(t_ns) / in.dt_s));
    return static_cast<std::size_t>(std::clamp(k, 0L, static_cast<long>(in.p_n_true.size()) - 1));
  };
  const auto max_error = [&](const std::optional<Track>& track) {
    if (!track) return kNaN;
    double worst = 0.0;
    for (const auto& s : track->samples) worst = std::max(worst, (s.p_n - in.p_n_true[sample_of(s.t_ns)]).norm());
    return worst;
  };
  StudyJobResult::Aided out;
  out.causal_max_error_m = max_error(estimate.causal);
  out.smoothed_max_error_m = max_error(estimate.smoothed);
  if (!estimate.causal) return out;
  double sum_sq = 0.0, disturbed_sq = 0.0;
  long n = 0, n_disturbed = 0;
  for (const auto& s : estimate.causal->samples) {
    const std::size_t k = sample_of(s.t_ns);
    if (k < in.static_samples || !s.q_nb) continue;
    const double e = realdata::orientation_error(*s.q_nb, in.q_nb_true[k]).heading_deg;
    sum_sq += e * e, ++n;
    if (in.disturbed[k]) disturbed_sq += e * e, ++n_disturbed;
  }
  out.heading_rmse_deg = n ? std::sqrt(sum_sq / static_cast<double>(n)) : kNaN;
  out.heading_rmse_disturbed_deg = n_disturbed ? std::sqrt(disturbed_sq / static_cast<double>(n_disturbed)) : kNaN;
  return out;
}

// Each detector's options from the study's options file (its section, when there is one).
struct DetectorSettings {
  YAML::Node options;  // the detector's section (null: defaults)
  estimator::DisturbanceDetectorOptions parsed;  // the same, read as the tests' options (for the gates)
};

std::map<std::string, DetectorSettings> detector_settings(const DisturbanceStudyOptions& options, const std::vector<std::string>& detectors) {
  std::map<std::string, DetectorSettings> out;
  const YAML::Node root = options.options_file.empty() ? YAML::Node() : load_yaml_file(options.options_file);
  if (root && !root.IsMap() && !root.IsNull())
    throw InputError(fmt::format("{}: expected a map of detector names to their options", options.options_file.string()));
  std::set<std::string> known(detectors.begin(), detectors.end());
  for (const auto& name : estimator::disturbance_test_names()) known.insert(name);
  if (root && root.IsMap())
    for (const auto& entry : root)
      if (!known.count(entry.first.as<std::string>()))
        throw InputError(fmt::format("{}:{}: '{}' is not a detector of this study", options.options_file.string(), entry.first.Mark().line + 1,
                                     entry.first.as<std::string>()));
  for (const auto& name : known) {
    DetectorSettings s;
    if (root && root.IsMap() && root[name]) s.options = root[name];
    if (estimator::is_disturbance_test(name)) load_options(s.options, options.options_file.string(), name, s.parsed);
    out[name] = s;
  }
  return out;
}

StudyJobResult run_job(const StudyJob& job, const DisturbanceStudyOptions& options, const std::vector<std::string>& detectors,
                  const std::map<std::string, DetectorSettings>& settings, const std::filesystem::path& dir) {
  Scenario scenario = load_scenario(job.scenario);
  if (options.move_to) scenario = moved(std::move(scenario), options.move_to->first, options.move_to->second);
  if (options.turn_deg != 0.0) scenario = turned(std::move(scenario), options.turn_deg);
  scenario.board.preset = job.board;
  simulate_to_dir(scenario, job.seed, dir);
  const auto [recording, answer] = simulation_dirs(dir);
  const auto labels = read_disturbance_key(answer / "disturbance.csv");
  StudyJobResult result;
  for (const auto& name : detectors) {
    auto detector = estimator::make_estimator(name, settings.at(name).options, options.options_file.string());
    const auto estimate = estimator::run_on_recording(*detector, recording).estimate;
    auto& row = result.counts.emplace_back();
    for (double threshold : options.thresholds) row.push_back(detection_counts(labels, estimate.detections, threshold, options.major_deg));
  }
  const GateInputs inputs = gate_inputs(recording, read_truth_csv(answer / "truth.csv"), labels);
  for (const auto& gate : synthetic_gate_names()) {
    // a test's gate with that detector's options (the builtin and none have none)
    const auto it = settings.find(gate);
    const auto tests = it != settings.end() ? it->second.parsed.tests : estimator::DisturbanceTestOptions{};
    const HeadingRmse h = gated_heading_rmse(inputs, gate, tests);
    result.heading_rmse_deg.push_back(h.whole_deg);
    result.heading_rmse_disturbed_deg.push_back(h.disturbed_deg);
    result.aided.push_back(gated_aided_ins(recording, inputs, gate, tests));
  }
  if (!options.keep_recordings) std::filesystem::remove_all(dir);
  return result;
}

double median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

// Pooled over the disturbed recordings of one board: per-sample precision, recall, F1; events
// found; the median latency; and per control scenario its false alarms per minute.
struct Row {
  double precision = kNaN, recall = kNaN, f1 = kNaN, event_rate = kNaN, latency_s = kNaN;
  double false_alarms_per_min_max = kNaN;      // the worst control scenario
  double false_alarms_per_min_disturbed = kNaN;  // outside the events of the disturbed walks
  std::map<std::string, double> control_false_alarms_per_min;
};

// environment: only the walks in that place's field (the controls' alarms are pooled either way)
Row pool(const std::vector<StudyJob>& jobs, const std::vector<StudyJobResult>& results, const std::string& board, std::size_t d, std::size_t t,
         const std::optional<std::string>& environment = std::nullopt) {
  DetectionCounts sum;
  double disturbed_minutes = 0;
  int disturbed_alarms = 0;
  std::map<std::string, std::pair<int, double>> controls;  // alarms, minutes
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    if (jobs[j].board != board) continue;
    const DetectionCounts& c = results[j].counts[d][t];
    if (jobs[j].control) {
      auto& [alarms, minutes] = controls[jobs[j].scenario];
      alarms += c.false_alarms, minutes += c.minutes;
      continue;
    }
    if (environment && jobs[j].environment != *environment) continue;
    sum.true_positives += c.true_positives, sum.false_positives += c.false_positives, sum.false_negatives += c.false_negatives;
    sum.events += c.events, sum.events_found += c.events_found;
    sum.latencies_s.insert(sum.latencies_s.end(), c.latencies_s.begin(), c.latencies_s.end());
    disturbed_alarms += c.false_alarms, disturbed_minutes += c.minutes;
  }
  Row r;
  const double tp = sum.true_positives, fp = sum.false_positives, fn = sum.false_negatives;
  if (tp + fp > 0) r.precision = tp / (tp + fp);
  if (tp + fn > 0) r.recall = tp / (tp + fn);
  if (!std::isnan(r.precision) && !std::isnan(r.recall)) r.f1 = r.precision + r.recall > 0 ? 2 * r.precision * r.recall / (r.precision + r.recall) : 0.0;
  if (std::isnan(r.precision) && !std::isnan(r.recall)) r.f1 = 0.0;  // nothing flagged
  if (sum.events > 0) r.event_rate = static_cast<double>(sum.events_found) / sum.events;
  r.latency_s = median(sum.latencies_s);
  if (disturbed_minutes > 0) r.false_alarms_per_min_disturbed = disturbed_alarms / disturbed_minutes;
  for (const auto& [name, am] : controls) {
    const double rate = am.second > 0 ? am.first / am.second : kNaN;
    r.control_false_alarms_per_min[name] = rate;
    if (std::isnan(r.false_alarms_per_min_max) || rate > r.false_alarms_per_min_max) r.false_alarms_per_min_max = rate;
  }
  return r;
}

nlohmann::ordered_json number(double x) { return std::isnan(x) ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(x); }

nlohmann::ordered_json row_json(const Row& r) {
  nlohmann::ordered_json j = {{"precision", number(r.precision)},
                              {"recall", number(r.recall)},
                              {"f1", number(r.f1)},
                              {"event_detection_rate", number(r.event_rate)},
                              {"latency_s", number(r.latency_s)},
                              {"false_alarms_per_min_max", number(r.false_alarms_per_min_max)},
                              {"false_alarms_per_min_disturbed_walks", number(r.false_alarms_per_min_disturbed)}};
  for (const auto& [name, rate] : r.control_false_alarms_per_min) j["false_alarms_per_min_controls"][name] = number(rate);
  return j;
}

// Worst over the boards: the lowest F1 and event rate, the longest latency, the most alarms.
Row worst_of(const std::vector<Row>& rows) {
  Row w = rows.front();
  for (const Row& r : rows) {
    auto low = [](double a, double b) { return std::isnan(a) || std::isnan(b) ? kNaN : std::min(a, b); };
    auto high = [](double a, double b) { return std::isnan(a) || std::isnan(b) ? kNaN : std::max(a, b); };
    w.precision = low(w.precision, r.precision), w.recall = low(w.recall, r.recall), w.f1 = low(w.f1, r.f1);
    w.event_rate = low(w.event_rate, r.event_rate), w.latency_s = high(w.latency_s, r.latency_s);
    w.false_alarms_per_min_max = high(w.false_alarms_per_min_max, r.false_alarms_per_min_max);
    w.false_alarms_per_min_disturbed = high(w.false_alarms_per_min_disturbed, r.false_alarms_per_min_disturbed);
  }
  w.control_false_alarms_per_min.clear();
  return w;
}

// One detector at one threshold of the sweep, with its worst-board numbers over all the walks.
struct Candidate {
  std::string detector;
  double threshold;
  Row worst;
  std::size_t d, t;  // the detector's and the threshold's index
};

bool within(const Candidate& c, double limit_per_min) {
  return !std::isnan(c.worst.false_alarms_per_min_max) && c.worst.false_alarms_per_min_max <= limit_per_min;
}

// The walks with sources in each place's field (magnetic.environment's kind).
std::map<std::string, std::set<std::string>> walks_by_environment(const std::vector<StudyJob>& jobs) {
  std::map<std::string, std::set<std::string>> walks;
  for (const auto& job : jobs)
    if (!job.control) walks[job.environment].insert(job.scenario);
  return walks;
}

nlohmann::ordered_json precision_recall_f1(const Row& r) {
  return {{"precision", number(r.precision)}, {"recall", number(r.recall)}, {"f1", number(r.f1)}};
}

// The winner's precision, recall and F1 on the walks of each place's own field, per board and
// the worst of them: indoors the building's field turns the compass as much as the sources do,
// unlabelled, and a user should know how much of the pooled F1 that is. Beside it, the best
// worst-board F1 on those walks alone among the candidates within the false-alarm limit (the
// controls are every control walk): what to use where one knows which place it is.
nlohmann::ordered_json by_environment(const std::vector<StudyJob>& jobs, const std::vector<StudyJobResult>& results,
                                      const std::vector<std::string>& boards, const std::vector<Candidate>& candidates,
                                      const Candidate& winner, double limit_per_min) {
  auto worst_here = [&](const Candidate& c, const std::string& environment, nlohmann::ordered_json* per_board) {
    std::vector<Row> rows;
    for (const auto& board : boards) {
      rows.push_back(pool(jobs, results, board, c.d, c.t, environment));
      if (per_board) (*per_board)[board] = precision_recall_f1(rows.back());
    }
    return worst_of(rows);
  };
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const auto& [environment, names] : walks_by_environment(jobs)) {
    nlohmann::ordered_json e = {{"walks", names}};
    e["worst_board"] = precision_recall_f1(worst_here(winner, environment, &e["boards"]));
    const Candidate* best = nullptr;
    double best_f1 = kNaN;
    for (const auto& c : candidates) {
      if (!within(c, limit_per_min)) continue;
      const double f1 = worst_here(c, environment, nullptr).f1;
      if (!std::isnan(f1) && (!best || f1 > best_f1)) best = &c, best_f1 = f1;
    }
    if (best) e["best_here"] = {{"detector", best->detector}, {"threshold", best->threshold}, {"f1", best_f1}};
    out[environment] = e;
  }
  return out;
}

// BROAD's disturbed trials (a magnet near or on the sensor, tapping): the attitude core's
// heading RMSE over the scored phases with each gate, beside the authors' published Madgwick.
nlohmann::ordered_json broad_disturbed(const DisturbanceStudyOptions& options, const std::map<std::string, DetectorSettings>& settings) {
  const auto dir = options.real_data / "broad";
  std::vector<std::filesystem::path> files;
  if (std::filesystem::is_directory(dir))
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.path().extension() == ".hdf5" && e.path().stem().string().find("_disturbed_") != std::string::npos) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError(dir.string() + ": holds no disturbed BROAD trial (NN_disturbed_*.hdf5)");
  const auto madgwick = realdata::read_published(dir / "results_madgwick_average_rmse.json", "Madgwick, published (TAGP)");
  const auto gates = gate_names();
  nlohmann::ordered_json out = {{"citation", "BROAD (Laidig, Caruso, Cereatti, Seel 2021), disturbed trials"}, {"trials", nlohmann::ordered_json::object()}};
  std::map<std::string, int> below;
  for (const auto& file : files) {
    const std::string trial = file.stem().string();
    const realdata::BroadTrial data = realdata::read_broad_trial(file);
    nlohmann::ordered_json tj;
    const double published = madgwick.count(trial) ? madgwick.at(trial).metrics.at("broad_heading_rmse_deg") : kNaN;
    tj["madgwick_published_heading_rmse_deg"] = number(published);
    for (const auto& gate : gates) {
      YAML::Node node;
      node["gate"] = gate;
      // the test's options from the study's options file, as the synthetic gates use them
      if (const auto it = settings.find(gate); it != settings.end() && it->second.options && it->second.options["tests"])
        node["gate_tests"] = it->second.options["tests"];
      auto core = estimator::make_imu_estimator("attitude-9d", node);
      const auto estimate = estimator::run_imu_estimator(*core, data.recording);
      double heading = kNaN;
      if (estimate.causal) heading = realdata::broad_scores(*estimate.causal, data.answer).heading_rmse_deg;
      tj["heading_rmse_deg"][gate] = number(heading);
      if (heading < published) ++below[gate];
    }
    out["trials"][trial] = tj;
  }
  for (const auto& gate : gates) out["below_published_madgwick"][gate] = below[gate];
  out["trial_count"] = files.size();
  return out;
}

std::vector<StudyJob> plan(const DisturbanceStudyOptions& options) {
  if (options.seeds < 1) throw InputError("study disturbance: --seeds must be at least 1");
  if (options.boards.empty()) throw InputError("study disturbance: no board preset given");
  std::vector<StudyJob> jobs;
  bool any_control = false, any_disturbed = false;
  for (const auto& name : load_suite(options.suite)) {
    const Scenario scenario = load_scenario(name);
    const bool control = !has_sources(scenario);
    (control ? any_control : any_disturbed) = true;
    for (const auto& board : options.boards)
      for (int s = 0; s < options.seeds; ++s)
        jobs.push_back({name, board, (options.first_seed ? options.first_seed : scenario.seed) + static_cast<std::uint64_t>(s), control,
                        enum_name(scenario.magnetic.environment.kind)});
  }
  if (!any_control || !any_disturbed)
    throw InputError(fmt::format("study disturbance: suite '{}' needs walks with magnetic sources and control walks without", options.suite));
  return jobs;
}

}  // namespace

nlohmann::ordered_json run_disturbance_study(const DisturbanceStudyOptions& options) {
  std::vector<std::string> detectors = options.detectors;
  if (detectors.empty()) {
    detectors = estimator::disturbance_test_names();
    detectors.push_back("gyro-mag-consistency");
  }
  for (const auto& d : detectors) estimator::make_estimator(d);  // an unknown name fails before any simulation
  const auto settings = detector_settings(options, detectors);
  if (options.thresholds.empty()) throw InputError("study disturbance: no threshold to sweep");
  const std::vector<StudyJob> jobs = plan(options);

  std::vector<StudyJobResult> results(jobs.size());
  std::vector<std::string> failures(jobs.size());
  ProgressBar progress(jobs.size(), options.quiet);
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t j; (j = next++) < jobs.size();) {
      const StudyJob& job = jobs[j];
      const std::string what = fmt::format("{} {} seed {}", job.scenario, job.board, job.seed);
      try {
        results[j] = run_job(job, options, detectors, settings, options.out / "runs" / job.scenario / job.board / fmt::format("seed{}", job.seed));
      } catch (const std::exception& e) {
        failures[j] = fmt::format("{}: {}", what, e.what());
      }
      progress.done(what);
    }
  };
  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  const auto threads = static_cast<std::size_t>(options.threads > 0 ? static_cast<unsigned>(options.threads) : hardware);
  const tbb::global_control tbb_threads(tbb::global_control::max_allowed_parallelism, threads);
  std::vector<std::thread> pool_threads;
  for (std::size_t t = 0; t < std::min(threads, jobs.size()); ++t) pool_threads.emplace_back(worker);
  for (auto& t : pool_threads) t.join();
  for (const auto& f : failures)
    if (!f.empty()) throw std::runtime_error(f);
  if (!options.keep_recordings) std::filesystem::remove_all(options.out / "runs");

  nlohmann::ordered_json study;
  std::set<std::string> disturbed, controls;
  for (const auto& job : jobs) (job.control ? controls : disturbed).insert(job.scenario);
  study["suite"] = options.suite;
  study["seeds"] = options.seeds;
  if (options.first_seed) study["first_seed"] = options.first_seed;
  if (options.turn_deg != 0.0) study["turn_deg"] = options.turn_deg;  // only when set: untransformed studies' files stay as they were
  if (options.move_to) study["move_to"] = {options.move_to->first, options.move_to->second};
  study["boards"] = options.boards;
  study["major_deg"] = options.major_deg;
  study["disturbed_walks"] = disturbed;
  study["control_walks"] = controls;

  // per detector and threshold: per board, and the worst over the boards
  std::vector<Candidate> candidates;
  Plot plot{"Magnetic-disturbance detectors: the threshold sweep", "recall (events above " + fmt::format("{:g}", options.major_deg) + " deg)",
            "precision", {}, {}};
  study["detectors"] = nlohmann::ordered_json::array();
  for (std::size_t d = 0; d < detectors.size(); ++d) {
    nlohmann::ordered_json dj = {{"detector", detectors[d]}, {"thresholds", nlohmann::ordered_json::array()}};
    std::vector<Series> curves;
    for (std::size_t b = 0; b < options.boards.size(); ++b)
      curves.push_back({detectors[d] + " (" + options.boards[b] + ")", {}, {}, palette(d), b > 0, true});
    for (std::size_t t = 0; t < options.thresholds.size(); ++t) {
      std::vector<Row> rows;
      nlohmann::ordered_json tj = {{"threshold", options.thresholds[t]}};
      for (std::size_t b = 0; b < options.boards.size(); ++b) {
        rows.push_back(pool(jobs, results, options.boards[b], d, t));
        tj["boards"][options.boards[b]] = row_json(rows.back());
        if (!std::isnan(rows.back().recall) && !std::isnan(rows.back().precision)) {
          curves[b].x.push_back(rows.back().recall);
          curves[b].y.push_back(rows.back().precision);
        }
      }
      const Row worst = worst_of(rows);
      tj["worst_board"] = row_json(worst);
      dj["thresholds"].push_back(tj);
      candidates.push_back({detectors[d], options.thresholds[t], worst, d, t});
    }
    for (auto& c : curves) plot.series.push_back(std::move(c));
    study["detectors"].push_back(dj);
  }

  // the winner: the best worst-board F1 among those within the false-alarm limit on every
  // control walk (shorter latency breaks ties); with none within it, the fewest false alarms
  const Candidate* winner = nullptr;
  for (const auto& c : candidates) {
    if (!within(c, options.max_false_alarms_per_min) || std::isnan(c.worst.f1)) continue;
    if (!winner || c.worst.f1 > winner->worst.f1 || (c.worst.f1 == winner->worst.f1 && c.worst.latency_s < winner->worst.latency_s)) winner = &c;
  }
  const bool within_limit = winner != nullptr;
  if (!winner)
    for (const auto& c : candidates)
      if (!winner || c.worst.false_alarms_per_min_max < winner->worst.false_alarms_per_min_max) winner = &c;
  study["winner"] = {{"detector", winner->detector},
                     {"threshold", winner->threshold},
                     {"f1", number(winner->worst.f1)},
                     {"latency_s", number(winner->worst.latency_s)},
                     {"false_alarms_per_min_max", number(winner->worst.false_alarms_per_min_max)},
                     {"event_detection_rate", number(winner->worst.event_rate)},
                     {"within_false_alarm_limit", within_limit},
                     {"false_alarms_per_min_limit", options.max_false_alarms_per_min},
                     {"meets_targets", within_limit && winner->worst.f1 >= 0.9 && winner->worst.latency_s <= 0.5}};
  study["winner"]["by_environment"] = by_environment(jobs, results, options.boards, candidates, *winner, options.max_false_alarms_per_min);

  // what gating buys: the attitude core's heading RMSE, median over the disturbed walks
  const auto gates = synthetic_gate_names();
  for (const auto& board : options.boards) {
    for (std::size_t g = 0; g < gates.size(); ++g) {
      std::vector<double> on_disturbed, on_controls, while_disturbed;
      for (std::size_t j = 0; j < jobs.size(); ++j) {
        if (jobs[j].board != board) continue;
        (jobs[j].control ? on_controls : on_disturbed).push_back(results[j].heading_rmse_deg[g]);
        if (!jobs[j].control) while_disturbed.push_back(results[j].heading_rmse_disturbed_deg[g]);
      }
      study["gating"][board][gates[g]] = {{"heading_rmse_deg_while_disturbed", number(median(while_disturbed))},
                                          {"heading_rmse_deg_disturbed_walks", number(median(on_disturbed))},
                                          {"heading_rmse_deg_control_walks", number(median(on_controls))}};
    }
  }
  // and the aided INS's: heading (causal) and position drift with its magnetometer gated
  for (const auto& board : options.boards) {
    for (std::size_t g = 0; g < gates.size(); ++g) {
      std::vector<double> while_disturbed, heading_controls, causal_disturbed, smoothed_disturbed, causal_controls;
      for (std::size_t j = 0; j < jobs.size(); ++j) {
        if (jobs[j].board != board) continue;
        const auto& a = results[j].aided[g];
        if (jobs[j].control) {
          heading_controls.push_back(a.heading_rmse_deg), causal_controls.push_back(a.causal_max_error_m);
        } else {
          while_disturbed.push_back(a.heading_rmse_disturbed_deg);
          causal_disturbed.push_back(a.causal_max_error_m), smoothed_disturbed.push_back(a.smoothed_max_error_m);
        }
      }
      study["aided_ins_gating"][board][gates[g]] = {{"heading_rmse_deg_while_disturbed", number(median(while_disturbed))},
                                                   {"heading_rmse_deg_control_walks", number(median(heading_controls))},
                                                   {"causal_max_error_m_disturbed_walks", number(median(causal_disturbed))},
                                                   {"smoothed_max_error_m_disturbed_walks", number(median(smoothed_disturbed))},
                                                   {"causal_max_error_m_control_walks", number(median(causal_controls))}};
    }
  }
  // the same heading by the place's own field: a gate buys most where the place is quiet, and
  // where the building's own field is flagged with the sources it keeps out the very samples
  // that would hold the heading
  for (const auto& [environment, walks] : walks_by_environment(jobs))
    for (const auto& board : options.boards)
      for (std::size_t g = 0; g < gates.size(); ++g) {
        std::vector<double> while_disturbed;
        for (std::size_t j = 0; j < jobs.size(); ++j)
          if (jobs[j].board == board && !jobs[j].control && jobs[j].environment == environment)
            while_disturbed.push_back(results[j].aided[g].heading_rmse_disturbed_deg);
        study["aided_ins_gating_by_environment"][environment][board][gates[g]] = number(median(while_disturbed));
      }

  // every recording at each detector's own gate (threshold 1, when swept): what the pooled
  // numbers are made of
  const auto own = std::find(options.thresholds.begin(), options.thresholds.end(), 1.0);
  if (own != options.thresholds.end()) {
    const auto t = static_cast<std::size_t>(own - options.thresholds.begin());
    study["recordings"] = nlohmann::ordered_json::array();
    for (std::size_t j = 0; j < jobs.size(); ++j) {
      nlohmann::ordered_json rj = {{"scenario", jobs[j].scenario}, {"board", jobs[j].board}, {"seed", jobs[j].seed}, {"control", jobs[j].control}};
      for (std::size_t d = 0; d < detectors.size(); ++d) {
        const DetectionCounts& c = results[j].counts[d][t];
        const double tp = c.true_positives, fp = c.false_positives, fn = c.false_negatives;
        rj["detectors"][detectors[d]] = {{"events", c.events},
                                         {"events_found", c.events_found},
                                         {"recall", number(tp + fn > 0 ? tp / (tp + fn) : kNaN)},
                                         {"precision", number(tp + fp > 0 ? tp / (tp + fp) : kNaN)},
                                         {"false_alarms_per_min", number(c.minutes > 0 ? c.false_alarms / c.minutes : kNaN)}};
      }
      for (std::size_t g = 0; g < gates.size(); ++g) {
        rj["heading_rmse_deg"][gates[g]] = number(results[j].heading_rmse_deg[g]);
        rj["heading_rmse_deg_while_disturbed"][gates[g]] = number(results[j].heading_rmse_disturbed_deg[g]);
        const auto& a = results[j].aided[g];
        rj["aided_ins"][gates[g]] = {{"heading_rmse_deg", number(a.heading_rmse_deg)},
                                     {"heading_rmse_deg_while_disturbed", number(a.heading_rmse_disturbed_deg)},
                                     {"causal_max_error_m", number(a.causal_max_error_m)},
                                     {"smoothed_max_error_m", number(a.smoothed_max_error_m)}};
      }
      study["recordings"].push_back(rj);
    }
  }
  if (!options.real_data.empty()) study["broad_disturbed"] = broad_disturbed(options, settings);
  const std::string svg = svg_plot(plot);
  write_file_atomic(options.out / "study.json", study.dump(2) + "\n");
  write_file_atomic(options.out / "study.svg", svg);
  write_file_atomic(options.out / "study.md", disturbance_study_markdown(study));
  write_file_atomic(options.out / "report.html", "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>navbench study disturbance</title></head>\n<body>\n" +
                                                     disturbance_study_html(study, svg) + "</body></html>\n");
  return study;
}

}  // namespace navbench::bench

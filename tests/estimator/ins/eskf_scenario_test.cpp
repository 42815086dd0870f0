// The aided INS on whole simulated scenarios, over seeds the bench's suite (1-10) and its
// tuning (1-6) did not use, and two properties of its contract: the causal track is causal,
// and the smoother only ever improves on it where fixes lie on both sides.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <utility>

#include <gtest/gtest.h>

#include "bench/pipeline.h"
#include "bench/scenario_transform.h"
#include "common/error.h"
#include "common/board_log.h"
#include "common/track_io.h"
#include "common/truth_io.h"
#include "common/recording_io.h"
#include "estimator/ins/checkpointed_smoother.h"
#include "estimator/ins/eskf.h"
#include "estimator/recording_driver.h"
#include "estimator/registry.h"
#include "tests/bench/test_util.h"

namespace navbench::estimator {
namespace {

double metric(const std::vector<bench::TrackScore>& scores, TrackKind kind, const std::string& name) {
  for (const auto& s : scores)
    if (s.kind == kind)
      for (const auto& [n, v] : s.metrics)
        if (n == name) return v;
  return -1;
}

std::vector<bench::TrackScore> run_estimator(const bench::Scenario& scenario, std::uint64_t seed, const std::string& tag,
                                            const std::string& estimator = "eskf") {
  const auto dir = testing::fresh_dir("eskf_" + scenario.name + "_" + tag + std::to_string(seed) + "_" + estimator);
  bench::simulate_to_dir(scenario, seed, dir / "rec");
  bench::estimate_dir(estimator, dir / "rec" / "recording", dir / "est");
  return bench::score_estimate(dir / "rec" / "answer", dir / "est");
}
std::vector<bench::TrackScore> run_eskf(const bench::Scenario& scenario, std::uint64_t seed, const std::string& tag) {
  return run_estimator(scenario, seed, tag);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

// eskf over seeds first..last: the median of each (track, metric) asked for, in that order.
std::vector<double> eskf_medians(const bench::Scenario& scenario, std::uint64_t first, std::uint64_t last, const std::string& tag,
                                 const std::vector<std::pair<TrackKind, std::string>>& wanted) {
  std::vector<std::vector<double>> values(wanted.size());
  for (std::uint64_t seed = first; seed <= last; ++seed) {
    const auto scores = run_eskf(scenario, seed, tag);
    for (std::size_t i = 0; i < wanted.size(); ++i) values[i].push_back(metric(scores, wanted[i].first, wanted[i].second));
  }
  std::vector<double> medians;
  for (const auto& v : values) medians.push_back(median(v));
  return medians;
}

// The scenario simulated with this seed into dir/SEED: that folder, and its recording and answer.
// (A struct, not a pair to bind: clang before 16 lets no lambda capture a structured binding.)
struct SimulatedSeed {
  std::filesystem::path dir;
  bench::SimulationDirs dirs;
};
SimulatedSeed simulate_seed(const bench::Scenario& scenario, std::uint64_t seed, const std::filesystem::path& dir) {
  const auto sim = dir / std::to_string(seed);
  bench::simulate_to_dir(scenario, seed, sim);
  return {sim, bench::simulation_dirs(sim)};
}

// One simulated seed, estimated with the defaults and with an options file: the smoothed
// track's `name` metric for each, {defaults, with options}.
std::pair<double, double> smoothed_metric_with_and_without(const bench::Scenario& scenario, std::uint64_t seed,
                                                            const std::filesystem::path& dir, const std::filesystem::path& options,
                                                            const std::string& name) {
  const SimulatedSeed sim = simulate_seed(scenario, seed, dir);
  auto score = [&](const std::filesystem::path& file, const char* out) {
    bench::estimate_dir("eskf", sim.dirs.recording, sim.dir / out, file);
    return metric(bench::score_estimate(sim.dirs.answer, sim.dir / out), TrackKind::kSmoothed, name);
  };
  return {score({}, "defaults"), score(options, "options")};
}

// The same summed over seeds first..last: {defaults, with options}.
std::pair<double, double> summed_smoothed_metric_with_and_without(const bench::Scenario& scenario, std::uint64_t first,
                                                                  std::uint64_t last, const std::filesystem::path& dir,
                                                                  const std::filesystem::path& options, const std::string& name) {
  std::pair<double, double> sums{0.0, 0.0};
  for (std::uint64_t seed = first; seed <= last; ++seed) {
    const auto one = smoothed_metric_with_and_without(scenario, seed, dir, options, name);
    sums.first += one.first;
    sums.second += one.second;
  }
  return sums;
}

// Issue 14 asks 0.4 m (median) on the seed's walk facing east, 0.5 m facing north. Over
// seeds 1-20 the smoothed track reaches 0.50 m (the seed's best method 0.95 m); held here:
// the median under 0.7 m at either heading, and below the seed's method on the same seeds.
TEST(EskfScenario, SeedsWalkAtEitherHeadingBeatsTheSeedsMethod) {
  const auto east = bench::load_scenario("thesis_out_and_back");
  std::vector<double> e, n, seed_method;
  for (std::uint64_t seed = 111; seed <= 117; ++seed) {
    e.push_back(metric(run_eskf(east, seed, "east"), TrackKind::kSmoothed, "max_error_m"));
    n.push_back(metric(run_eskf(bench::turned(east, 90.0), seed, "north"), TrackKind::kSmoothed, "max_error_m"));
    seed_method.push_back(metric(run_estimator(east, seed, "east", "thesis-parallel-double"), TrackKind::kSmoothed, "max_error_m"));
  }
  EXPECT_LT(median(e), 0.7);
  EXPECT_LT(median(n), 0.7);
  EXPECT_LT(median(e), median(seed_method));
}

// The GNSS walk with outages: the smoothed track beats the fixes it was given, and the
// filter carries the position through every outage to a few per cent of the distance.
TEST(EskfScenario, OutagesAreBridged) {
  const auto m = eskf_medians(bench::load_scenario("walk_rectangle_outages"), 111, 113, "",
                              {{TrackKind::kCausal, "outage_drift_pct"}, {TrackKind::kSmoothed, "ate_rmse_m"}});
  EXPECT_LT(m[0], 6.0);
  EXPECT_GT(m[0], 0.0);
  EXPECT_LT(m[1], 2.5);  // the receiver's own error is 1.6 m RMS per axis
}

// The receiver's Doppler velocity (RMC) holds the heading where the compass is weak: on the
// straight walk carried to 60.2 N (horizontal field 15 uT) and turned north, the same
// recordings with their RMC sentences taken out (a receiver that sends GGA only) leave the
// causal track further off through the underpass. Measured on seeds 201-206 of a copy of the
// scenario under another name (another board): causal median 1.79 m with RMC, 2.20 m without.
TEST(EskfScenario, ReceiverVelocityHoldsTheHeadingWhereTheCompassIsWeak) {
  const auto scenario = bench::moved(bench::turned(bench::load_scenario("walk_straight_100m"), 90.0), 60.17, 24.94);
  std::vector<double> with_rmc, without_rmc;
  for (std::uint64_t seed = 141; seed <= 146; ++seed) {
    const auto dir = testing::fresh_dir("eskf_rmc_" + std::to_string(seed));
    bench::simulate_to_dir(scenario, seed, dir / "rec");
    const auto recording = dir / "rec" / "recording", gga_only = dir / "gga_only";
    std::filesystem::copy(recording, gga_only);
    std::ifstream in(recording / "gnss.nmea", std::ios::binary);
    std::ofstream out(gga_only / "gnss.nmea", std::ios::binary | std::ios::trunc);
    for (std::string line; std::getline(in, line);)
      if (line.find("RMC") == std::string::npos) out << line << '\n';
    out.close();
    for (const auto& [rec, scores] : {std::pair{recording, &with_rmc}, std::pair{gga_only, &without_rmc}}) {
      const auto est = dir / ("est_" + rec.filename().string());
      bench::estimate_dir("eskf", rec, est);
      scores->push_back(metric(bench::score_estimate(dir / "rec" / "answer", est), TrackKind::kCausal, "max_error_m"));
    }
  }
  EXPECT_LT(median(with_rmc), 0.9 * median(without_rmc)) << "with RMC " << median(with_rmc) << " m, without " << median(without_rmc) << " m";
}

// What the filter knew at time t does not depend on anything recorded after it: the log
// cut at 20 s gives the same causal track up to 19.5 s (the rest detector looks 0.25 s ahead).
TEST(EskfScenario, CausalTrackIsCausal) {
  const auto dir = testing::fresh_dir("eskf_causal");
  bench::simulate_to_dir(bench::load_scenario("thesis_out_and_back"), 121, dir);
  const auto rec = dir / "recording";
  const SessionInfo session = read_session_info(rec / "recording.json");
  const BoardDatasheet sheet = load_board_datasheet_by_name(session.board);
  std::vector<LogSlot> slots;
  BoardLogReader reader(rec / "board.log");
  while (auto slot = reader.next()) slots.push_back(*slot);
  const auto refs = read_reference_points(rec / "reference_points.csv");
  const auto causal_track = [&](std::size_t n) {
    SessionInfo cut = session;
    cut.duration_s = session.duration_s * static_cast<double>(n) / static_cast<double>(slots.size());
    Eskf eskf(ins::EskfOptions{});
    eskf.start(sheet, cut);
    for (const auto& r : refs)
      if (to_seconds(r.t_ns) < cut.duration_s) eskf.feed_reference(r);
    for (std::size_t k = 0; k < n; ++k) eskf.feed_sample(slots[k]);
    return *eskf.finish().causal;
  };
  const Track whole = causal_track(slots.size());
  const std::size_t cut = static_cast<std::size_t>(20.0 / session.duration_s * static_cast<double>(slots.size()));
  const Track part = causal_track(cut);
  std::size_t compared = 0;
  for (std::size_t k = 0; k < part.samples.size() && to_seconds(part.samples[k].t_ns) < 19.5; ++k, ++compared)
    ASSERT_LT((part.samples[k].p_n - whole.samples[k].p_n).norm(), 1e-9) << "sample " << k;
  EXPECT_GT(compared, 150u);  // the tracks are at the 10 Hz epochs
  // and after the cut the whole recording's reference point at 38 s has not reached back
  EXPECT_GT((whole.samples.back().p_n - part.samples.back().p_n).norm(), 0.0);
}

// Under a memory budget of a few segments the smoother re-runs the filter from checkpoints and
// must give bit for bit the tracks of one pass (the 10.5 h recording relies on it).
// A walker and a wheeled carrier (whose stops read the filter's recent motion along the
// track, wheeled_stop.h, which each checkpoint must carry).
TEST(EskfScenario, SmoothingFromCheckpointsGivesTheOnePassTracks) {
  for (const char* scenario : {"walk_straight_100m", "trolley_rectangle"}) {
    SCOPED_TRACE(scenario);
    const auto dir = testing::fresh_dir(std::string("eskf_checkpoints_") + scenario);
    bench::simulate_to_dir(bench::load_scenario(scenario), 131, dir);
    const auto estimate = [&](double memory_mb) {
      ins::EskfOptions o;
      o.smoother_memory_mb = memory_mb;
      Eskf eskf(o);
      return run_on_recording(eskf, bench::simulation_dirs(dir).recording).estimate;
    };
    const Estimate one_pass = estimate(256.0);
    // about 4 kB an epoch: 0.05 MB holds some 12 epochs (1.2 s), so that every stop of the
    // trolley begins within its lookback of a checkpoint
    const Estimate segmented = estimate(0.05);
    ASSERT_TRUE(one_pass.smoothed && segmented.smoothed);
    ASSERT_EQ(one_pass.smoothed->samples.size(), segmented.smoothed->samples.size());
    ASSERT_GT(one_pass.smoothed->samples.size(), 800u);
    ASSERT_LT(ins::segment_epochs_within(0.05) * 50, one_pass.smoothed->samples.size());  // many segments
    for (std::size_t k = 0; k < one_pass.smoothed->samples.size(); ++k) {
      const TrackSample &a = one_pass.smoothed->samples[k], &b = segmented.smoothed->samples[k];
      ASSERT_EQ(a.p_n, b.p_n) << "smoothed sample " << k;
      ASSERT_EQ(a.q_nb->coeffs(), b.q_nb->coeffs()) << "smoothed sample " << k;
      ASSERT_EQ(*a.P_p_m2, *b.P_p_m2) << "smoothed sample " << k;
      ASSERT_EQ(one_pass.causal->samples[k].p_n, segmented.causal->samples[k].p_n) << "causal sample " << k;
    }
    EXPECT_EQ(one_pass.calibration.gyro->bias_counts, segmented.calibration.gyro->bias_counts);
  }
}

// The tracks report the board's attitude, whose tilt the filter cannot tell from the
// accelerometer's misalignment (a trolley never turns over): the reported tilt variance must
// cover the error the truth shows. Per axis over the modern board's trolley walk, the mean
// squared tilt error over its variance: seeds 1-20 median 0.93 (0.05-5.4; a constant error per
// run spreads like chi-square with one degree of freedom per axis); before the datasheet's
// cross-axis sensitivity was added to it, median 173 (10-728). Here seeds 141-143: 4.1, 0.2, 3.1.
TEST(EskfScenario, ReportedTiltUncertaintyCoversTheTriadsMisalignment) {
  bench::Scenario scenario = bench::load_scenario("trolley_rectangle");
  scenario.board.preset = "modern-mems";
  std::vector<double> tilt_nees;
  for (std::uint64_t seed : {141, 142, 143}) {
    const auto dir = testing::fresh_dir("eskf_tilt_" + std::to_string(seed));
    bench::simulate_to_dir(scenario, seed, dir);
    const auto [recording, answer] = bench::simulation_dirs(dir);
    bench::estimate_dir("eskf", recording, dir / "est");
    const Truth truth = read_truth_csv(answer / "truth.csv");
    const Track track = read_track(dir / "est" / "estimate.csv");
    double sum = 0;
    std::size_t n = 0, i = 0;
    for (const TrackSample& s : track.samples) {
      while (i + 1 < truth.samples.size() && truth.samples[i + 1].t_ns <= s.t_ns) ++i;
      const Quat q_true = truth.samples[i].q_nb;
      const Eigen::AngleAxisd turn((q_true * s.q_nb->conjugate()).normalized());  // q_true = Exp(e) q_est, ENU
      const Vec3 e = turn.angle() * turn.axis();
      for (int axis = 0; axis < 2; ++axis) sum += e[axis] * e[axis] / (*s.P_th_rad2)(axis, axis);
      n += 2;
    }
    tilt_nees.push_back(sum / static_cast<double>(n));
  }
  EXPECT_LT(median(tilt_nees), 6.0) << tilt_nees[0] << " " << tilt_nees[1] << " " << tilt_nees[2];
  EXPECT_GT(median(tilt_nees), 0.05);  // and not so loose as to say nothing
}

// The trolley on its level floor, on the seed's board: nothing measures its speed, so a tilt
// error of 1 deg leaks 0.17 m/s^2 of gravity into it. The ground's level (no vertical speed in
// ENU, nor along the body's z beyond its pitch) is what holds the tilt while it rolls, and the
// rest detector must not take a quietly rolling cart for a stop. Over seeds 111-117 the
// smoothed max error's median went from 9.6 to 4.0 m and the causal one's from 44 to 12 m;
// since the board's mount is a state, with a body that hardly pitches and a stop held 0.6 s
// (docs/ins.md, "The board's mount"), the medians over seeds 121-125 are 1.05 and 6.7 m.
// A real floor is not level (sim/floor_surface.h: 2 mrad RMS of slope, what a finished floor
// is built to) and costs the filter what the level floor gave it (docs/ins.md, "The trolley's
// floor"): over the same seeds 3.8 and 9.6 m when measured.
TEST(EskfScenario, TrolleyOnALevelFloorHoldsItsTilt) {
  bench::Scenario level = bench::load_scenario("trolley_rectangle");
  level.trolley.floor_slope_rms_mrad = 0.0;
  const auto m = eskf_medians(level, 121, 125, "level",
                              {{TrackKind::kSmoothed, "max_error_m"}, {TrackKind::kCausal, "max_error_m"}});
  EXPECT_LT(m[0], 2.0);
  EXPECT_LT(m[1], 12.0);
  const auto real = eskf_medians(bench::load_scenario("trolley_rectangle"), 121, 125, "real",
                                 {{TrackKind::kSmoothed, "max_error_m"}, {TrackKind::kCausal, "max_error_m"}});
  RecordProperty("real_floor_smoothed_m", std::to_string(real[0]));
  RecordProperty("real_floor_causal_m", std::to_string(real[1]));
  EXPECT_LT(real[0], 5.5);
  EXPECT_LT(real[1], 17.0);
}

// A trolley on a smooth floor (its wheels shaking the board by 0.05 m/s^2 instead of 0.3)
// reads like rest to the board for most of each leg. The stops must be the ones it braked
// into (estimator/ins/wheeled_stop.h): without that test (wheeled_stop_lookback_s: 0) the
// filter stops with the detector while the cart rolls on. Seeds 311-315, smoothed max error
// when measured: 0.07-0.18 m (median 0.16 m) with the test, 2.2-6.7 m on three of them
// without (median 2.2 m); the rough floor: 0.15-0.2 m.
TEST(EskfScenario, ASmoothRideIsNotTakenForStops) {
  bench::Scenario smooth = bench::load_scenario("trolley_out_and_back");
  smooth.trolley.vibration_rms_mps2 = 0.05;
  const auto dir = testing::fresh_dir("eskf_smooth_ride");
  const auto options = dir / "every_stop.yaml";
  std::ofstream(options) << "wheeled_stop_lookback_s: 0\n";
  std::vector<double> tested, untested;
  for (std::uint64_t seed = 311; seed <= 315; ++seed) {
    const auto [with_test, without] = smoothed_metric_with_and_without(smooth, seed, dir, options, "max_error_m");
    tested.push_back(with_test);
    untested.push_back(without);
  }
  EXPECT_LT(median(tested), 0.5);
  EXPECT_GT(median(untested), 1.0);
}

// At a stop the magnetometer reads the same place's field again and again; its error there
// (the room's field, the soft iron at that heading) does not average out, so the filter fuses
// it only while the board moves. Fusing it at rest too makes the attitude more overconfident:
// on the modern board's trolley the smoothed attitude NEES median over seeds 1-20 is 4.5
// without and 6.0 with; here the mean over seeds 141-146 (12.7 against 15.3 when measured).
TEST(EskfScenario, MagnetometerAtRestIsNotFusedAgainAndAgain) {
  bench::Scenario scenario = bench::load_scenario("trolley_rectangle");
  scenario.board.preset = "modern-mems";
  const auto dir = testing::fresh_dir("eskf_mag_at_rest");
  {
    std::ofstream(dir / "at_rest.yaml") << "mag_while_still: true\n";
  }
  const auto [moving_only, at_rest_too] = summed_smoothed_metric_with_and_without(scenario, 141, 146, dir, dir / "at_rest.yaml", "nees_attitude_mean");
  EXPECT_LT(moving_only, at_rest_too);
}

// The magnetometer gate is one of the disturbance tests, the builtin one or none; another name
// is refused naming the field and the names known.
TEST(EskfScenario, AnUnknownMagnetometerGateIsRefused) {
  try {
    make_estimator("eskf", YAML::Load("mag_gate: compass"));
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("mag_gate"), std::string::npos) << what;
    EXPECT_NE(what.find("unknown gate 'compass' (known: builtin, none, field-norm"), std::string::npos) << what;
  }
  EXPECT_NO_THROW(make_estimator("eskf", YAML::Load("mag_gate: combined")));
}

// A study's perfect detector hands the filter its verdicts (Eskf::override_mag_verdicts): none
// set, the filter takes every field sample, exactly as with no gate; every one set, it takes
// none, and its heading then comes from the start and the gyro alone; a count that is not the
// board log's is refused.
TEST(EskfScenario, MagnetometerVerdictsFromOutsideReplaceTheGate) {
  const auto dir = testing::fresh_dir("eskf_mag_verdicts");
  bench::simulate_to_dir(bench::load_scenario("walk_magnetic_sources"), 171, dir);
  const auto recording = dir / "recording";
  const std::size_t samples = read_board_log(recording / "board.log", 12).slots.size();
  const auto causal = [&](const std::string& gate, std::optional<std::vector<bool>> verdicts) {
    ins::EskfOptions options;
    options.mag_gate = gate;
    Eskf eskf(options);
    if (verdicts) eskf.override_mag_verdicts(*verdicts);
    return run_on_recording(eskf, recording).estimate.causal->samples;
  };
  const auto ungated = causal("none", std::nullopt);
  const auto all_trusted = causal("builtin", std::vector<bool>(samples, false));
  ASSERT_EQ(ungated.size(), all_trusted.size());
  for (std::size_t k = 0; k < ungated.size(); k += 97) {
    EXPECT_EQ(ungated[k].p_n, all_trusted[k].p_n) << k;
    EXPECT_EQ(ungated[k].q_nb->coeffs(), all_trusted[k].q_nb->coeffs()) << k;
  }
  const auto none_trusted = causal("builtin", std::vector<bool>(samples, true));
  EXPECT_NE(ungated.back().q_nb->coeffs(), none_trusted.back().q_nb->coeffs());
  ins::EskfOptions options;
  Eskf short_of_samples(options);
  short_of_samples.override_mag_verdicts(std::vector<bool>(samples - 1, false));
  EXPECT_THROW(run_on_recording(short_of_samples, recording), SolveError);
}

// What each part buys on a turning walk: the aided filter against dead reckoning and the seed's method.
TEST(EskfScenario, BeatsDeadReckoningAndTheSeedsMethodOnTheCircle) {
  const auto dir = testing::fresh_dir("eskf_circle");
  bench::simulate_to_dir(bench::load_scenario("walk_circle"), 131, dir / "rec");
  double best = 1e9;
  std::map<std::string, double> max_error;
  for (const std::string name : {"eskf", "dead-reckoning", "thesis-parallel-double-gnss"}) {
    bench::estimate_dir(name, dir / "rec" / "recording", dir / name);
    for (const auto& [n, v] : bench::score_dirs(dir / "rec" / "answer", dir / name))
      if (n == "max_error_m") max_error[name] = v;
    best = std::min(best, max_error[name]);
  }
  EXPECT_EQ(best, max_error["eskf"]);
  EXPECT_LT(max_error["eskf"], 3.0);
  EXPECT_GT(max_error["dead-reckoning"], 10 * max_error["eskf"]);
}

// A walker's vertical speed fused as its stride mean (stride_fusion.h) leaves the gait's bob
// out of the residual, so the accelerometer's z sensitivity is learned near its true value;
// fused instant by instant, the bob teaches a scale that shrinks the gait. On the straight
// walk, seeds 161-166 (not used to choose the model, which was compared on the standard
// suite's 1-10 and then on 101-110): stride mean 0.2-2.9 % off, instant by instant 9.8-12.8 %
// off. The board's own sensitivities spread by 2 % (1-sigma), so the first is held to that.
TEST(EskfScenario, WalkersZSensitivityIsLearnedNearTheTruth) {
  const bench::Scenario scenario = bench::load_scenario("walk_straight_100m");
  const auto dir = testing::fresh_dir("eskf_walker_z_scale");
  {
    std::ofstream(dir / "instant.yaml") << "walker_vertical_over_stride: false\n";
  }
  std::vector<double> over_stride, instant;
  for (std::uint64_t seed = 161; seed <= 163; ++seed) {
    const auto [stride, one_by_one] = smoothed_metric_with_and_without(scenario, seed, dir, dir / "instant.yaml", "cal_accel_z_scale_err_pct");
    over_stride.push_back(std::abs(stride));
    instant.push_back(std::abs(one_by_one));
  }
  EXPECT_LT(median(over_stride), 2.0);
  EXPECT_GT(median(instant), 5.0);
}

// The instant "no sideways speed" reads the walker's sway as heading and drags the speed
// (stride_fusion.h); the step pair, the default, leaves the sway out. On the modern board the
// outage walk with the pair is closer: seeds 1-10 (causal outage drift median 3.61 -> 3.07 %,
// lower on each of the ten; smoothed ATE 1.43 -> 1.12 m, lower on nine, the tenth equal) and
// 131-133 (lower on both, each), of which this takes two; they chose nothing.
TEST(EskfScenario, WalkersSwayLeftOutOfTheSidewaysSpeedKeepsTheOutageWalkCloser) {
  bench::Scenario scenario = bench::load_scenario("walk_rectangle_outages");
  scenario.board.preset = "modern-mems";
  const auto dir = testing::fresh_dir("eskf_step_pair");
  {
    std::ofstream(dir / "instant.yaml") << "walker_sideways: instant\n";
    std::ofstream(dir / "pair.yaml") << "walker_sideways: step-pair\n";
  }
  // the smoothed ATE over both seeds: since a walker's stops are taken (2026-12-22) seed 132
  // comes out even (0.7204 against 0.7199 m), seed 131 still clearly apart
  double ate_pair = 0, ate_instant = 0;
  for (std::uint64_t seed = 131; seed <= 132; ++seed) {
    const SimulatedSeed sim = simulate_seed(scenario, seed, dir);
    auto scores = [&](const char* model) {
      bench::estimate_dir("eskf", sim.dirs.recording, sim.dir / model, dir / (std::string(model) + ".yaml"));
      return bench::score_estimate(sim.dirs.answer, sim.dir / model);
    };
    const auto instant = scores("instant"), pair = scores("pair");
    EXPECT_LT(metric(pair, TrackKind::kCausal, "outage_drift_pct"), metric(instant, TrackKind::kCausal, "outage_drift_pct")) << seed;
    EXPECT_GT(metric(pair, TrackKind::kCausal, "outage_drift_pct"), 0.0) << seed;
    ate_pair += metric(pair, TrackKind::kSmoothed, "ate_rmse_m");
    ate_instant += metric(instant, TrackKind::kSmoothed, "ate_rmse_m");
  }
  EXPECT_LT(ate_pair, 0.97 * ate_instant);
}

// Unseen seeds of the stairs: the climb passes find the floor better and the height closer on
// every seed, and the causal track, which must not know the future, is the first pass's.
TEST(EskfScenario, ClimbingTheFlightsKeepsTheHeightAndLeavesTheCausalTrack) {
  const bench::Scenario scenario = bench::load_scenario("stairs_3_floors");
  const auto dir = testing::fresh_dir("eskf_climb");
  std::ofstream(dir / "flat.yaml") << "stair_rise_m: 0\n";
  std::vector<double> floor_climbed, floor_flat;
  for (std::uint64_t seed = 131; seed <= 133; ++seed) {
    const SimulatedSeed sim = simulate_seed(scenario, seed, dir);
    bench::estimate_dir("eskf", sim.dirs.recording, sim.dir / "climbed");
    bench::estimate_dir("eskf", sim.dirs.recording, sim.dir / "flat", dir / "flat.yaml");
    const auto climbed = bench::score_estimate(sim.dirs.answer, sim.dir / "climbed");
    const auto flat = bench::score_estimate(sim.dirs.answer, sim.dir / "flat");
    EXPECT_LT(metric(climbed, TrackKind::kSmoothed, "vertical_rmse_m"), metric(flat, TrackKind::kSmoothed, "vertical_rmse_m")) << seed;
    EXPECT_GE(metric(climbed, TrackKind::kSmoothed, "floor_correct_pct"), metric(flat, TrackKind::kSmoothed, "floor_correct_pct")) << seed;
    floor_climbed.push_back(metric(climbed, TrackKind::kSmoothed, "floor_correct_pct"));
    floor_flat.push_back(metric(flat, TrackKind::kSmoothed, "floor_correct_pct"));
    const Track causal_climbed = read_track(sim.dir / "climbed" / "estimate_causal.csv");
    const Track causal_flat = read_track(sim.dir / "flat" / "estimate_causal.csv");
    ASSERT_EQ(causal_climbed.samples.size(), causal_flat.samples.size());
    for (std::size_t i = 0; i < causal_climbed.samples.size(); ++i)
      ASSERT_EQ(causal_climbed.samples[i].p_n, causal_flat.samples[i].p_n) << seed << " sample " << i;
  }
  EXPECT_GT(median(floor_climbed), median(floor_flat) + 0.5);
}

// How far the track moves over each of the truth's stops after the start (their inner
// part: a stop's own ends are the walker slowing and starting), horizontally (m).
std::vector<double> travel_over_the_stops(const Truth& truth, const Track& track) {
  std::vector<double> travels;
  std::size_t i = 0;
  while (i < truth.samples.size() && truth.samples[i].stationary) ++i;  // the start
  while (i < truth.samples.size()) {
    while (i < truth.samples.size() && !truth.samples[i].stationary) ++i;
    const std::size_t begin = i;
    while (i < truth.samples.size() && truth.samples[i].stationary) ++i;
    if (i == begin) break;
    const TimeNs from = truth.samples[begin].t_ns + from_seconds(0.3), to = truth.samples[i - 1].t_ns - from_seconds(0.3);
    std::optional<Vec3> first;
    Vec3 last = Vec3::Zero();
    for (const auto& s : track.samples) {
      if (s.t_ns < from || s.t_ns > to) continue;
      if (!first) first = s.p_n;
      last = s.p_n;
    }
    if (first) travels.push_back((last - *first).head<2>().norm());
  }
  if (travels.empty()) throw std::logic_error("no stop in the walk");
  return travels;
}

// The seed's walk turns round on a 2 s stop, the board in a hand that turns it faster than the
// rest detector allows. Standing holds the causal track there (the speed zero); without it the
// track creeps on at the speed the filter had.
TEST(EskfScenario, AWalkerStandingHoldsTheTrackStill) {
  const bench::Scenario scenario = bench::load_scenario("thesis_out_and_back");
  const auto dir = testing::fresh_dir("eskf_standing");
  std::ofstream(dir / "no_standing.yaml") << "walker_standing_rate_dps: 0\n";
  double standing_sum = 0, moving_sum = 0;
  for (std::uint64_t seed = 131; seed <= 134; ++seed) {
    const SimulatedSeed sim = simulate_seed(scenario, seed, dir);
    bench::estimate_dir("eskf", sim.dirs.recording, sim.dir / "standing");
    bench::estimate_dir("eskf", sim.dirs.recording, sim.dir / "moving", dir / "no_standing.yaml");
    const Truth truth = read_truth_csv(sim.dirs.answer / "truth.csv");
    const double standing = travel_over_the_stops(truth, read_track(sim.dir / "standing" / "estimate_causal.csv")).front();
    const double moving = travel_over_the_stops(truth, read_track(sim.dir / "moving" / "estimate_causal.csv")).front();
    EXPECT_LT(standing, 0.01) << seed;
    standing_sum += standing;
    moving_sum += moving;
  }
  EXPECT_LT(standing_sum, 0.5 * moving_sum);
}

// A hand-held board at rest turns with the hand, at up to the rest detector's 1 deg/s. A zero
// rate believed to 0.05 deg/s took that turning for gyro bias (over the static start of the
// seed's walk the hand turns it at 0.5-1 deg/s), and the heading drifted by as much until the
// compass pulled it back. Believed to the hand's 1 deg/s it leaves the turning out.
TEST(EskfScenario, AHandsTurningAtRestIsNotTakenForGyroBias) {
  const bench::Scenario scenario = bench::load_scenario("thesis_out_and_back");
  const auto dir = testing::fresh_dir("eskf_hand_at_rest");
  std::ofstream(dir / "tight.yaml") << "walker_zero_rate_sigma_dps: 0.05\n";
  const auto [hand_sum, tight_sum] = summed_smoothed_metric_with_and_without(scenario, 131, 134, dir, dir / "tight.yaml", "heading_rmse_deg");
  EXPECT_LT(hand_sum, 0.5 * tight_sum);
}

// On the stairs the tilt drifts on the flights (2-4 deg, the filter's own error), and a stop on a
// landing is where it can be put right. The force test that keeps a car pulling away from
// looking still refused these stops (the force is not gravity where a drifted tilt expects
// it), and the causal track slid on at 0.2-2 m/s; a walker's stops are taken.
TEST(EskfScenario, AWalkerStopsOnTheLandingsWhereTheTiltHasDrifted) {
  const bench::Scenario scenario = bench::load_scenario("stairs_3_floors");
  const auto dir = testing::fresh_dir("eskf_landings");
  for (std::uint64_t seed = 131; seed <= 132; ++seed) {
    const SimulatedSeed sim = simulate_seed(scenario, seed, dir);
    bench::estimate_dir("eskf", sim.dirs.recording, sim.dir / "est");
    const std::vector<double> travels =
        travel_over_the_stops(read_truth_csv(sim.dirs.answer / "truth.csv"), read_track(sim.dir / "est" / "estimate_causal.csv"));
    EXPECT_GE(travels.size(), 4u) << seed;
    EXPECT_LT(median(travels), 0.15) << seed;
  }
}

// A walk on level ground has no flight, and the climb model leaves its estimate as it was.
TEST(EskfScenario, ClimbModelLeavesALevelWalkAlone) {
  const auto dir = testing::fresh_dir("eskf_climb_level");
  std::ofstream(dir / "flat.yaml") << "stair_rise_m: 0\n";
  bench::simulate_to_dir(bench::load_scenario("walk_straight_100m"), 132, dir / "rec");
  const bench::SimulationDirs dirs = bench::simulation_dirs(dir / "rec");
  bench::estimate_dir("eskf", dirs.recording, dir / "climbed");
  bench::estimate_dir("eskf", dirs.recording, dir / "flat", dir / "flat.yaml");
  const Track climbed = read_track(dir / "climbed" / "estimate.csv"), flat = read_track(dir / "flat" / "estimate.csv");
  ASSERT_EQ(climbed.samples.size(), flat.samples.size());
  for (std::size_t i = 0; i < climbed.samples.size(); ++i) ASSERT_EQ(climbed.samples[i].p_n, flat.samples[i].p_n) << i;
}

}  // namespace
}  // namespace navbench::estimator

// End-to-end through the navbench command: simulate, estimate, score, run, interpolate.
#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bench/pipeline.h"
#include "common/atomic_file.h"
#include "tests/bench/test_util.h"

namespace navbench {
namespace {

using testing::fresh_dir;
using testing::read_file;
using testing::run_navbench;

TEST(Pipeline, SimulateIsByteIdenticalForTheSameSeed) {
  const auto a = fresh_dir("sim_a"), b = fresh_dir("sim_b"), c = fresh_dir("sim_c");
  ASSERT_EQ(run_navbench("simulate --scenario thesis_out_and_back --seed 7 --out " + a.string()).exit_code, 0);
  ASSERT_EQ(run_navbench("simulate --scenario thesis_out_and_back --seed 7 --out " + b.string()).exit_code, 0);
  ASSERT_EQ(run_navbench("simulate --scenario thesis_out_and_back --seed 8 --out " + c.string()).exit_code, 0);
  for (const char* file : {"recording/board.log", "recording/imu.csv", "recording/gnss.nmea", "answer/truth.csv", "answer/truth.tum",
                           "recording/reference_points.csv", "answer/meta.json", "recording/recording.json"}) {
    EXPECT_FALSE(read_file(a / file).empty()) << file;
    EXPECT_EQ(read_file(a / file), read_file(b / file)) << file;
  }
  EXPECT_NE(read_file(a / "recording/board.log"), read_file(c / "recording/board.log"));
  const auto meta = nlohmann::json::parse(read_file(a / "answer/meta.json"));
  EXPECT_EQ(meta["scenario"], "thesis_out_and_back");
  EXPECT_EQ(meta["seed"], 7);
  EXPECT_EQ(meta["board"], "thesis2006");
  EXPECT_TRUE(meta["answer_key"].contains("accel"));
}

// The same for the modern board, whose every error term draws from its own stream, and for
// a scenario with moving and board-carried magnetic sources and damaged lines.
TEST(Pipeline, ModernBoardAndEveryDisturbanceAreByteIdenticalForTheSameSeed) {
  const auto dir = fresh_dir("sim_modern");
  std::string text = read_file(std::filesystem::path(NAVBENCH_SOURCE_DIR) / "scenarios/walk_magnetic_sources.yaml");
  text.replace(text.find("board: thesis2006"), 17, "board: modern-mems");
  text += "recorder: {damaged_line_rate: 0.01}\n";
  std::ofstream(dir / "modern.yaml") << text;
  for (const char* out : {"a", "b"})
    ASSERT_EQ(run_navbench("simulate --scenario " + (dir / "modern.yaml").string() + " --seed 4 --out " + (dir / out).string()).exit_code, 0);
  for (const char* file : {"recording/board.log", "recording/imu.csv", "answer/disturbance.csv", "answer/meta.json"})
    EXPECT_EQ(read_file(dir / "a" / file), read_file(dir / "b" / file)) << file;
  const auto meta = nlohmann::json::parse(read_file(dir / "a" / "answer/meta.json"));
  EXPECT_FALSE(meta["answer_key"]["damaged_lines"].empty());
  EXPECT_NE(meta["answer_key"]["clock_ppm"].get<double>(), 0.0);
}

// `navbench estimate` (with `extra` arguments) on the recording in rec, then `navbench score`;
// the estimate's output and the scores come back in estimate_output and metrics.
void estimate_and_score(const std::filesystem::path& rec, const std::filesystem::path& est, const std::string& estimator,
                        const std::string& extra, std::string& estimate_output, nlohmann::json& metrics) {
  const auto e = run_navbench("estimate --in " + rec.string() + " --estimator " + estimator + extra + " --out " + est.string());
  ASSERT_EQ(e.exit_code, 0) << e.output;
  estimate_output = e.output;
  const auto s = run_navbench("score --in " + rec.string() + " --estimate " + est.string() + " --json " + (est / "m.json").string());
  ASSERT_EQ(s.exit_code, 0) << s.output;
  metrics = nlohmann::json::parse(read_file(est / "m.json"));
}

TEST(Pipeline, EstimateAndScoreTheSeedsWalk) {
  const auto rec = fresh_dir("rec"), est = fresh_dir("est");
  ASSERT_EQ(run_navbench("simulate --scenario thesis_out_and_back --out " + rec.string()).exit_code, 0);
  std::string output;
  nlohmann::json metrics;
  ASSERT_NO_FATAL_FAILURE(estimate_and_score(rec, est, "thesis-parallel-double", "", output, metrics));
  // the path passes through the seed's three points (2 cm fixes) ...
  EXPECT_LT(metrics["final_error_m"].get<double>(), 0.1);
  // ... and the truth walk reaches 10 m
  EXPECT_NEAR(metrics["truth_max_excursion_x_m"].get<double>(), 10.0, 0.1);
  EXPECT_GT(metrics["ate_rmse_m"].get<double>(), 0.0);
}

// The interpolation solver's account reaches the scores: how many steps, and whether it
// converged (a linear problem, double integration, must)
TEST(Pipeline, ScoresCarryTheSolversStepsAndConvergence) {
  const auto rec = fresh_dir("rec_solver"), est = fresh_dir("est_solver");
  ASSERT_EQ(run_navbench("simulate --scenario thesis_out_and_back --out " + rec.string()).exit_code, 0);
  std::string output;
  nlohmann::json metrics;
  ASSERT_NO_FATAL_FAILURE(estimate_and_score(rec, est, "thesis-free-double", "", output, metrics));
  EXPECT_EQ(metrics["solver_converged"].get<double>(), 1.0);
  EXPECT_GE(metrics["solver_iterations"].get<double>(), 1.0);
  EXPECT_LE(metrics["solver_iterations"].get<double>(), 60.0);
}

// A solve cut off by its step limit says so, and the scores record it
TEST(Pipeline, ASolverStoppedAtItsStepLimitIsReported) {
  const auto rec = fresh_dir("rec_limit"), est = fresh_dir("est_limit");
  ASSERT_EQ(run_navbench("simulate --scenario thesis_out_and_back --out " + rec.string()).exit_code, 0);
  write_file_atomic(est / "one_step.yaml", "solver:\n  max_iterations: 1\n");
  std::string output;
  nlohmann::json metrics;
  ASSERT_NO_FATAL_FAILURE(
      estimate_and_score(rec, est, "thesis-free-double", " --options " + (est / "one_step.yaml").string(), output, metrics));
  EXPECT_NE(output.find("stopped at its step limit (solver.max_iterations) before converging"), std::string::npos) << output;
  EXPECT_EQ(metrics["solver_converged"].get<double>(), 0.0);
}

// estimate_dir tells its progress: reading the log by bytes (monotone, about every 65,536
// lines, ending at 1), then estimating, then writing (ending at 1), in that order.
TEST(Pipeline, EstimateReportsItsProgressStageByStage) {
  const auto rec = fresh_dir("rec_progress"), est = fresh_dir("est_progress");
  ASSERT_EQ(run_navbench("simulate --scenario thesis_out_and_back --out " + rec.string()).exit_code, 0);
  // 25 copies of the 2829-line log: 70,000 lines, so that reading reports on the way
  const std::string log = read_file(rec / "recording/board.log");
  std::string longer;
  for (int i = 0; i < 25; ++i) longer += log;
  write_file_atomic(rec / "recording/board.log", longer);
  auto session = nlohmann::json::parse(read_file(rec / "recording/recording.json"));  // 25 times as long, the same rate
  session["duration_s"] = 25 * session["duration_s"].get<double>();
  write_file_atomic(rec / "recording/recording.json", session.dump());
  std::vector<std::pair<std::string, double>> reports;
  bench::estimate_dir("thesis-parallel-double", rec / "recording", est, {},
                      [&](std::string_view stage, double fraction) { reports.emplace_back(std::string(stage), fraction); });
  ASSERT_GE(reports.size(), 5u);
  std::vector<std::string> stages;
  double last = -1;
  for (const auto& [stage, fraction] : reports) {
    EXPECT_GE(fraction, 0.0);
    EXPECT_LE(fraction, 1.0);
    if (stages.empty() || stages.back() != stage) {
      stages.push_back(stage);
      last = -1;
    }
    EXPECT_GE(fraction, last) << stage;
    last = fraction;
  }
  EXPECT_EQ(stages, (std::vector<std::string>{"reading board.log", "estimating", "writing"}));
  const auto reading = std::count_if(reports.begin(), reports.end(), [](const auto& r) { return r.first == "reading board.log"; });
  EXPECT_GE(reading, 3);  // the start, one on the way, the end
  EXPECT_EQ(reports[static_cast<std::size_t>(reading) - 1].second, 1.0);
  EXPECT_EQ(reports.back(), (std::pair<std::string, double>{"writing", 1.0}));
}

TEST(Pipeline, DamagedLogLinesAreReportedAndTheRestIsUsed) {
  const auto rec = fresh_dir("damaged"), est = fresh_dir("damaged_est");
  ASSERT_EQ(run_navbench("simulate --scenario thesis_out_and_back --out " + rec.string()).exit_code, 0);
  std::string log = read_file(rec / "recording/board.log");
  // damage line 100: drop its last value
  std::size_t pos = 0;
  for (int line = 1; line < 100; ++line) pos = log.find('\n', pos) + 1;
  const std::size_t end = log.find('\r', pos);
  log.erase(log.rfind(',', end), end - log.rfind(',', end));
  std::ofstream(rec / "recording/board.log", std::ios::binary) << log;
  const auto e = run_navbench("estimate --in " + rec.string() + " --estimator thesis-parallel-double --out " + est.string());
  EXPECT_EQ(e.exit_code, 0) << e.output;
  EXPECT_NE(e.output.find("board.log:100:"), std::string::npos) << e.output;
  EXPECT_NE(e.output.find("1 damaged"), std::string::npos) << e.output;
}

TEST(Pipeline, RunWritesTheSameResultsWithOneAndTwoThreads) {
  const auto one = fresh_dir("run1"), two = fresh_dir("run2");
  const std::string common = "run --scenarios thesis_out_and_back --estimators thesis-parallel-double --seeds 3 --quiet --out ";
  const auto r1 = run_navbench(common + one.string() + " --threads 1");
  ASSERT_EQ(r1.exit_code, 0) << r1.output;
  ASSERT_EQ(run_navbench(common + two.string() + " --threads 2").exit_code, 0);
  EXPECT_EQ(read_file(one / "results.json"), read_file(two / "results.json"));
  // the terminal has the headline; scoreboard.md the full table
  EXPECT_NE(r1.output.find("thesis_out_and_back  max_error_m  thesis-parallel-double"), std::string::npos) << r1.output;
  EXPECT_NE(read_file(one / "scoreboard.md").find("| thesis-parallel-double | 3 | 0 | 0 |"), std::string::npos);
  const auto results = nlohmann::json::parse(read_file(one / "results.json"));
  ASSERT_EQ(results["runs"].size(), 3u);
  EXPECT_EQ(results["runs"][0]["track"], "smoothed");
  EXPECT_TRUE(results["runs"][2]["metrics"].contains("ate_rmse_m"));
  EXPECT_TRUE(std::filesystem::exists(one / "scoreboard.md"));
  EXPECT_TRUE(std::filesystem::exists(one / "timing.json"));
}

// --first-seed 501: every scenario's seeds are 501, 502, ...; the run's seed 501 is what
// simulating, estimating and scoring seed 501 by hand gives, and the plan records it.
TEST(Pipeline, FirstSeedRunsThoseSeedsAsTheyRunByHand) {
  const auto dir = fresh_dir("first_seed"), hand = fresh_dir("first_seed_hand");
  const auto r = run_navbench("run --scenarios thesis_out_and_back --estimators thesis-parallel-double --seeds 2 --first-seed 501 --quiet --out " +
                              dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto results = nlohmann::json::parse(read_file(dir / "results.json"));
  EXPECT_EQ(results["plan"]["first_seed"], 501);
  ASSERT_EQ(results["runs"].size(), 2u);
  EXPECT_EQ(results["runs"][0]["seed"], 501);
  EXPECT_EQ(results["runs"][1]["seed"], 502);
  EXPECT_TRUE(std::filesystem::exists(dir / "runs/thesis_out_and_back/seed502"));
  ASSERT_EQ(run_navbench("simulate --scenario thesis_out_and_back --seed 501 --out " + hand.string()).exit_code, 0);
  ASSERT_EQ(run_navbench("estimate --in " + hand.string() + " --estimator thesis-parallel-double --out " + (hand / "est").string()).exit_code, 0);
  ASSERT_EQ(run_navbench("score --in " + hand.string() + " --estimate " + (hand / "est").string() + " --json " + (hand / "s.json").string()).exit_code, 0);
  const auto by_hand = nlohmann::json::parse(read_file(hand / "s.json"));
  EXPECT_EQ(results["runs"][0]["metrics"]["max_error_m"].get<double>(), by_hand["max_error_m"].get<double>());
}

TEST(Pipeline, PlotDrawsTheTruthPath) {
  const auto rec = fresh_dir("plot");
  ASSERT_EQ(run_navbench("simulate --scenario trolley_out_and_back --out " + rec.string()).exit_code, 0);
  const auto r = run_navbench("plot --in " + rec.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string svg = read_file(rec / "truth.svg");
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_EQ(std::count(svg.begin(), svg.end(), '\n') > 10, true);
  EXPECT_NE(svg.find("<polyline class=\"series\""), std::string::npos);
  EXPECT_NE(svg.find("Truth path from above"), std::string::npos);
}

TEST(Pipeline, InterpolateIsTheSeedsCall) {
  const auto rec = fresh_dir("interp");
  ASSERT_EQ(run_navbench("simulate --scenario thesis_out_and_back --out " + rec.string()).exit_code, 0);
  const auto r = run_navbench("interpolate --log " + (rec / "recording/board.log").string() +
                              " --duration 38 --v0 0,0,0 --start 0,0,0 --end 0,0,0 --ref 10,0,0 --ref-time 16 --smooth 10"
                              " --out " + (rec / "path.csv").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("smooth size 10"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("offset (counts)"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::exists(rec / "path.csv"));
}

// Silent wrong answers that are now errors: a log cut to half its lines (read as a 37 Hz
// board before), a reference point after the end, a recording.json with an impossible
// latitude or a non-finite v0; each names the file and the field.
// A truth cut short (10 s of the seed's 38 s walk) is refused, not scored over what it covers.
TEST(Pipeline, ATruthCutShortIsRefused) {
  const auto rec = fresh_dir("rec_cut"), est = fresh_dir("est_cut");
  ASSERT_EQ(run_navbench("simulate --scenario thesis_out_and_back --out " + rec.string()).exit_code, 0);
  ASSERT_EQ(run_navbench("estimate --in " + rec.string() + " --estimator thesis-parallel-double --out " + est.string()).exit_code, 0);
  ASSERT_EQ(run_navbench("score --in " + rec.string() + " --estimate " + est.string()).exit_code, 0);
  std::istringstream in(read_file(rec / "answer" / "truth.csv"));
  std::string line, cut;
  while (std::getline(in, line))
    if (line.empty() || !std::isdigit(static_cast<unsigned char>(line[0])) || std::stod(line) <= 10.0) cut += line + "\n";
  write_file_atomic(rec / "answer" / "truth.csv", cut);
  const auto r = run_navbench("score --in " + rec.string() + " --estimate " + est.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("the truth covers 0.000-10.000 s of a 38.000 s recording"), std::string::npos) << r.output;
}

TEST(Pipeline, InconsistentRecordingsAreRefusedWithTheFileAndField) {
  const auto sim = fresh_dir("inconsistent");
  ASSERT_EQ(run_navbench("simulate --scenario thesis_out_and_back --out " + sim.string()).exit_code, 0);
  const auto rec = sim / "recording";
  const std::string log = read_file(rec / "board.log"), session = read_file(rec / "recording.json"),
                    points = read_file(rec / "reference_points.csv");
  auto estimate_error = [&] {
    const auto r = run_navbench("estimate --in " + rec.string() + " --estimator thesis-parallel-double-gnss --out " + (sim / "est").string());
    EXPECT_EQ(r.exit_code, 1) << r.output;
    return r.output;
  };
  write_file_atomic(rec / "board.log", log.substr(0, log.size() / 2));
  EXPECT_NE(estimate_error().find("make 37."), std::string::npos);
  write_file_atomic(rec / "board.log", log);

  write_file_atomic(rec / "reference_points.csv", points + "500,0,0,0,0.02\n");
  EXPECT_NE(estimate_error().find("reference_points.csv: field 't_s': a reference point at t = 500.000 s lies after the end"), std::string::npos);
  write_file_atomic(rec / "reference_points.csv", points + "nan,0,0,0,0.02\n");
  EXPECT_NE(estimate_error().find("field 't_s': not a finite number"), std::string::npos);
  write_file_atomic(rec / "reference_points.csv", points);

  auto j = nlohmann::json::parse(session);
  j["origin"]["lat_deg"] = 200;
  write_file_atomic(rec / "recording.json", j.dump());
  EXPECT_NE(estimate_error().find("recording.json: field 'origin.lat_deg': 200 is outside [-90, 90]"), std::string::npos);
  j = nlohmann::json::parse(session);
  j["v0_mps"] = {1e308, 0, 0};
  write_file_atomic(rec / "recording.json", j.dump());
  EXPECT_NE(estimate_error().find("field 'v0_mps[0]'"), std::string::npos);
  j = nlohmann::json::parse(session);
  j["duration_s"] = "38";
  write_file_atomic(rec / "recording.json", j.dump());
  EXPECT_NE(estimate_error().find("field 'duration_s': expected a number"), std::string::npos);

  // GNSS fix times: the receiver's log starting 20 s before the board's is used from the
  // board's start, the fixes before it set aside and said; one three hours off is refused
  j = nlohmann::json::parse(session);
  const double start_utc_s = j["start_utc_s"].get<double>();
  j["start_utc_s"] = start_utc_s + 20.0;
  write_file_atomic(rec / "recording.json", j.dump());
  const auto late = run_navbench("estimate --in " + rec.string() + " --estimator thesis-parallel-double-gnss --out " + (sim / "est").string());
  EXPECT_EQ(late.exit_code, 0) << late.output;
  EXPECT_NE(late.output.find("outside its 38 s: set aside"), std::string::npos) << late.output;
  j["start_utc_s"] = start_utc_s + 3 * 3600.0;
  write_file_atomic(rec / "recording.json", j.dump());
  EXPECT_NE(estimate_error().find("recording.json: field 'start_utc_s': none of the"), std::string::npos);
}

}  // namespace
}  // namespace navbench

namespace navbench {
namespace {

// A full disk, played by a file-size limit (writes past it fail with EFBIG; SIGXFSZ is
// ignored): simulate fails naming the file, and the folder keeps the earlier recording
// whole instead of a half-written one that later commands would accept.
TEST(Pipeline, AFullDiskLeavesTheEarlierRecordingWholeAndNoPartialFolder) {
  const auto dir = testing::fresh_dir("full_disk");
  ASSERT_EQ(testing::run_navbench("simulate --scenario thesis_out_and_back --seed 7 --out " + dir.string()).exit_code, 0);
  const std::string board_log = testing::read_file(dir / "recording/board.log"), truth = testing::read_file(dir / "answer/truth.csv");
  const std::string command = fmt::format("sh -c \"trap '' XFSZ; ulimit -f 256; exec {} simulate --scenario thesis_out_and_back --seed 8 --out {}\" 2>&1",
                                          NAVBENCH_CLI, dir.string());
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string said;
  for (char buffer[512]; std::fgets(buffer, sizeof buffer, pipe);) said += buffer;
  const int status = pclose(pipe);
  EXPECT_EQ(WEXITSTATUS(status), 1) << said;
  EXPECT_NE(said.find("write failed"), std::string::npos) << said;
  EXPECT_EQ(testing::read_file(dir / "recording/board.log"), board_log);
  EXPECT_EQ(testing::read_file(dir / "answer/truth.csv"), truth);
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    EXPECT_TRUE(entry.path().filename() == "recording" || entry.path().filename() == "answer") << entry.path() << " left behind";
}

}  // namespace
}  // namespace navbench

namespace navbench {
namespace {

// An empty board log, and one whose every line is damaged: the error names the file.
TEST(Pipeline, ABoardLogWithNoValidSampleIsNamed) {
  const auto dir = testing::fresh_dir("no_valid_sample");
  ASSERT_EQ(testing::run_navbench("simulate --scenario thesis_out_and_back --out " + (dir / "sim").string()).exit_code, 0);
  const auto log_file = dir / "sim/recording/board.log";
  const std::string good = testing::read_file(log_file);
  std::string damaged;
  for (char c : good) damaged += (c == '\r' || c == '\n') ? c : 'z';  // every line kept, none readable
  for (const auto& [name, content] : {std::pair{"empty", std::string()}, std::pair{"damaged", damaged}}) {
    write_file_atomic(log_file, content);
    const auto r = testing::run_navbench("estimate --in " + (dir / "sim").string() + " --estimator thesis-parallel-double --out " +
                                         (dir / name).string());
    EXPECT_EQ(r.exit_code, 1) << name << ": " << r.output;
    EXPECT_NE(r.output.find(log_file.string() + ": holds no valid sample"), std::string::npos) << name << ": " << r.output;
  }
  // the seed's calibrations likewise, instead of NaN offsets and exit 0
  const auto gyro = testing::run_navbench("calibrate gyro --log " + log_file.string());
  EXPECT_EQ(gyro.exit_code, 1) << gyro.output;
  EXPECT_NE(gyro.output.find("holds no valid sample"), std::string::npos) << gyro.output;
}

}  // namespace
}  // namespace navbench

// External estimators that crash, hang or write garbage are reported; the rest completes.
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/bench/test_util.h"

namespace navbench {
namespace {

using testing::fresh_dir;
using testing::read_file;
using testing::run_navbench;

nlohmann::json run_with(const std::string& name, const std::string& command, const std::string& extra = "",
                        std::filesystem::path* out_dir = nullptr) {
  const auto dir = fresh_dir("external_" + name);
  if (out_dir) *out_dir = dir;
  const auto r = run_navbench("run --scenarios trolley_out_and_back --quiet --out " + dir.string() +
                              " --estimators thesis-parallel-double --estimator-name " + name + " --estimator-cmd '" + command +
                              "' " + extra);
  EXPECT_EQ(r.exit_code, 0) << r.output;  // a failing estimator is a result, not a bench failure
  return nlohmann::json::parse(read_file(dir / "results.json"));
}

void expect_reported(const nlohmann::json& results, const std::string& needle) {
  ASSERT_EQ(results["runs"].size(), 2u);
  EXPECT_TRUE(results["runs"][0]["metrics"].contains("max_error_m"));  // the built-in still ran
  ASSERT_TRUE(results["runs"][1].contains("error")) << results.dump(2);
  EXPECT_NE(results["runs"][1]["error"].get<std::string>().find(needle), std::string::npos) << results["runs"][1]["error"];
}

TEST(ExternalEstimator, CrashIsReportedWithItsExitCodeAndOutput) {
  expect_reported(run_with("crash", "echo segfault-ish >&2; exit 3"), "exited with code 3; output: segfault-ish");
}

TEST(ExternalEstimator, HangIsKilledAtTheTimeLimit) {
  expect_reported(run_with("hang", "sleep 30", "--estimator-timeout 0.5"), "timed out after 0.5 s");
}

TEST(ExternalEstimator, GarbageTrackIsReportedWithFileAndLine) {
  expect_reported(run_with("garbage", "echo \"1 2 three 4 0 0 0 1\" > {out}/estimate.tum"), "estimate.tum:1: field 'y'");
}

TEST(ExternalEstimator, NoTrackIsReported) {
  expect_reported(run_with("silent", "true"), "wrote neither");
}

TEST(ExternalEstimator, ThePythonExampleIsScoredLikeABuiltIn) {
  const auto example = std::filesystem::path(NAVBENCH_SOURCE_DIR) / "docs/examples/interpolate_references.py";
  const auto results = run_with("ref-interp", "python3 " + example.string() + " {in} {out}");
  ASSERT_EQ(results["runs"].size(), 2u);
  ASSERT_TRUE(results["runs"][1].contains("metrics")) << results.dump(2);
  // through the three points: small at the points, not zero in between
  EXPECT_GT(results["runs"][1]["metrics"]["max_error_m"].get<double>(), 0.05);
  EXPECT_LT(results["runs"][1]["metrics"]["final_error_m"].get<double>(), 0.1);
}

// The contract: an external program gets the recording and nothing else. It lists every file
// it can reach from {in}, {out} and its working directory (their parent included) and writes a
// track that stays at the start; neither the truth nor the answer key is among them, and the
// recording it was handed holds exactly the user's files.
TEST(ExternalEstimator, SeesTheRecordingAndNoTruthFile) {
  const auto dir = fresh_dir("external_listing");
  const std::string command =
      "find {in} {in}/.. {out}/.. . -maxdepth 2 > {out}/seen.txt 2>/dev/null; ls {in} > {out}/given.txt; "
      "for t in $(seq 0 38); do echo \"$t 0 0 0 0 0 0 1\"; done > {out}/estimate.tum";
  const auto r = run_navbench("run --scenarios thesis_out_and_back --quiet --out " + dir.string() +
                              " --estimators thesis-parallel-double --estimator-name lister --estimator-cmd '" + command + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto run_dir = dir / "runs" / "thesis_out_and_back" / "seed1" / "lister";
  const std::string seen = read_file(run_dir / "seen.txt");
  ASSERT_FALSE(seen.empty());
  for (const char* answer : {"truth.csv", "truth.tum", "meta.json", "disturbance.csv", "answer"})
    EXPECT_EQ(seen.find(answer), std::string::npos) << answer << " reachable:\n" << seen;
  EXPECT_EQ(read_file(run_dir / "given.txt"), "board.log\ngnss.nmea\nimu.csv\nrecording.json\nreference_points.csv\n");
  // the run's own answer folder is untouched and the track was scored against it
  EXPECT_TRUE(std::filesystem::exists(dir / "runs" / "thesis_out_and_back" / "seed1" / "answer" / "truth.csv"));
  const auto results = nlohmann::json::parse(read_file(dir / "results.json"));
  EXPECT_GT(results["runs"][1]["metrics"]["max_error_m"].get<double>(), 1.0);
}

// An external program may give a smoothed and a causal track and a typed estimate.json:
// both tracks are scored (track: smoothed | causal), the scoreboard lists NAME:causal, and the
// calibration it reports is compared with the answer key.
TEST(ExternalEstimator, BothTracksAndTheTypedCalibrationAreScored) {
  const std::string json =
      R"({\"track\": \"smoothed\", \"calibration\": {\"accel\": {\"bias_counts\": [2040, 2040, 1980], )"
      R"(\"scale_si_per_count\": [0.07, 0.07, 0.07], \"bias_datum\": \"zero_input\"}}, \"diagnostics\": {\"iterations\": 3}})";
  const std::string command = "for t in $(seq 0 38); do echo \"$t 0 0 0 0 0 0 1\"; done > {out}/estimate.tum; "
                              "for t in $(seq 0 38); do echo \"$t 0 20 0 0 0 0 1\"; done > {out}/estimate_causal.tum; "
                              "echo \"" + json + "\" > {out}/estimate.json";
  std::filesystem::path dir;
  const auto results = run_with("two-tracks", command, "", &dir);
  ASSERT_EQ(results["runs"].size(), 3u) << results.dump(2);
  const auto& smoothed = results["runs"][1];
  const auto& causal = results["runs"][2];
  EXPECT_EQ(smoothed["track"], "smoothed");
  EXPECT_EQ(causal["track"], "causal");
  EXPECT_EQ(smoothed["estimator"], "two-tracks");
  EXPECT_EQ(causal["estimator"], "two-tracks");
  // the causal track stands 20 m north of the smoothed one
  EXPECT_GT(causal["metrics"]["ate_rmse_m"].get<double>(), smoothed["metrics"]["ate_rmse_m"].get<double>() + 1.0);
  EXPECT_TRUE(smoothed["metrics"].contains("cal_accel_x_scale_err_pct"));
  EXPECT_EQ(smoothed["metrics"]["solver_iterations"], 3.0);
  EXPECT_FALSE(causal["metrics"].contains("cal_accel_x_scale_err_pct"));
  const std::string scoreboard = read_file(dir / "scoreboard.md");
  const std::string section = scoreboard.substr(scoreboard.find("## trolley_out_and_back"));
  EXPECT_NE(section.find("| two-tracks:causal |"), std::string::npos) << scoreboard;
  EXPECT_NE(section.find("| two-tracks |"), std::string::npos);
}

TEST(ExternalEstimator, MalformedEstimateJsonIsReportedWithTheField) {
  const std::string command = "for t in $(seq 0 38); do echo \"$t 0 0 0 0 0 0 1\"; done > {out}/estimate.tum; "
                              "echo \"{\\\"track\\\": \\\"later\\\"}\" > {out}/estimate.json";
  expect_reported(run_with("bad-json", command), "malformed estimate.json");
}

// A track of one row (or of times the truth does not have) is a failed run, not a score:
// at one point it would score as well as that point happens to lie.
TEST(ExternalEstimator, ATrackThatCoversTooLittleIsAFailedRun) {
  expect_reported(run_with("one-row", "echo \"0 0 0 0 0 0 0 1\" > {out}/estimate.tum"), "the track covers 3 % of the recording");
  expect_reported(run_with("late", "echo \"500 0 0 0 0 0 0 1\" > {out}/estimate.tum"), "the track covers 0 % of the recording");
}

}  // namespace
}  // namespace navbench

// The CI gate: a degraded estimator fails --check with the regression listed; the project's
// own baseline holds.
#include <fstream>

#include <algorithm>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/bench/test_util.h"

namespace navbench {
namespace {

using testing::fresh_dir;
using testing::run_navbench;

// An "external" estimator that runs the built-in one and then moves every position east by
// `shift_m`: shift 0 is as good as the built-in, shift 3 is a clear regression.
std::string shifted_estimator(const std::filesystem::path& dir, double shift_m) {
  const auto script = dir / ("shift" + std::to_string(static_cast<int>(shift_m)) + ".sh");
  std::ofstream(script) << "#!/bin/sh\nset -e\n" << NAVBENCH_CLI
                        << " estimate --in \"$1\" --estimator thesis-parallel-double --out \"$2\" >/dev/null\n"
                        << "awk -F, -v s=" << shift_m
                        << " 'NR == 1 {print; next} {printf \"%s,%.9f,%s,%s\\n\", $1, $2 + s, $3, $4}' \"$2/estimate.csv\" > \"$2/x\"\n"
                        << "mv \"$2/x\" \"$2/estimate.csv\"\n";
  return "sh " + script.string() + " {in} {out}";
}

TEST(Gate, DegradedEstimatorFailsTheCheckWithTheRegressionListed) {
  const auto dir = fresh_dir("gate");
  const std::string common = "run --scenarios trolley_out_and_back --seeds 2 --quiet --estimators thesis-parallel-double "
                             "--estimator-name mine --baseline " + (dir / "baseline.json").string();
  // GIVEN a baseline made with a good estimator
  const auto good = run_navbench(common + " --out " + (dir / "a").string() + " --estimator-cmd '" + shifted_estimator(dir, 0) +
                                 "' --update-baseline");
  ASSERT_EQ(good.exit_code, 0) << good.output;
  // WHEN the estimator gets worse
  const auto bad = run_navbench(common + " --out " + (dir / "b").string() + " --estimator-cmd '" + shifted_estimator(dir, 3) + "' --check");
  // THEN the check fails and names scenario, estimator and metric; the built-in one is fine
  EXPECT_EQ(bad.exit_code, 1) << bad.output;
  EXPECT_NE(bad.output.find("| trolley_out_and_back | mine | max_error_m |"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("baseline"), std::string::npos);
  EXPECT_EQ(bad.output.find("| trolley_out_and_back | thesis-parallel-double | max_error_m |"), std::string::npos) << bad.output;
  // AND the unchanged estimator passes
  const auto same = run_navbench(common + " --out " + (dir / "c").string() + " --estimator-cmd '" + shifted_estimator(dir, 0) + "' --check");
  EXPECT_EQ(same.exit_code, 0) << same.output;
  EXPECT_NE(same.output.find("no regressions"), std::string::npos);
}

// A method that fails by design on a scenario (the seed's single integration on its own walk)
// is recorded as a count in the baseline; one more failure is a regression.
TEST(Gate, FailuresAreCountedAndOneMoreIsARegression) {
  const auto dir = fresh_dir("gate_failures");
  const std::string common = "run --scenarios trolley_out_and_back --seeds 2 --quiet --estimators thesis-parallel-double "
                             "--estimator-name flaky --baseline " + (dir / "baseline.json").string();
  // an external program that fails on one of the two runs (the second to start: it cannot
  // tell which seed it has, the recording folder it gets names none), then on both
  auto flaky = [&](const std::string& name, bool always) {
    const auto script = dir / (name + ".sh");
    const std::string fail_when = always ? "true" : "! mkdir " + (dir / (name + ".first")).string() + " 2>/dev/null";
    std::ofstream(script) << "#!/bin/sh\n" << NAVBENCH_CLI << " estimate --in \"$1\" --estimator thesis-parallel-double --out \"$2\" >/dev/null\n"
                          << "if " << fail_when << "; then echo 'cannot solve' >&2; exit 3; fi\n";
    return "sh " + script.string() + " {in} {out}";
  };
  const auto base = run_navbench(common + " --out " + (dir / "a").string() + " --estimator-cmd '" + flaky("one", false) +
                                 "' --update-baseline --check");
  ASSERT_EQ(base.exit_code, 0) << base.output;
  EXPECT_NE(testing::read_file(dir / "baseline.json").find("\"failed_runs\": 1"), std::string::npos);
  const auto worse = run_navbench(common + " --out " + (dir / "b").string() + " --estimator-cmd '" + flaky("all", true) + "' --check");
  EXPECT_EQ(worse.exit_code, 1) << worse.output;
  EXPECT_NE(worse.output.find("| trolley_out_and_back | flaky | failed_runs |"), std::string::npos) << worse.output;
}

TEST(Gate, ScenarioExpectLimitIsEnforced) {
  const auto dir = fresh_dir("expect");
  const auto scenario = dir / "strict_trolley.yaml";
  std::string text = testing::read_file(std::filesystem::path(NAVBENCH_SOURCE_DIR) / "scenarios/trolley_out_and_back.yaml");
  text = text.substr(0, text.find("\nexpect:"));  // replace the shipped limits by an impossible one
  std::ofstream(scenario) << text << "\nexpect:\n  thesis-parallel-double: {max_error_m: 0.001}\n";
  const auto r = run_navbench("run --scenarios " + scenario.string() + " --quiet --out " + (dir / "o").string() +
                              " --baseline " + (dir / "none.json").string() + " --update-baseline --check");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("| max_error_m | 0.0010 |"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("| expect |"), std::string::npos) << r.output;
}

// The project's own gate: the standard suite, as the README's first command runs it,
// stays within bench/baseline.json and the scenarios' expect: limits.
TEST(Gate, StandardSuiteHoldsTheProjectBaseline) {
  const auto dir = fresh_dir("standard_gate");
  const auto r = run_navbench("run --suite standard --seeds 10 --quiet --check --out " + dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("no regressions"), std::string::npos) << r.output;
  // the terminal gets the headline (one row per scenario) and the verdict: about one screen
  EXPECT_LE(std::count(r.output.begin(), r.output.end(), '\n'), 30) << r.output;
}

// --check gates against medians over the baseline's number of seeds: without --seeds it
// takes that count, with another one it says so before running anything (unless told
// --seeds-mismatch-ok), and a missing baseline is reported before the run too.
TEST(Gate, CheckUsesTheBaselinesSeedCountAndRefusesAnother) {
  const auto dir = fresh_dir("gate_seeds");
  const std::string common = "run --scenarios trolley_out_and_back --estimators thesis-parallel-double --quiet --check";
  const auto other = run_navbench(common + " --seeds 3 --out " + (dir / "a").string());
  EXPECT_EQ(other.exit_code, 1);
  EXPECT_NE(other.output.find("the baseline's medians are over 10 seeds and --seeds is 3"), std::string::npos) << other.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "a" / "results.json"));  // refused before any work
  const auto ok = run_navbench(common + " --seeds 3 --seeds-mismatch-ok --out " + (dir / "b").string());
  EXPECT_NE(ok.output.find("warning: the baseline was made with 10 seeds, this run has 3"), std::string::npos) << ok.output;
  const auto implied = run_navbench(common + " --out " + (dir / "c").string());
  EXPECT_EQ(implied.exit_code, 0) << implied.output;
  EXPECT_EQ(nlohmann::json::parse(testing::read_file(dir / "c" / "results.json"))["plan"]["seeds"], 10);
  const auto missing = run_navbench(common + " --baseline " + (dir / "none.json").string() + " --out " + (dir / "d").string());
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_FALSE(std::filesystem::exists(dir / "d" / "results.json")) << missing.output;
}

}  // namespace
}  // namespace navbench

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "tests/bench/test_util.h"

namespace navbench {
namespace {

using testing::run_navbench;

TEST(Cli, UnknownOptionIsAUsageErrorWithExitCode2) {
  const auto r = run_navbench("simulate --scenario thesis_out_and_back --out /tmp/x --frobnicate");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("frobnicate"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Usage:"), std::string::npos) << r.output;
}

TEST(Cli, MissingValueIsAUsageError) {
  const auto r = run_navbench("run --seeds");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("Usage:"), std::string::npos) << r.output;
}

TEST(Cli, EverySubcommandHasHelp) {
  for (const char* sub : {"simulate", "estimate", "score", "run", "merge", "list", "interpolate", "convert-wmm", "plot",
                          "calibrate gyro", "calibrate mag", "calibrate temperature", "study gyro-angle"}) {
    const auto r = run_navbench(std::string(sub) + " --help");
    EXPECT_EQ(r.exit_code, 0) << sub << r.output;
    EXPECT_NE(r.output.find("Usage:"), std::string::npos) << sub;
  }
  EXPECT_EQ(run_navbench("").exit_code, 2);
}

TEST(Cli, ListsScenariosEstimatorsAndBoards) {
  EXPECT_NE(run_navbench("list scenarios").output.find("thesis_out_and_back"), std::string::npos);
  EXPECT_NE(run_navbench("list estimators").output.find("thesis-parallel-double"), std::string::npos);
  EXPECT_NE(run_navbench("list estimators").output.find("attitude-9d"), std::string::npos);
  EXPECT_NE(run_navbench("list boards").output.find("thesis2006"), std::string::npos);
  EXPECT_EQ(run_navbench("list planets").exit_code, 2);
}

// Numbers parsed whole, names that are safe and unique: each refused with a message that
// names the option or the field, before any work is done.
// CLI11's own number checks let "nan" through; navbench's refuse it, and "inf" and "3x".
TEST(Cli, NumbersMustBeFinite) {
  const auto dir = testing::fresh_dir("cli_numbers");
  for (const std::string bad : {"nan", "inf", "-1", "3x", "0"}) {
    const auto r = run_navbench("run --scenarios trolley_out_and_back --estimator-cmd true --estimator-timeout " + bad + " --out " + dir.string());
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.output;
    EXPECT_NE(r.output.find("--estimator-timeout"), std::string::npos) << r.output;
  }
}

TEST(Cli, BadSeedsNamesAndListsAreRefused) {
  const auto dir = testing::fresh_dir("cli_refused");
  const std::string out = " --out " + dir.string();
  const auto negative = run_navbench("simulate --scenario thesis_out_and_back --seed -1" + out);
  EXPECT_EQ(negative.exit_code, 2);
  EXPECT_NE(negative.output.find("--seed: a seed is a whole number"), std::string::npos) << negative.output;
  EXPECT_EQ(run_navbench("simulate --scenario thesis_out_and_back --seed 3x" + out).exit_code, 2);
  const auto empty = run_navbench("run --scenarios , --quiet" + out);
  EXPECT_EQ(empty.exit_code, 1);
  EXPECT_NE(empty.output.find("--scenarios names no scenario"), std::string::npos) << empty.output;
  const auto twice = run_navbench("run --scenarios thesis_out_and_back,thesis_out_and_back --estimators thesis-parallel-double --quiet" + out);
  EXPECT_EQ(twice.exit_code, 1);
  EXPECT_NE(twice.output.find("is in the plan twice"), std::string::npos) << twice.output;
  const auto escape = run_navbench("run --scenarios thesis_out_and_back --estimator-cmd true --estimator-name ../../x --quiet" + out);
  EXPECT_EQ(escape.exit_code, 1);
  EXPECT_NE(escape.output.find("cannot name the run's folder"), std::string::npos) << escape.output;
  const auto impostor =
      run_navbench("run --scenarios thesis_out_and_back --estimator-cmd true --estimator-name thesis-parallel-double --quiet" + out);
  EXPECT_EQ(impostor.exit_code, 1);
  EXPECT_NE(impostor.output.find("is a built-in estimator's name"), std::string::npos) << impostor.output;
  // other seeds than the baseline's are gated only when asked, and never written into it
  const auto gated = run_navbench("run --scenarios thesis_out_and_back --first-seed 101 --check --quiet" + out);
  EXPECT_EQ(gated.exit_code, 1);
  EXPECT_NE(gated.output.find("--first-seed 101 with --check"), std::string::npos) << gated.output;
  const auto rebased = run_navbench("run --scenarios thesis_out_and_back --first-seed 101 --update-baseline --baseline " +
                                    (dir / "b.json").string() + " --quiet" + out);
  EXPECT_EQ(rebased.exit_code, 1);
  EXPECT_NE(rebased.output.find("--first-seed with --update-baseline"), std::string::npos) << rebased.output;
  EXPECT_EQ(run_navbench("run --scenarios thesis_out_and_back --first-seed 0 --quiet" + out).exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "results.json"));  // nothing ran
}

TEST(Cli, BadInputIsAClearErrorNotACrash) {
  const auto r = run_navbench("simulate --scenario no_such_scenario --out /tmp/navbench_none");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("unknown scenario 'no_such_scenario'"), std::string::npos) << r.output;
  const auto vec = run_navbench("interpolate --log /etc/hostname --duration 38 --v0 0,0 --start 0,0,0 --end 0,0,0 "
                                "--ref 10,0,0 --ref-time 16 --smooth 1");
  EXPECT_EQ(vec.exit_code, 2) << vec.output;
  EXPECT_NE(vec.output.find("--v0"), std::string::npos) << vec.output;
}

// The main job's study: after the run, the disturbance study on the given suite with the
// run's seeds, its tables and plot in the run's report and in the study's own folder; a suite
// that does not exist is refused before any work.
TEST(Cli, ARunWithTheDisturbanceStudyPutsItsTablesInTheReport) {
  const auto dir = testing::fresh_dir("cli_run_study");
  {
    std::ofstream(dir / "walks.yaml") << "description: the magnet walk and its control\n"
                                         "scenarios: [disturbance/magnet_attached, disturbance/street_control]\n";
  }
  const auto r = run_navbench("run --scenarios thesis_out_and_back --estimators eskf --seeds 1 --quiet --disturbance-study " +
                              (dir / "walks.yaml").string() + " --out " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("disturbance study: Winner: "), std::string::npos) << r.output;
  for (const char* file : {"study.json", "study.svg", "study.md", "report.html"})
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / "disturbance-study" / file)) << file;
  std::ifstream in(dir / "out" / "report.html");
  const std::string report{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  EXPECT_NE(report.find("<h2>Magnetic-disturbance study</h2>"), std::string::npos);
  EXPECT_NE(report.find("oracle"), std::string::npos);
  EXPECT_NE(report.find("precision"), std::string::npos);
  const auto bad = run_navbench("run --scenarios thesis_out_and_back --estimators eskf --quiet --disturbance-study no_such_suite --out " +
                                (dir / "bad").string());
  EXPECT_EQ(bad.exit_code, 1) << bad.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "bad" / "results.json"));
}

}  // namespace
}  // namespace navbench

// navbench compare: identical runs change nothing; a metric moved far beyond the seeds'
// spread is listed (worse or better by the metric's direction); a move within the spread is
// not; the same seeds in both runs are compared seed by seed, so that a small change every
// seed shares shows through a wide spread between seeds, and one seed's change alone does
// not; failures that changed and rows only one run has are named.
#include <gtest/gtest.h>

#include "bench/compare.h"
#include "tests/bench/test_util.h"

namespace navbench::bench {
namespace {

SuiteResult run_with(const std::string& estimator, const std::vector<double>& max_error, const std::vector<double>& f1, int failures = 0) {
  SuiteResult r;
  r.plan.seeds = static_cast<int>(max_error.size());
  for (std::size_t s = 0; s < max_error.size(); ++s) {
    RunResult run;
    run.scenario = "walk";
    run.estimator = estimator;
    run.seed = s + 1;
    if (static_cast<int>(s) < failures) {
      run.error = "cannot solve";
    } else {
      run.metrics = {{"max_error_m", max_error[s]}, {"detection_f1", f1[s]}};
    }
    r.runs.push_back(run);
  }
  return r;
}

TEST(Compare, IdenticalRunsChangeNothing) {
  const auto a = run_with("e", {1.0, 1.2, 0.8, 1.1, 0.9}, {0.8, 0.7, 0.9, 0.8, 0.85});
  const Comparison c = compare_results(a, a);
  EXPECT_TRUE(c.changes.empty());
  EXPECT_EQ(c.compared, 2u);
}

TEST(Compare, AChangeBeyondTheSpreadIsListedWithItsDirection) {
  const auto before = run_with("e", {1.0, 1.2, 0.8, 1.1, 0.9}, {0.8, 0.7, 0.9, 0.8, 0.85});
  const auto after = run_with("e", {2.0, 2.2, 1.8, 2.1, 1.9}, {0.95, 0.9, 0.97, 0.96, 0.94});
  const Comparison c = compare_results(before, after);
  ASSERT_EQ(c.changes.size(), 2u);
  for (const auto& m : c.changes) EXPECT_EQ(m.better, m.metric == "detection_f1") << m.metric;  // larger error worse, larger F1 better
  EXPECT_NE(comparison_text(c, true).find("| walk | e | max_error_m |"), std::string::npos);
}

TEST(Compare, AChangeWithinTheSeedsSpreadIsNot) {
  const auto before = run_with("e", {1.0, 2.0, 0.5, 1.5, 0.8}, {0.8, 0.7, 0.9, 0.8, 0.85});
  const auto after = run_with("e", {1.1, 2.0, 0.5, 1.6, 0.8}, {0.8, 0.7, 0.9, 0.8, 0.85});
  EXPECT_TRUE(compare_results(before, after).changes.empty());
}

// Seeds spread by a factor of ten (1-10 m); every one of them 6 % worse after. The medians'
// standard error over ten seeds is about 1 m, the medians move by 0.3 m: only the seeds'
// own differences see it.
TEST(Compare, ASmallChangeEverySeedSharesIsFoundSeedBySeed) {
  std::vector<double> before_m, after_m, f1(10, 0.8);
  for (int s = 1; s <= 10; ++s) before_m.push_back(s), after_m.push_back(1.06 * s);
  const Comparison c = compare_results(run_with("e", before_m, f1), run_with("e", after_m, f1));
  ASSERT_EQ(c.changes.size(), 1u);
  EXPECT_EQ(c.changes.front().metric, "max_error_m");
  EXPECT_FALSE(c.changes.front().better);
  EXPECT_EQ(c.changes.front().paired_seeds, 10u);
  EXPECT_EQ(c.paired, 2u);
  // the same numbers under other seeds are two samples, not pairs: within chance
  SuiteResult other = run_with("e", after_m, f1);
  for (auto& run : other.runs) run.seed += 100;
  other.plan.first_seed = 101;
  const Comparison unpaired = compare_results(run_with("e", before_m, f1), other);
  EXPECT_TRUE(unpaired.changes.empty());
  EXPECT_EQ(unpaired.paired, 0u);
  ASSERT_EQ(unpaired.warnings.size(), 1u);  // the seeds started elsewhere
  EXPECT_NE(unpaired.warnings.front().find("--first-seed"), std::string::npos);
}

// One seed of ten far worse, the rest unchanged: the median difference is zero.
TEST(Compare, OneSeedsChangeAloneIsNotAChange) {
  const std::vector<double> before = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10}, f1(10, 0.8);
  std::vector<double> after = before;
  after[3] = 40.0;
  EXPECT_TRUE(compare_results(run_with("e", before, f1), run_with("e", after, f1)).changes.empty());
}

TEST(Compare, FailuresAndMissingRowsAreNamed) {
  const auto before = run_with("e", {1.0, 1.2, 0.8, 1.1, 0.9}, {0.8, 0.7, 0.9, 0.8, 0.85});
  const auto after = run_with("e", {1.0, 1.2, 0.8, 1.1, 0.9}, {0.8, 0.7, 0.9, 0.8, 0.85}, 1);
  const Comparison c = compare_results(before, after);
  ASSERT_FALSE(c.changes.empty());
  EXPECT_EQ(c.changes.front().metric, "failed_runs");
  EXPECT_FALSE(c.changes.front().better);
  const Comparison other = compare_results(before, run_with("f", {1.0}, {0.8}));
  EXPECT_EQ(other.only_before, std::vector<std::string>{"walk / e"});
  EXPECT_EQ(other.only_after, std::vector<std::string>{"walk / f"});
  EXPECT_FALSE(other.warnings.empty());  // 5 seeds against 1
}

TEST(Compare, TheCommandReadsTwoRunFoldersAndCanFailOnWorse) {
  const auto dir = testing::fresh_dir("compare_cli");
  ASSERT_EQ(testing::run_navbench("run --scenarios trolley_out_and_back --estimators thesis-parallel-double --seeds 2 --quiet --out " +
                                  (dir / "a").string()).exit_code, 0);
  const auto same = testing::run_navbench("compare " + (dir / "a").string() + " " + (dir / "a" / "results.json").string() + " --fail-on-worse");
  EXPECT_EQ(same.exit_code, 0) << same.output;
  EXPECT_NE(same.output.find("0 changed"), std::string::npos) << same.output;
  EXPECT_NE(testing::run_navbench("compare " + (dir / "a").string() + " " + (dir / "missing").string()).exit_code, 0);
}

}  // namespace
}  // namespace navbench::bench

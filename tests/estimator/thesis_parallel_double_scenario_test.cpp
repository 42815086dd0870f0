// thesis-parallel-double on whole simulated scenarios, over seeds the bench's own runs
// (seeds 1-10 in the notes) did not use.
#include <algorithm>

#include <gtest/gtest.h>

#include "bench/pipeline.h"
#include "tests/bench/test_util.h"

namespace navbench::estimator {
namespace {

double max_error(const std::string& scenario_name, std::uint64_t seed, const std::string& estimator = "thesis-parallel-double") {
  const auto dir = testing::fresh_dir(scenario_name + "_" + std::to_string(seed) + "_" + estimator);
  const auto scenario = bench::load_scenario(scenario_name);
  bench::simulate_to_dir(scenario, seed, dir / "rec");
  bench::estimate_dir(estimator, dir / "rec" / "recording", dir / "est");
  for (const auto& [name, value] : bench::score_dirs(dir / "rec" / "answer", dir / "est"))
    if (name == "max_error_m") return value;
  return -1;
}

// Issue 5's target: on a truly parallel board (trolley, smooth floor) the seed's method
// stays within 0.3 m of the truth everywhere. Issue 15 completed the board (axis
// misalignment couples 0.7 deg of gravity into the horizontal axes, in-run bias drift) and
// put the walk indoors (the heading from the start's magnetometer is off by the room's own
// field): seeds 101-105 now give 0.47 m median, 0.77 m worst (GCC; Clang's sanitized build
// 0.61 and 1.01 m), so the limits are 0.8 and 1.5 m.
TEST(ThesisParallelDoubleScenario, TrolleyMaxErrorWithin80cmOnTheCompleteBoard) {
  std::vector<double> errors;
  for (std::uint64_t seed = 101; seed <= 105; ++seed) errors.push_back(max_error("trolley_out_and_back", seed));
  std::sort(errors.begin(), errors.end());
  EXPECT_LT(errors[2], 0.8) << "median";
  EXPECT_LT(errors.back(), 1.5) << "worst";
  EXPECT_GT(errors.front(), 0.0);
}

// The hand-held walk is harder: tilt of a degree leaks gravity into x and y, so the same
// method is worse than on the trolley, seed by seed on the same path.
TEST(ThesisParallelDoubleScenario, HandHeldIsWorseThanTrolley) {
  int worse = 0;
  for (std::uint64_t seed = 101; seed <= 105; ++seed)
    worse += max_error("thesis_out_and_back", seed) > max_error("trolley_out_and_back", seed);
  EXPECT_GE(worse, 4);
}

// Issue 5: with 1 Hz GNSS fixes besides the start and end points the method's error falls.
TEST(ThesisParallelDoubleScenario, GnssFixesReduceTheErrorOnTheStraightWalk) {
  std::vector<double> plain, gnss;
  for (std::uint64_t seed = 101; seed <= 105; ++seed) {
    plain.push_back(max_error("walk_straight_100m", seed));
    gnss.push_back(max_error("walk_straight_100m", seed, "thesis-parallel-double-gnss"));
  }
  std::sort(plain.begin(), plain.end());
  std::sort(gnss.begin(), gnss.end());
  EXPECT_LT(gnss[2], plain[2]) << "median max error";
  EXPECT_LT(gnss[2], 6.0);  // GNSS itself is about 2 m (1 sigma) per axis
}

}  // namespace
}  // namespace navbench::estimator

// The seed's other three methods on whole simulated scenarios, over seeds the bench's own
// runs (seeds 1-10 in the notes) did not use.
#include <limits>
#include <algorithm>
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bench/pipeline.h"
#include "common/error.h"
#include "tests/bench/test_util.h"

namespace navbench::estimator {
namespace {

struct ScenarioRun {
  double max_error_m = -1;
  nlohmann::json calibration;
};

ScenarioRun run(const std::string& scenario_name, std::uint64_t seed, const std::string& estimator) {
  // own prefix: the parallel-double scenario tests use scenario_seed_estimator too, and ctest runs them side by side
  const auto dir = testing::fresh_dir("interp_" + scenario_name + "_" + std::to_string(seed) + "_" + estimator);
  bench::simulate_to_dir(bench::load_scenario(scenario_name), seed, dir / "rec");
  bench::estimate_dir(estimator, dir / "rec" / "recording", dir / "est");
  ScenarioRun out;
  for (const auto& [name, value] : bench::score_dirs(dir / "rec" / "answer", dir / "est"))
    if (name == "max_error_m") out.max_error_m = value;
  std::ifstream in(dir / "est" / "estimate.json");
  out.calibration = nlohmann::json::parse(in)["calibration"];
  return out;
}

// The seed (BOARD.md sec 7): single integration was "not solvable" on its walk. Done
// properly it is solvable, and the solver says why the answer is still no: speed along the
// board's axis cannot walk back without turning.
TEST(ThesisInterpolationScenario, SingleIntegrationReportsWhyTheSeedsWalkFails) {
  for (const std::string estimator : {"thesis-parallel-single", "thesis-free-single"}) {
    try {
      run("thesis_out_and_back", 101, estimator);
      ADD_FAILURE() << estimator << ": expected a SolveError";
    } catch (const SolveError& e) {
      EXPECT_NE(std::string(e.what()).find("backwards"), std::string::npos) << e.what();
    }
  }
}

// On a truly parallel board an estimated attitude can only add noise: the parallel method
// beats the free one seed by seed, and the free one still finds gravity.
TEST(ThesisInterpolationScenario, FreeDoubleOnTheTrolleyFindsGravityButLosesToParallel) {
  int parallel_better = 0;
  for (std::uint64_t seed = 101; seed <= 105; ++seed) {
    const ScenarioRun free_run = run("trolley_out_and_back", seed, "thesis-free-double");
    parallel_better += run("trolley_out_and_back", seed, "thesis-parallel-double").max_error_m < free_run.max_error_m;
    const auto& g = free_run.calibration.at("gravity_n_mps2");
    const double magnitude = std::hypot(g[0].get<double>(), g[1].get<double>(), g[2].get<double>());
    EXPECT_NEAR(magnitude, 9.8071, 0.05) << seed;
  }
  EXPECT_GE(parallel_better, 4);
}

// With 1 Hz GNSS fixes the free-board method's error falls by far on the 100 m walk where it
// can meet the fixes; where one calibration cannot hold over the walk it says so (misses a
// fix by more than 5 sigma) instead of answering. Without the magnetometer's full vector in
// its attitude (field_time_s 0, the default since issue 13) that is 4 seeds of 6: the
// outdoor field had steadied the tilt (1 of 6 failed with it), but it turned the attitude by
// a heading-dependent degree, and the method failed on other seeds at other headings.
TEST(ThesisInterpolationScenario, GnssFixesRescueFreeDoubleOnTheStraightWalkOrItSaysItCannot) {
  std::vector<double> plain, gnss;
  int gnss_failures = 0;
  for (std::uint64_t seed = 101; seed <= 106; ++seed) {
    plain.push_back(run("walk_straight_100m", seed, "thesis-free-double").max_error_m);
    try {
      gnss.push_back(run("walk_straight_100m", seed, "thesis-free-double-gnss").max_error_m);
    } catch (const SolveError& e) {
      EXPECT_NE(std::string(e.what()).find("cannot pass through the known positions"), std::string::npos) << e.what();
      ++gnss_failures;
    }
  }
  std::sort(plain.begin(), plain.end());
  ASSERT_GE(gnss.size(), 2u) << "the GNSS variant met the fixes on fewer than two seeds of six";
  EXPECT_LE(gnss_failures, 4);
  for (const double error : gnss) EXPECT_LT(4 * error, plain[2]) << "against the plain method's median " << plain[2] << " m";
}

// Indoors the room's own field turns the compass by degrees, and the board's magnetometer
// errors by a heading-dependent degree or two; the free board's start heading is searched
// for the one the fixes fit best. That is not a better compass (on the seed's walk it lies a
// median 9 deg from the truth's start heading, the compass 2 deg: the turn absorbs the path's
// other errors too), but a better path: on the trolley indoors, with GNSS fixes, the median
// max error over seeds 101-106 is lower than with the compass's heading (4.6 m against 7.2 m
// when measured), and no seed fails that did not.
TEST(ThesisInterpolationScenario, FreeBoardStartHeadingSearchedFromTheFixesGivesABetterPath) {
  const auto dir = testing::fresh_dir("interp_heading_search");
  {
    std::ofstream(dir / "compass.yaml") << "heading_search_deg: 0\n";
  }
  std::vector<double> searched, compass;
  for (std::uint64_t seed = 101; seed <= 106; ++seed) {
    const auto sim = dir / std::to_string(seed);
    bench::simulate_to_dir(bench::load_scenario("trolley_out_and_back"), seed, sim);
    auto max_error = [&](const std::filesystem::path& options, const char* name) {
      try {
        bench::estimate_dir("thesis-free-double-gnss", sim / "recording", sim / name, options);
      } catch (const SolveError&) {
        return std::numeric_limits<double>::infinity();
      }
      for (const auto& [metric, value] : bench::score_dirs(sim / "answer", sim / name))
        if (metric == "max_error_m") return value;
      return std::numeric_limits<double>::quiet_NaN();
    };
    const double with_search = max_error({}, "searched"), with_compass = max_error(dir / "compass.yaml", "compass");
    if (std::isfinite(with_compass)) {
      EXPECT_TRUE(std::isfinite(with_search)) << "seed " << seed << " fails only when searched";
    }
    searched.push_back(with_search);
    compass.push_back(with_compass);
  }
  std::sort(searched.begin(), searched.end());
  std::sort(compass.begin(), compass.end());
  const double searched_median = 0.5 * (searched[2] + searched[3]), compass_median = 0.5 * (compass[2] + compass[3]);
  EXPECT_LT(searched_median, 0.8 * compass_median) << "median max error: searched " << searched_median << " m, compass " << compass_median << " m";
}

}  // namespace
}  // namespace navbench::estimator

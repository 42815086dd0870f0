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

// With 1 Hz GNSS fixes the free-board method's error falls by far on the 100 m walk.
TEST(ThesisInterpolationScenario, GnssFixesRescueFreeDoubleOnTheStraightWalk) {
  std::vector<double> plain, gnss;
  // a solve that cannot pass through the fixes is a failure: it counts as an infinite error
  auto max_error = [](std::uint64_t seed, const char* estimator) {
    try {
      return run("walk_straight_100m", seed, estimator).max_error_m;
    } catch (const SolveError&) {
      return std::numeric_limits<double>::infinity();
    }
  };
  for (std::uint64_t seed = 101; seed <= 105; ++seed) {
    plain.push_back(max_error(seed, "thesis-free-double"));
    gnss.push_back(max_error(seed, "thesis-free-double-gnss"));
  }
  std::sort(plain.begin(), plain.end());
  std::sort(gnss.begin(), gnss.end());
  EXPECT_LT(2 * gnss[2], plain[2]) << "median max error";
  EXPECT_LT(gnss[2], 10.0);  // issue 15's board: 8.8 m under Clang's sanitized build
}

}  // namespace
}  // namespace navbench::estimator

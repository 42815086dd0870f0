// navbench realism (issue 15): the seed's walk, the stairs and the disturbance walk on
// seeds nobody tuned on, every statistic inside its real or published range.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bench/realism.h"
#include "tests/bench/test_util.h"

namespace navbench::bench {
namespace {

nlohmann::json realism_of(const std::string& scenario, std::uint64_t seed, const std::string& other_scenario = "") {
  const auto dir = testing::fresh_dir("realism_" + scenario + "_" + std::to_string(seed));
  auto simulate = [&](const std::string& name, const std::string& out) {
    const auto r = testing::run_navbench("simulate --scenario " + name + " --seed " + std::to_string(seed) + " --out " + (dir / out).string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
  };
  simulate(scenario, "a");
  std::string other;
  if (!other_scenario.empty()) {
    simulate(other_scenario, "b");
    other = " --other " + (dir / "b").string();
  }
  const auto r = testing::run_navbench("realism --in " + (dir / "a").string() + other + " --out " + (dir / "r.json").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::cout << r.output;
  return nlohmann::json::parse(testing::read_file(dir / "r.json"));
}

void expect_all_inside(const nlohmann::json& j, const std::string& what) {
  ASSERT_FALSE(j["checks"].empty()) << what;
  for (const auto& c : j["checks"])
    EXPECT_TRUE(c["inside"].get<bool>()) << what << ": " << c["statistic"] << " = " << c["value"] << ", against " << c["reference"];
}

TEST(Realism, TheSeedsWalkIsInsideTheRealRangesAndSharesNoNoise) {
  const auto j = realism_of("thesis_out_and_back", 31, "stairs_3_floors");
  expect_all_inside(j, "thesis_out_and_back");
  EXPECT_GT(j["cadence_hz"].get<double>(), 0.0);
  EXPECT_LT(j["noise_correlation"].get<double>(), 0.07);
  EXPECT_EQ(j["environment"], "indoor");
}

TEST(Realism, TheStairsStepAtAPersonsRate) {
  const auto j = realism_of("stairs_3_floors", 32);
  expect_all_inside(j, "stairs_3_floors");
  EXPECT_GT(j["stair_step_rate_hz"].get<double>(), 0.0);
}

TEST(Realism, TheDisturbanceWalkIsInsideToo) {
  const auto j = realism_of("walk_magnetic_disturbances", 33);
  expect_all_inside(j, "walk_magnetic_disturbances");
}

}  // namespace
}  // namespace navbench::bench

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "tests/bench/test_util.h"

namespace navbench {
namespace {

using testing::fresh_dir;
using testing::read_file;
using testing::run_navbench;

TEST(Shards, FourShardsMergedEqualTheUnshardedResultsByteForByte) {
  const auto dir = fresh_dir("shards");
  // scenarios with reference points, GNSS and a detector: every kind of result a shard holds
  const std::string common =
      "run --scenarios thesis_out_and_back,walk_straight_100m,walk_magnetic_sources --seeds 3 --quiet --threads 1";
  ASSERT_EQ(run_navbench(common + " --out " + (dir / "whole").string()).exit_code, 0);
  std::string shard_dirs;
  for (int k = 1; k <= 4; ++k) {
    const auto out = dir / fmt::format("shard{}", k);
    const auto r = run_navbench(fmt::format("{} --shard {}/4 --out {}", common, k, out.string()));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    shard_dirs += fmt::format(" {}", out.string());
  }
  EXPECT_NE(read_file(dir / "shard1/results.json"), read_file(dir / "whole/results.json"));
  const auto merged = run_navbench("merge" + shard_dirs + " --out " + (dir / "merged").string());
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  EXPECT_EQ(read_file(dir / "merged/results.json"), read_file(dir / "whole/results.json"));
  EXPECT_EQ(read_file(dir / "merged/scoreboard.md"), read_file(dir / "whole/scoreboard.md"));
  // three of the four shards are not the whole run: merge says so instead of writing it
  const auto partial = run_navbench("merge " + (dir / "shard1").string() + " " + (dir / "shard2").string() + " " +
                                    (dir / "shard3").string() + " --out " + (dir / "partial").string());
  EXPECT_EQ(partial.exit_code, 1) << partial.output;
  EXPECT_NE(partial.output.find("runs are missing"), std::string::npos) << partial.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "partial" / "results.json"));
}

TEST(Shards, BadShardSpecAndOverlappingShardsAreErrors) {
  EXPECT_EQ(run_navbench("run --shard 5/4 --out /tmp/navbench_bad_shard").exit_code, 2);
  EXPECT_EQ(run_navbench("run --shard two --out /tmp/navbench_bad_shard").exit_code, 2);
  const auto dir = fresh_dir("shards_overlap");
  ASSERT_EQ(run_navbench("run --scenarios trolley_out_and_back --quiet --out " + (dir / "a").string()).exit_code, 0);
  const auto r = run_navbench("merge " + (dir / "a").string() + " " + (dir / "a").string() + " --out " + (dir / "m").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("appears in two shards"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace navbench

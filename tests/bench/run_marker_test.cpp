// The run marker carries everything a resume needs (docs/formats.md): the plan and the options a
// run was started with, the disturbance study included; a marker written before the study
// option existed still reads, with no study.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bench/run_marker.h"
#include "tests/bench/test_util.h"

namespace navbench::bench {
namespace {

TEST(RunMarker, RoundTripsThePlanAndTheOptionsOfTheRun) {
  const auto out = testing::fresh_dir("run_marker");
  RunMarker m;
  m.plan.scenarios = {"thesis_out_and_back", "walk_circle"};
  m.plan.estimators = {"eskf"};
  m.plan.seeds = 3;
  m.check = true;
  m.real_data = "../shared/data";
  m.disturbance_study = "disturbance";
  m.cwd = "/tmp";
  begin_run(out, m);
  const RunMarker back = read_run_marker(out);
  EXPECT_EQ(back.plan.scenarios, m.plan.scenarios);
  EXPECT_EQ(back.plan.seeds, 3);
  EXPECT_TRUE(back.check);
  EXPECT_EQ(back.real_data, "../shared/data");
  EXPECT_EQ(back.disturbance_study, "disturbance");

  // an older marker, without the study's key
  std::ifstream in(run_marker_path(out));
  auto j = nlohmann::ordered_json::parse(in);
  in.close();
  j.erase("disturbance_study");
  std::ofstream(run_marker_path(out)) << j.dump(2);
  EXPECT_EQ(read_run_marker(out).disturbance_study, "");
}

}  // namespace
}  // namespace navbench::bench

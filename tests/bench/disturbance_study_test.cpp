// The disturbance study end to end on a small suite (one walk with a magnet clipped to the
// board, its control walk), and the answer key's labels against the interval the scenario
// injects. The full study's numbers are in docs/disturbance.md (navbench study disturbance).
#include <algorithm>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "bench/detection_metrics.h"
#include "bench/disturbance_study.h"
#include "bench/pipeline.h"
#include "bench/scenario.h"
#include "tests/bench/test_util.h"

namespace navbench::bench {
namespace {

TEST(DisturbanceStudy, LabelsFollowTheMagnetClippedToTheBoard) {
  const auto dir = testing::fresh_dir("disturbance_labels");
  const Scenario scenario = load_scenario("disturbance/magnet_attached");
  simulate_to_dir(scenario, 7, dir);
  const auto labels = read_disturbance_key(simulation_dirs(dir).answer / "disturbance.csv");
  const double attached_s = scenario.magnetic.board_magnets.at(0).start_s;
  long before = 0, after = 0, after_disturbed = 0;
  for (const auto& l : labels) {
    const double t = to_seconds(l.t_ns);
    if (t < attached_s) before += l.disturbed;
    if (t > attached_s + 0.02) ++after, after_disturbed += l.disturbed;
  }
  EXPECT_EQ(before, 0);  // nothing else disturbs this walk
  // 9 uT on the board, across the 21 uT horizontal field: every sample after is off by more than 2 deg
  EXPECT_EQ(after_disturbed, after);
}

// A study of one seed over the given scenarios, written under `out`.
DisturbanceStudyOptions small_study(const std::filesystem::path& out, const std::string& scenarios) {
  const auto suite = out / "suite.yaml";
  std::ofstream(suite) << "description: a small suite\nscenarios: [" << scenarios << "]\n";
  DisturbanceStudyOptions options;
  options.suite = suite.string();
  options.seeds = 1;
  options.out = out / "study";
  options.quiet = true;
  return options;
}

// The magnet walk and its control on the seed's board, one detector at its own gate.
DisturbanceStudyOptions magnet_study(const std::filesystem::path& out, const std::string& detector) {
  DisturbanceStudyOptions options = small_study(out, "disturbance/magnet_attached, disturbance/street_control");
  options.boards = {"thesis2006"};
  options.detectors = {detector};
  options.thresholds = {1.0};
  return options;
}

TEST(DisturbanceStudy, SweepsScoresAndNamesAWinner) {
  const auto out = testing::fresh_dir("disturbance_study");
  DisturbanceStudyOptions options = small_study(out, "disturbance/magnet_attached, disturbance/street_control");
  options.boards = {"thesis2006"};
  options.detectors = {"dip-angle", "gyro-consistency"};
  options.thresholds = {0.5, 1.0, 4.0};
  const auto study = run_disturbance_study(options);
  ASSERT_TRUE(std::filesystem::exists(out / "study" / "study.json"));
  ASSERT_TRUE(std::filesystem::exists(out / "study" / "study.svg"));
  // the tables for people, from the same numbers: the winner named in both
  for (const char* file : {"study.md", "report.html"}) {
    std::ifstream in(out / "study" / file);
    const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    EXPECT_NE(text.find("Winner: dip-angle"), std::string::npos) << file;
    EXPECT_NE(text.find("oracle"), std::string::npos) << file;
  }
  EXPECT_FALSE(std::filesystem::exists(out / "study" / "runs"));  // recordings removed
  ASSERT_EQ(study.at("detectors").size(), 2u);
  for (const auto& d : study.at("detectors")) {
    double last_recall = 2.0;
    for (const auto& t : d.at("thresholds")) {
      const auto& row = t.at("boards").at("thesis2006");
      // the magnet (9 uT, stays on) is one event, found at the tests' own gates and below
      if (t.at("threshold").get<double>() <= 1.0) {
        EXPECT_EQ(row.at("event_detection_rate").get<double>(), 1.0) << d.at("detector");
      }
      // a higher threshold never flags more: recall falls or stays
      const double recall = row.at("recall").get<double>();
      EXPECT_LE(recall, last_recall + 1e-12) << d.at("detector");
      last_recall = recall;
      EXPECT_TRUE(row.at("false_alarms_per_min_controls").contains("disturbance/street_control"));
    }
  }
  const auto& winner = study.at("winner");
  for (const char* key : {"detector", "threshold", "f1", "latency_s", "false_alarms_per_min_max"}) EXPECT_TRUE(winner.contains(key)) << key;
  // the magnet stays on for 31 s: a test that sees the state (the dip) keeps flagging it, one
  // that sees changes (the gyro's) takes the new field for a new place after 30 s and misses
  // the walk's last second (F1 0.99), so the dip wins here
  EXPECT_EQ(winner.at("detector").get<std::string>(), "dip-angle");
  EXPECT_GT(winner.at("f1").get<double>(), 0.9);
  // gating the attitude core by the dip helps on the magnet walk
  const auto& gating = study.at("gating").at("thesis2006");
  EXPECT_LT(gating.at("dip-angle").at("heading_rmse_deg_disturbed_walks").get<double>(),
            0.9 * gating.at("none").at("heading_rmse_deg_disturbed_walks").get<double>());
  // and so does gating the aided INS's magnetometer by it: its causal heading while the magnet
  // is on, against the same filter taking every field sample
  const auto& aided = study.at("aided_ins_gating").at("thesis2006");
  for (const auto& gate : {"none", "builtin", "dip-angle", "gyro-consistency", "combined"})
    for (const char* key : {"heading_rmse_deg_while_disturbed", "causal_max_error_m_disturbed_walks", "smoothed_max_error_m_disturbed_walks"})
      EXPECT_TRUE(aided.at(gate).at(key).is_number()) << gate << " " << key;
  const double ungated = aided.at("none").at("heading_rmse_deg_while_disturbed").get<double>();
  const double gated = aided.at("dip-angle").at("heading_rmse_deg_while_disturbed").get<double>();
  RecordProperty("aided_heading_ungated_deg", std::to_string(ungated));
  RecordProperty("aided_heading_dip_gated_deg", std::to_string(gated));
  EXPECT_LT(gated, 0.9 * ungated);
  // a perfect detector, the answer key's labels as the gate, bounds what gating buys: it helps
  // on the magnet walk too, the core and the aided INS alike
  EXPECT_LT(gating.at("oracle").at("heading_rmse_deg_disturbed_walks").get<double>(),
            0.9 * gating.at("none").at("heading_rmse_deg_disturbed_walks").get<double>());
  EXPECT_LT(aided.at("oracle").at("heading_rmse_deg_while_disturbed").get<double>(), 0.9 * ungated);
}

// --first-seed: every scenario from that seed on (held-out seeds), and the study says so.
TEST(DisturbanceStudy, FirstSeedRunsEveryScenarioFromThatSeed) {
  const auto out = testing::fresh_dir("disturbance_study_first_seed");
  DisturbanceStudyOptions options = magnet_study(out, "field-norm");
  options.seeds = 2;
  options.first_seed = 101;
  const auto study = run_disturbance_study(options);
  EXPECT_EQ(study.at("first_seed").get<std::uint64_t>(), 101u);
  std::multiset<std::uint64_t> seeds;
  for (const auto& r : study.at("recordings")) seeds.insert(r.at("seed").get<std::uint64_t>());
  EXPECT_EQ(seeds, (std::multiset<std::uint64_t>{101, 101, 102, 102}));
}

// --turn-deg / --move-to: the study of the same walks turned and carried elsewhere (the
// bench's metamorphic checks, bench/scenario_transform.h), and the study says so. The magnet
// clipped to the board is found at Helsinki (dip 74 deg) as at Zurich (63 deg): the gyro test's
// gate is in degrees of heading.
TEST(DisturbanceStudy, TurnedAndMovedStudiesSaySo) {
  const auto out = testing::fresh_dir("disturbance_study_moved");
  DisturbanceStudyOptions options = magnet_study(out, "gyro-consistency");
  options.turn_deg = 90.0;
  options.move_to = std::pair{60.17, 24.94};
  const auto study = run_disturbance_study(options);
  EXPECT_EQ(study.at("turn_deg").get<double>(), 90.0);
  EXPECT_EQ(study.at("move_to").get<std::vector<double>>(), (std::vector<double>{60.17, 24.94}));
  const auto& row = study.at("detectors").at(0).at("thresholds").at(0).at("boards").at("thesis2006");
  EXPECT_EQ(row.at("event_detection_rate").get<double>(), 1.0);
  EXPECT_GT(row.at("recall").get<double>(), 0.8);
  // a place off the Earth is refused before anything runs
  EXPECT_NE(testing::run_navbench("study disturbance --move-to 95,0 --out " + (out / "refused").string()).exit_code, 0);
  EXPECT_FALSE(std::filesystem::exists(out / "refused"));
}

// The winner's numbers split by the place's own field: each walk in the split of its scenario's
// magnetic.environment, and the pooled precision and recall, weighted means of the parts',
// between them.
TEST(DisturbanceStudy, TheWinnerIsSplitByThePlacesField) {
  const auto out = testing::fresh_dir("disturbance_study_environment");
  DisturbanceStudyOptions options =
      small_study(out, "disturbance/magnet_attached, disturbance/corridor_steel_doors, disturbance/street_control");
  options.boards = {"thesis2006"};
  options.detectors = {"gyro-consistency"};
  options.thresholds = {0.7, 1.0};
  const auto study = run_disturbance_study(options);
  const auto& split = study.at("winner").at("by_environment");
  ASSERT_TRUE(split.contains("indoor") && split.contains("outdoor")) << split.dump();
  EXPECT_EQ(split.size(), 2u);  // the control walk is in neither
  using Names = std::vector<std::string>;
  EXPECT_EQ(split.at("indoor").at("walks").get<Names>(), Names{"disturbance/corridor_steel_doors"});
  EXPECT_EQ(split.at("outdoor").at("walks").get<Names>(), Names{"disturbance/magnet_attached"});
  const double threshold = study.at("winner").at("threshold").get<double>();
  const auto& thresholds = study.at("detectors").at(0).at("thresholds");
  const auto& pooled = thresholds.at(threshold == 0.7 ? 0 : 1).at("boards").at("thesis2006");
  for (const char* key : {"precision", "recall"}) {
    const double indoor = split.at("indoor").at("boards").at("thesis2006").at(key).get<double>();
    const double outdoor = split.at("outdoor").at("boards").at("thesis2006").at(key).get<double>();
    EXPECT_NE(indoor, outdoor) << key;  // two different walks, so the split says something
    EXPECT_GE(pooled.at(key).get<double>(), std::min(indoor, outdoor) - 1e-12) << key;
    EXPECT_LE(pooled.at(key).get<double>(), std::max(indoor, outdoor) + 1e-12) << key;
    EXPECT_EQ(split.at("outdoor").at("worst_board").at(key), split.at("outdoor").at("boards").at("thesis2006").at(key)) << key;
  }
  // the best on a place's walks alone is at least as good there as the winner over all of them
  ASSERT_TRUE(study.at("winner").at("within_false_alarm_limit").get<bool>());
  for (const auto& [environment, e] : split.items()) {
    ASSERT_TRUE(e.contains("best_here")) << environment;
    EXPECT_GE(e.at("best_here").at("f1").get<double>(), e.at("worst_board").at("f1").get<double>()) << environment;
  }
  // the aided INS's gated heading by the place's field: one walk each here, so each is that
  // walk's own row, and the median over both walks is their mean
  const auto& by_place = study.at("aided_ins_gating_by_environment");
  for (const char* gate : {"none", "gyro-consistency", "oracle"}) {
    std::map<std::string, double> own;
    for (const auto& r : study.at("recordings"))
      if (!r.at("control").get<bool>())
        own[r.at("scenario").get<std::string>()] = r.at("aided_ins").at(gate).at("heading_rmse_deg_while_disturbed").get<double>();
    const double indoor = by_place.at("indoor").at("thesis2006").at(gate).get<double>();
    const double outdoor = by_place.at("outdoor").at("thesis2006").at(gate).get<double>();
    EXPECT_EQ(indoor, own.at("disturbance/corridor_steel_doors")) << gate;
    EXPECT_EQ(outdoor, own.at("disturbance/magnet_attached")) << gate;
    EXPECT_NEAR(study.at("aided_ins_gating").at("thesis2006").at(gate).at("heading_rmse_deg_while_disturbed").get<double>(),
                0.5 * (indoor + outdoor), 1e-12) << gate;
  }
  std::ifstream in(out / "study" / "study.md");
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  EXPECT_NE(text.find("by the place's own field"), std::string::npos);
  EXPECT_NE(text.find("| indoor | disturbance/corridor_steel_doors |"), std::string::npos);
  EXPECT_NE(text.find("| indoor | thesis2006 |"), std::string::npos);
}

TEST(DisturbanceStudy, ASuiteWithoutControlsIsRefused) {
  const auto out = testing::fresh_dir("disturbance_study_refused");
  EXPECT_THROW(run_disturbance_study(small_study(out, "disturbance/magnet_attached")), std::exception);
}

}  // namespace
}  // namespace navbench::bench

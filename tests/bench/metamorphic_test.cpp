// Metamorphic tests of the estimator contract: the same walk turned to face north, west
// and south, or carried to another latitude, scores like the original facing east (median
// over seeds the estimators were not tuned on), and no estimator fails on one heading
// where it succeeds on another. The estimators see only the recording: they must find the
// board's heading themselves.
#include <algorithm>
#include <atomic>
#include <map>
#include <thread>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bench/pipeline.h"
#include "common/truth_io.h"
#include "estimator/registry.h"
#include "bench/scenario_transform.h"
#include "tests/bench/test_util.h"

namespace navbench::bench {
namespace {

struct Variant {
  std::string name;
  bench::Scenario scenario;
};

std::vector<Variant> variants_of(const std::string& scenario_name) {
  const bench::Scenario east = bench::load_scenario(scenario_name);
  return {{"east", east},
          {"north", bench::turned(east, 90.0)},
          {"west", bench::turned(east, 180.0)},
          {"south", bench::turned(east, 270.0)},
          // Helsinki: the field dips 75 deg instead of 64 and gravity is 0.1 % stronger
          {"north at 60.2 N", bench::moved(bench::turned(east, 90.0), 60.17, 24.94)}};
}

// The default estimators that give a track (the disturbance detectors give none).
std::vector<std::string> track_estimators() {
  std::vector<std::string> detectors;
  for (const auto& info : estimator::list_estimators())
    if (info.description.rfind("magnetic-disturbance detector", 0) == 0) detectors.push_back(info.name);
  std::vector<std::string> names;
  for (const auto& name : estimator::default_estimators())
    if (std::find(detectors.begin(), detectors.end(), name) == detectors.end()) names.push_back(name);
  return names;
}

// max_error_m of every (variant, estimator, seed); NaN where the estimator failed.
using Scores = std::map<std::string, std::map<std::string, std::vector<double>>>;

Scores score_variants(const std::vector<Variant>& variants, const std::vector<std::uint64_t>& seeds) {
  const auto estimators = track_estimators();
  struct Job {
    std::size_t variant, seed;
  };
  std::vector<Job> jobs;
  for (std::size_t v = 0; v < variants.size(); ++v)
    for (std::size_t s = 0; s < seeds.size(); ++s) jobs.push_back({v, s});
  std::vector<std::vector<double>> results(jobs.size(), std::vector<double>(estimators.size(), std::nan("")));
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t j; (j = next++) < jobs.size();) {
      const auto& job = jobs[j];
      const auto dir = testing::fresh_dir(fmt::format("meta_{}_{}_{}", variants[job.variant].scenario.name, job.variant, seeds[job.seed]));
      simulate_to_dir(variants[job.variant].scenario, seeds[job.seed], dir);
      const auto [recording, answer] = simulation_dirs(dir);
      for (std::size_t e = 0; e < estimators.size(); ++e) {
        try {
          estimate_dir(estimators[e], recording, dir / estimators[e]);
          for (const auto& [name, value] : score_dirs(answer, dir / estimators[e]))
            if (name == "max_error_m") results[j][e] = value;
        } catch (const std::exception&) {
        }
      }
    }
  };
  std::thread a(worker), b(worker);
  a.join();
  b.join();
  Scores scores;
  for (std::size_t j = 0; j < jobs.size(); ++j)
    for (std::size_t e = 0; e < estimators.size(); ++e)
      scores[variants[jobs[j].variant].name][estimators[e]].push_back(results[j][e]);
  return scores;
}

double median_of_successes(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Standard error of a median of n samples, 1.25 sigma / sqrt(n), sigma from the interquartile range.
double median_standard_error(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
  if (v.size() < 2) return 0.0;
  std::sort(v.begin(), v.end());
  auto at = [&](double q) {
    const double x = q * static_cast<double>(v.size() - 1);
    const auto i = static_cast<std::size_t>(x);
    return i + 1 < v.size() ? v[i] + (x - static_cast<double>(i)) * (v[i + 1] - v[i]) : v[i];
  };
  return 1.25 * (at(0.75) - at(0.25)) / 1.349 / std::sqrt(static_cast<double>(v.size()));
}

void expect_heading_and_place_invariant(const std::string& scenario_name) {
  const std::vector<std::uint64_t> seeds = {101, 102, 103, 104, 105, 106};  // not the suite's 1-10
  const auto variants = variants_of(scenario_name);
  const Scores scores = score_variants(variants, seeds);
  std::string table = fmt::format("{} median max_error_m over seeds 101-106 (failures): east, north, west, south, north at 60.2 N\n", scenario_name);
  for (const auto& estimator : track_estimators()) {
    const auto& east = scores.at("east").at(estimator);
    const double reference = median_of_successes(east);
    table += fmt::format("  {:<28}", estimator);
    for (const auto& variant : variants) {
      const auto& runs = scores.at(variant.name).at(estimator);
      const double median = median_of_successes(runs);
      const auto failures = std::count_if(runs.begin(), runs.end(), [](double x) { return std::isnan(x); });
      table += fmt::format(" {:>8.3f} ({})", median, failures);
      for (std::size_t s = 0; s < seeds.size(); ++s)
        EXPECT_EQ(std::isnan(runs[s]), std::isnan(east[s]))
            << estimator << " seed " << seeds[s] << ": fails on one heading and not on the other (" << variant.name << ")";
      if (std::isnan(reference) || std::isnan(median)) continue;
      // A board's compass deviation (magnetometer misalignment, the accelerometer's tilt error
      // times tan(dip)) depends on the heading and the latitude, as on a real board; over
      // boards it does not. So a turned or moved scenario scores the same within 15 % or, where
      // the seeds spread more, within 2.5 standard errors of the two medians (about 1 %
      // chance of a false alarm); an estimator that is wrong at some heading differs by far more.
      const double allowed = std::max({0.15 * reference, 0.15, 2.5 * std::hypot(median_standard_error(east), median_standard_error(runs))});
      EXPECT_LE(std::abs(median - reference), allowed)
          << estimator << " " << variant.name << ": median max error " << median << " m against " << reference << " m facing east";
    }
    table += "\n";
  }
  std::cout << table;
}

TEST(Metamorphic, SeedsWalkScoresTheSameAtAnyHeadingAndLatitude) { expect_heading_and_place_invariant("thesis_out_and_back"); }
TEST(Metamorphic, TrolleyScoresTheSameAtAnyHeadingAndLatitude) { expect_heading_and_place_invariant("trolley_out_and_back"); }
TEST(Metamorphic, StraightWalkScoresTheSameAtAnyHeadingAndLatitude) { expect_heading_and_place_invariant("walk_straight_100m"); }

// The same check from the command line, for anyone's estimator: `run --turn-deg D --move-to
// LAT,LON` simulates every scenario turned and moved, records that in results.json, and
// --check then holds the scores to the unturned baseline.
TEST(Metamorphic, RunTurnsAndMovesEveryScenarioAndRecordsIt) {
  const auto dir = testing::fresh_dir("run_turned");
  const auto r = testing::run_navbench("run --scenarios trolley_out_and_back --estimators thesis-parallel-double --seeds 2 --quiet "
                                       "--turn-deg 90 --move-to -33.87,151.21 --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto results = nlohmann::json::parse(testing::read_file(dir / "results.json"));
  EXPECT_EQ(results["plan"]["turn_deg"], 90.0);
  EXPECT_EQ(results["plan"]["move_to"], nlohmann::json({-33.87, 151.21}));
  // the trolley now goes north: the truth reaches y = 10 m with x near 0
  double max_y = 0, max_x = 0;
  for (const auto& s : read_truth_csv(dir / "runs/trolley_out_and_back/seed1/answer/truth.csv").samples) {
    max_y = std::max(max_y, s.p_n.y());
    max_x = std::max(max_x, std::abs(s.p_n.x()));
  }
  EXPECT_NEAR(max_y, 10.0, 0.05);
  EXPECT_LT(max_x, 0.5);
  const auto session = nlohmann::json::parse(testing::read_file(dir / "runs/trolley_out_and_back/seed1/recording/recording.json"));
  EXPECT_EQ(session["origin"]["lat_deg"], -33.87);
  // and the estimator still finds the way (the scores stay like the unturned ones; the suite's gate holds them)
  EXPECT_LT(results["runs"][0]["metrics"]["max_error_m"].get<double>(), 2.0);  // indoors, seeds 1-10 facing east: 0.58 m median, this one 1.28 m
  EXPECT_NE(testing::run_navbench("run --scenarios trolley_out_and_back --move-to 95,0 --out " + dir.string()).exit_code, 0);
}

}  // namespace
}  // namespace navbench::bench

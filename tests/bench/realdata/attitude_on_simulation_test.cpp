// The attitude core on recordings it was not tuned on: a simulated board's own imu.csv (its
// log through the nominal datasheet, every board error still in it), unseen seeds, the walk
// facing east and turned to face north. The modern MEMS preset: the seed's 2006 gyros read
// several deg/s off zero through the nominal datasheet, more than a MEMS orientation filter's
// bias estimate may reach (2 deg/s, as VQF), and need the seed's static calibration first.
// Inclination (BROAD's definition) is compared: it does not depend on the magnetic
// declination the filter cannot know.
#include <cmath>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "bench/pipeline.h"
#include "bench/realdata/orientation_metrics.h"
#include "bench/scenario_transform.h"
#include "common/imu_io.h"
#include "common/truth_io.h"
#include "estimator/imu_registry.h"
#include "tests/bench/test_util.h"

namespace navbench::bench {
namespace {

double inclination_rmse_deg(const Scenario& scenario, std::uint64_t seed, const std::string& estimator_name) {
  const auto dir = testing::fresh_dir(fmt::format("attitude_sim_{}_{}", scenario.name, seed));
  simulate_to_dir(scenario, seed, dir);
  const auto [recording_dir, answer_dir] = simulation_dirs(dir);
  ImuRecording recording;
  recording.samples = read_imu_csv(recording_dir / "imu.csv");
  recording.session.has_magnetometer = true;
  recording.session.sample_rate_hz =
      static_cast<double>(recording.samples.size() - 1) / to_seconds(recording.samples.back().t_ns - recording.samples.front().t_ns);
  auto estimator = estimator::make_imu_estimator(estimator_name);
  const auto estimate = estimator::run_imu_estimator(*estimator, recording);
  const Truth truth = read_truth_csv(answer_dir / "truth.csv");
  double sum = 0;
  long n = 0;
  std::size_t j = 0;
  for (const auto& s : estimate.causal->samples) {
    while (j + 1 < truth.samples.size() && truth.samples[j + 1].t_ns <= s.t_ns) ++j;
    const double e = realdata::orientation_error(*s.q_nb, truth.samples[j].q_nb).inclination_deg;
    sum += e * e, ++n;
  }
  return std::sqrt(sum / static_cast<double>(n));
}

TEST(AttitudeOnSimulation, TheCoreLevelsAModernBoardOnUnseenSeedsAtAnyHeading) {
  Scenario east = load_scenario("walk_circle");
  east.board.preset = "modern-mems";
  const Scenario north = turned(east, 90.0);
  double core_sum = 0, madgwick_sum = 0;
  for (std::uint64_t seed : {201, 202}) {
    const double e = inclination_rmse_deg(east, seed, "attitude-9d"), n = inclination_rmse_deg(north, seed, "attitude-9d");
    const double madgwick = inclination_rmse_deg(east, seed, "madgwick-reference");
    std::cout << fmt::format("walk_circle seed {}: inclination RMSE attitude-9d {:.2f} deg east, {:.2f} north; Madgwick {:.2f}\n", seed, e, n,
                             madgwick);
    EXPECT_LT(e, 3.0) << seed;
    EXPECT_LT(std::abs(e - n), std::max(0.25 * e, 0.2)) << seed;  // facing another way changes little
    core_sum += e, madgwick_sum += madgwick;
  }
  // better than Madgwick over the seeds (issue 15's heel strikes: seed 202 is 2.13 deg against
  // Madgwick's 1.78, seed 201 0.88 against 2.04)
  EXPECT_LT(core_sum, madgwick_sum);
}

}  // namespace
}  // namespace navbench::bench

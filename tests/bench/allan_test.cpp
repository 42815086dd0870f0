// The Allan tool against closed forms and against the modern-mems preset's own noise terms,
// on a simulated 3-hour static recording (several seeds), through the board-log file and
// the command.
#include "bench/scenario.h"
#include "bench/allan.h"

#include <algorithm>
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/random_stream.h"
#include "sensormodel/board_model.h"
#include "sensormodel/board_preset.h"
#include "tests/bench/test_util.h"

namespace navbench::bench {
namespace {

TEST(Allan, WhiteNoiseFallsAsOneOverRootTauWithItsDensity) {
  // white noise of density N sampled at dt has per-sample sigma N / sqrt(dt)
  const double dt = 0.01, density = 0.003;
  RandomStream rng(3, "allan.white");
  std::vector<double> x(400000);
  for (auto& v : x) v = density / std::sqrt(dt) * rng.normal();
  const auto points = overlapping_allan(x, dt);
  for (const auto& p : points) {
    if (p.clusters > 100) {
      EXPECT_NEAR(p.adev / (density / std::sqrt(p.tau_s)), 1.0, 0.1) << p.tau_s;
    }
  }
  const auto fit = fit_allan(points);
  EXPECT_NEAR(fit.white / density, 1.0, 0.02);
  EXPECT_LT(fit.random_walk, 0.05 * density);
}

TEST(Allan, RandomWalkRisesAsRootTauOverThree) {
  const double dt = 0.01, k = 1e-3;
  RandomStream rng(4, "allan.walk");
  std::vector<double> x(400000);
  double b = 0;
  for (auto& v : x) v = (b += k * std::sqrt(dt) * rng.normal());
  const auto fit = fit_allan(overlapping_allan(x, dt));
  EXPECT_NEAR(fit.random_walk / k, 1.0, 0.15);
}

// Issue 4: a 3-hour static recording of modern-mems; the tool recovers the preset's white
// noise, bias instability and random walk within 10 % (gyro and accelerometer, x axis,
// median over three seeds: one Allan plot of 3 h scatters by more at the longest taus).
TEST(Allan, RecoversTheModernPresetsNoiseFromThreeStaticHours) {
  const auto preset = sensormodel::load_board_preset_by_name("modern-mems");
  bench::Scenario scenario;
  scenario.name = "static_3h";
  scenario.duration_s = 3 * 3600.0;
  Truth truth;
  truth.duration_s = scenario.duration_s;
  for (const double t : {0.0, scenario.duration_s + 1.0}) {
    TruthSample s;
    s.t_ns = from_seconds(t);
    s.f_b = Vec3(0, 0, 9.80665);
    s.temperature_degC = 25.0;
    s.stationary = true;
    truth.samples.push_back(s);
  }
  std::vector<nlohmann::json> fits;
  for (std::uint64_t seed : {21, 22, 23}) {
    const auto dir = testing::fresh_dir("allan_" + std::to_string(seed));
    sensormodel::write_recording(dir.string(), sensormodel::record(scenario, scenario, truth, preset, {seed, seed}));
    const auto r = testing::run_navbench("allan --log " + (dir / "board.log").string() + " --board modern-mems --out " + dir.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::ifstream in(dir / "allan.json");
    fits.push_back(nlohmann::json::parse(in));
  }
  auto median_of = [&](const char* channel, const char* term) {
    std::vector<double> v;
    for (const auto& f : fits) v.push_back(f["channels"][channel][term].get<double>());
    std::sort(v.begin(), v.end());
    return v[1];
  };
  struct Expect {
    const char* channel;
    const sensormodel::TriadErrors& errors;
  };
  for (const Expect& e : {Expect{"gyro_x", preset.errors.gyro}, Expect{"accel_x", preset.errors.accel}}) {
    EXPECT_NEAR(median_of(e.channel, "white_per_sqrt_hz") / e.errors.noise_density, 1.0, 0.1) << e.channel;
    EXPECT_NEAR(median_of(e.channel, "bias_instability") / e.errors.bias_instability, 1.0, 0.1) << e.channel;
    EXPECT_NEAR(median_of(e.channel, "random_walk_per_sqrt_s") / e.errors.random_walk, 1.0, 0.1) << e.channel;
  }
}

}  // namespace
}  // namespace navbench::bench

// The estimators' costs. thesis-parallel-double's solver on recordings of growing length, up to the 10.5 h (2.8 M samples)
// that exhausted the seed's MATLAB. Items are samples.
#include <benchmark/benchmark.h>

#include "common/random_stream.h"
#include <filesystem>

#include "bench/pipeline.h"
#include "estimator/parallel_double_solver.h"
#include "estimator/recording_driver.h"
#include "estimator/registry.h"
#include "sim/scenario.h"

namespace {

navbench::estimator::ParallelDoubleProblem synthetic_problem(std::size_t samples) {
  navbench::estimator::ParallelDoubleProblem pb;
  pb.dt_s = 1.0 / 74.447;
  navbench::RandomStream rng(7, "bench.counts");
  pb.counts.reserve(samples);
  for (std::size_t i = 0; i < samples; ++i)
    pb.counts.push_back({2040 + rng.normal(), 2040 + rng.normal(), 2120 + rng.normal()});
  pb.nominal_offset_counts = {2040, 2040, 1980};
  pb.nominal_scale_mps2_per_count = 9.80665 / 140;
  const double duration = static_cast<double>(samples) * pb.dt_s;
  pb.fixes = {{navbench::from_seconds(duration / 2), {1, 1, 0}, 0.02}, {navbench::from_seconds(duration), {0, 0, 0}, 0.02}};
  return pb;
}

void BM_ParallelDoubleSolve(benchmark::State& state) {
  const auto pb = synthetic_problem(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    const auto solution = navbench::estimator::solve_parallel_double(pb, {});
    benchmark::DoNotOptimize(solution.path_n.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ParallelDoubleSolve)->Arg(2829)->Arg(100000)->Arg(2812000)->Unit(benchmark::kMillisecond);

}  // namespace

// The disturbance detector on a simulated walk (items: board samples).
void BM_GyroMagDetector(benchmark::State& state) {
  const auto dir = std::filesystem::temp_directory_path() / "navbench_bench_detector";
  navbench::bench::simulate_to_dir(navbench::sim::load_scenario("walk_magnetic_disturbances"), 1, dir);
  long samples = 0;
  for (auto _ : state) {
    auto detector = navbench::estimator::make_estimator("gyro-mag-consistency");
    const auto result = navbench::estimator::run_on_recording(*detector, dir);
    samples += result.log_report.samples;
    benchmark::DoNotOptimize(result.estimate.detections.data());
  }
  state.SetItemsProcessed(samples);
}
BENCHMARK(BM_GyroMagDetector)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();

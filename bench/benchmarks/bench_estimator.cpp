// thesis-parallel-double on recordings of growing length, up to the 10.5 h (2.8 M samples)
// that exhausted the seed's MATLAB. Items are samples.
#include <benchmark/benchmark.h>

#include "common/random_stream.h"
#include "estimator/parallel_double_solver.h"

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

BENCHMARK_MAIN();

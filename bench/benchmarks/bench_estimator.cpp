// The estimators' costs. thesis-parallel-double's solver on recordings of growing length, up to the 10.5 h (2.8 M samples)
// that exhausted the seed's MATLAB. Items are samples.
#include <benchmark/benchmark.h>

#include "common/random_stream.h"
#include <filesystem>

#include "bench/pipeline.h"
#include "estimator/interpolation_solver.h"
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

// The Levenberg-Marquardt solver of the other three methods on the same counts, with a fix
// every 10 minutes placed where the model puts the board at known unknowns (so the fit is
// consistent, as on real data); the free board turns slowly so that gravity and offsets
// separate. Arg 1: 0 parallel-single, 1 free-double, 2 free-single.
void BM_InterpolationSolve(benchmark::State& state) {
  namespace est = navbench::estimator;
  const auto linear = synthetic_problem(static_cast<std::size_t>(state.range(0)));
  est::InterpolationProblem pb;
  pb.dt_s = linear.dt_s;
  pb.counts = linear.counts;
  pb.nominal_offset_counts = linear.nominal_offset_counts;
  pb.nominal_scale = navbench::Vec3::Constant(linear.nominal_scale_mps2_per_count);
  pb.free_board = state.range(1) > 0;
  pb.integration = state.range(1) == 1 ? est::Integration::kDouble : est::Integration::kSingle;
  Eigen::VectorXd theta(pb.free_board ? 9 : 6);
  theta.head<3>() = pb.nominal_scale * 1.01;
  theta.segment<3>(3) = pb.nominal_scale.cwiseProduct(navbench::Vec3(0.2, -0.3, 140.5));
  if (pb.free_board) {
    theta.segment<3>(3) = pb.nominal_scale.cwiseProduct(navbench::Vec3(0.2, -0.3, 0.5));
    theta.tail<3>() = navbench::Vec3(0, 0, 140 * pb.nominal_scale.z());
    for (std::size_t i = 0; i < pb.counts.size(); ++i)
      pb.q_nb.emplace_back(Eigen::AngleAxisd(1e-4 * static_cast<double>(i), navbench::Vec3::UnitZ()));
  }
  const auto step = static_cast<std::size_t>(600.0 / pb.dt_s);
  for (std::size_t k = std::min(step, pb.counts.size()); k <= pb.counts.size(); k += std::min(step, pb.counts.size())) {
    navbench::Vec3 s_k;
    Eigen::MatrixXd unused;
    est::interpolation_position(pb, pb.integration, theta, k, s_k, unused);
    pb.fixes.push_back({navbench::from_seconds(static_cast<double>(k) * pb.dt_s), s_k, 0.02});
  }
  est::InterpolationOptions options;
  options.max_misfit_m = 1e9;
  options.max_condition = 1e16;
  for (auto _ : state) {
    const auto solution = est::solve_interpolation(pb, options);
    benchmark::DoNotOptimize(solution.path_n.data());
    state.counters["iterations"] = solution.iterations;
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_InterpolationSolve)->ArgsProduct({{2829, 2812000}, {0, 1, 2}})->Unit(benchmark::kMillisecond);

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

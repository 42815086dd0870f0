// The estimators' costs. thesis-parallel-double's solver on recordings of growing length, up to the 10.5 h (2.8 M samples)
// that exhausted the seed's MATLAB. Items are samples.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <vector>

#include <tbb/task_arena.h>

#include "bench/pipeline.h"
#include "common/board_datasheet.h"
#include "common/random_stream.h"
#include "estimator/interpolation_pass.h"
#include "estimator/interpolation_solver.h"
#include "estimator/parallel_double_solver.h"
#include "estimator/recording_driver.h"
#include "estimator/registry.h"
#include "bench/scenario.h"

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

// The Levenberg-Marquardt solver of the other three methods, on a recording of the same
// lengths that their models describe: the board moves forward along its x axis at 0.6-1.4
// m/s, reads gravity and its acceleration in counts with 0.6 counts of noise, and (free
// board) turns and rolls; a fix every 10 minutes, 2 cm. Arg 1: 0 parallel-single,
// 1 free-double, 2 free-single. Arg 2: the counts' noise in tenths of a count: 6 (the
// board's, about 0.6 counts), 0 (none: the model describes the data exactly). With the
// board's noise integrated for 10.5 hours with one calibration, the velocity wanders by
// about 1 m/s; free single integration then misses the fixes by about a kilometre
// (worst_misfit_m) on the way to its minimum and Levenberg-Marquardt does not reach it
// within its step limit; the noise-free case is the solver's cost where the model holds.
// Passes over recordings longer than 65,536 samples run on all cores: the times are wall
// times, and the CPU column is the whole process's.
// method: 0 parallel-single, 1 free-double, 2 free-single; noise in tenths of a count
navbench::estimator::InterpolationProblem bench_problem(std::size_t samples, std::int64_t method, std::int64_t noise_tenths) {
  namespace est = navbench::estimator;
  using navbench::Quat;
  using navbench::Vec3;
  est::InterpolationProblem pb;
  pb.dt_s = 1.0 / 74.447;
  pb.nominal_offset_counts = {2040, 2040, 1980};
  pb.nominal_scale = Vec3::Constant(9.80665 / 140);
  pb.free_board = method > 0;
  pb.integration = method == 1 ? est::Integration::kDouble : est::Integration::kSingle;
  pb.gravity_mps2 = 9.8071;
  const Vec3 p(0.0701, 0.0689, 0.0712), o(2041.3, 2037.8, 1983.4), g(0, 0, 9.8071);
  navbench::RandomStream rng(7, "bench.counts");
  auto heading = [&](double t) { return pb.free_board ? 0.6 * std::sin(0.15 * t) : 0.0; };
  auto velocity = [&](double t) {
    const double speed = 1.0 + 0.4 * std::sin(0.5 * t);
    return Vec3(speed * std::cos(heading(t)), speed * std::sin(heading(t)), 0.0);
  };
  pb.v0_n = velocity(0);
  Vec3 v = pb.v0_n, position = Vec3::Zero();
  const auto fix_every = static_cast<std::size_t>(600.0 / pb.dt_s);
  const double noise = 0.1 * static_cast<double>(noise_tenths);
  for (std::size_t j = 1; j <= samples; ++j) {
    const double t = static_cast<double>(j) * pb.dt_s;
    const Vec3 v_next = velocity(t), acc = (v_next - v) / pb.dt_s;
    const Quat q_nb = pb.free_board ? Quat(Eigen::AngleAxisd(heading(t), Vec3::UnitZ()) *
                                           Eigen::AngleAxisd(0.3 * std::sin(0.7 * t), Vec3::UnitX()))
                                    : Quat::Identity();
    if (pb.free_board) pb.q_nb.push_back(q_nb);
    pb.counts.push_back(o + (q_nb.conjugate() * (acc + g)).cwiseQuotient(p) + noise * Vec3(rng.normal(), rng.normal(), rng.normal()));
    v = v_next;
    position += pb.dt_s * v;
    if (j % fix_every == 0 || j == samples) pb.fixes.push_back({navbench::from_seconds(t), position, 0.02});
  }
  return pb;
}

void BM_InterpolationSolve(benchmark::State& state) {
  namespace est = navbench::estimator;
  const auto pb = bench_problem(static_cast<std::size_t>(state.range(0)), state.range(1), state.range(2));
  est::InterpolationOptions options;
  options.max_misfit_m = 1e9;  // noise double-integrated over hours: the fit is poor, the cost is what is measured
  for (auto _ : state) {
    const auto solution = est::solve_interpolation(pb, options);
    benchmark::DoNotOptimize(solution.path_n.data());
    state.counters["iterations"] = solution.iterations;
    state.counters["converged"] = solution.converged;
    state.counters["worst_misfit_m"] = solution.worst_misfit_m;
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_InterpolationSolve)
    ->ArgsProduct({{2829, 2812000}, {0, 1, 2}, {6, 0}})
    ->UseRealTime()
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);


// One pass of the interpolation model (positions and Jacobian at the fixes) over the 10.5 h
// recording, on 1 or 2 threads: the parallel speed-up of the chunked pass, in one run.
// Arg 1 as above; arg 2: threads.
void BM_InterpolationPass(benchmark::State& state) {
  namespace est = navbench::estimator;
  const auto pb = bench_problem(static_cast<std::size_t>(state.range(0)), state.range(1), 6);
  Eigen::VectorXd theta(pb.free_board ? 9 : 6);
  theta.head<3>() = pb.nominal_scale;
  theta.segment<3>(3).setZero();
  if (pb.free_board) theta.tail<3>() = navbench::Vec3(0, 0, pb.gravity_mps2);
  std::vector<std::size_t> at;
  for (const auto& fix : pb.fixes) at.push_back(static_cast<std::size_t>(navbench::to_seconds(fix.t_ns) / pb.dt_s));
  const est::InterpolationPass pass(pb, pb.integration, pb.nominal_offset_counts);
  std::vector<navbench::Vec3> s;
  std::vector<est::PassJacobian> J;
  tbb::task_arena arena(static_cast<int>(state.range(2)));
  arena.execute([&] { pass.evaluate(theta, at, s, J); });  // the theta-independent chunk sums, once
  for (auto _ : state) {
    arena.execute([&] { pass.evaluate(theta, at, s, J); });
    benchmark::DoNotOptimize(s.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_InterpolationPass)
    ->ArgsProduct({{2812000}, {0, 1, 2}, {1, 2}})
    ->UseRealTime()
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace

// The disturbance detector on a simulated walk (items: board samples).
void BM_GyroMagDetector(benchmark::State& state) {
  const auto dir = std::filesystem::temp_directory_path() / "navbench_bench_detector";
  navbench::bench::simulate_to_dir(navbench::bench::load_scenario("walk_magnetic_disturbances"), 1, dir);
  long samples = 0;
  for (auto _ : state) {
    auto detector = navbench::estimator::make_estimator("gyro-mag-consistency");
    const auto result = navbench::estimator::run_on_recording(*detector, navbench::bench::simulation_dirs(dir).recording);
    samples += result.log_report.samples;
    benchmark::DoNotOptimize(result.estimate.detections.data());
  }
  state.SetItemsProcessed(samples);
}
BENCHMARK(BM_GyroMagDetector)->Unit(benchmark::kMillisecond);

// The aided INS and its smoother over an hour of a 100 Hz board (issue 14: at most 2 s on
// one core). The recording is synthesised in counts, not simulated (an hour of physics would
// dwarf the estimator): the modern board on a cart that vibrates (so the rest detector does
// not take it for still: every epoch fuses the carrier constraints), the Earth's field turning
// slowly in the board's axes (the magnetometer update runs), and a GNSS fix every second.
// Items are samples; the time includes the smoother and both tracks' assembly.
void BM_EskfHour100Hz(benchmark::State& state) {
  using namespace navbench;
  const BoardDatasheet sheet = load_board_datasheet_by_name("modern-mems");
  SessionInfo session;
  session.board = sheet.name;
  session.carrier = Carrier::kWheeled;
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  session.duration_s = static_cast<double>(n) / sheet.sample_rate_hz;
  RandomStream rng(11, "bench.eskf");
  std::vector<LogSlot> slots(n);
  const double g_counts = sheet.accel.counts_per_unit, ut = sheet.mag.counts_per_unit;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / sheet.sample_rate_hz, vib = t > 2.0 ? 0.05 * std::sin(2 * 3.14159 * 7 * t) : 0.0;
    const double yaw = 1e-3 * t;
    auto& c = slots[k].sample.counts;
    const auto put = [&c](LogColumn col, double v) { c[static_cast<int>(col)] = static_cast<std::uint16_t>(std::lround(v)); };
    put(LogColumn::kAccelX, 32768 + vib * g_counts + rng.normal() * 4);
    put(LogColumn::kAccelY, 32768 + rng.normal() * 4);
    put(LogColumn::kAccelZ, 32768 + g_counts + rng.normal() * 4);
    for (LogColumn col : {LogColumn::kGyroX, LogColumn::kGyroY, LogColumn::kGyroZ}) put(col, 32768 + rng.normal() * 2);
    put(LogColumn::kMagX, 32768 + 21 * ut * std::cos(yaw) + rng.normal() * 20);
    put(LogColumn::kMagY, 32768 - 21 * ut * std::sin(yaw) + rng.normal() * 20);
    put(LogColumn::kMagZ, 32768 - 43 * ut + rng.normal() * 20);
    put(LogColumn::kTemperature, 20000);
    slots[k].valid = true;
  }
  for (auto _ : state) {
    auto eskf = estimator::make_estimator("eskf");
    eskf->start(sheet, session);
    eskf->feed_reference({0, Vec3::Zero(), 0.02});
    for (std::size_t k = 0; k < n; ++k) {
      eskf->feed_sample(slots[k]);
      if (k % 100 == 50) eskf->feed_gnss({from_seconds(static_cast<double>(k) / sheet.sample_rate_hz), Vec3::Zero(), 1.0, true, 0.0, 0.0});
    }
    const auto estimate = eskf->finish();
    benchmark::DoNotOptimize(estimate.smoothed->samples.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_EskfHour100Hz)->Arg(30000)->Arg(360000)->Unit(benchmark::kMillisecond)->Iterations(1);

BENCHMARK_MAIN();

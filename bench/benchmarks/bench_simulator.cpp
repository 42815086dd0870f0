// Simulated seconds per wall second for the walker, and the sensor model's samples per second.
#include <benchmark/benchmark.h>

#include "sensormodel/board_model.h"
#include "sensormodel/board_preset.h"
#include "sim/scenario.h"
#include "sim/simulate.h"

namespace {

void BM_WalkerPhysics(benchmark::State& state) {
  const auto scenario = navbench::sim::load_scenario("thesis_out_and_back");
  for (auto _ : state) {
    const auto truth = navbench::sim::simulate(scenario, 1);
    benchmark::DoNotOptimize(truth.samples.data());
  }
  // items = simulated seconds: items_per_second is "times real time"
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * scenario.duration_s));
}
BENCHMARK(BM_WalkerPhysics)->Unit(benchmark::kMillisecond);

// Arg 0: the seed's board; 1: modern-mems (every error term on, flicker from seven processes).
void BM_SensorModel(benchmark::State& state) {
  const auto scenario = navbench::sim::load_scenario("thesis_out_and_back");
  const auto truth = navbench::sim::simulate(scenario, 1);
  const auto preset = navbench::sensormodel::load_board_preset_by_name(state.range(0) == 0 ? "thesis2006" : "modern-mems");
  std::size_t samples = 0;
  for (auto _ : state) {
    const auto rec = navbench::sensormodel::record(scenario, truth, preset, 1);
    samples += rec.samples.size();
    benchmark::DoNotOptimize(rec.samples.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(samples));
}
BENCHMARK(BM_SensorModel)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

// Peak memory and time of a 10.5-hour board log (2.8 M lines: the recording that exhausted
// the seed's MATLAB) read, interpolated by thesis-parallel-double and scored (issue 18:
// under 300 MB). Each measurement runs in a child process, so its peak resident size
// (getrusage of the child) is its own and not this program's high-water mark.
//
// The recording is the trolley's out-and-back (which ends where and as it began) simulated
// once and repeated 994 times: board log, truth and the duration stretched, reference points
// where the trolley's are, in every period (2983 of them). Arg: 0 read the log only; 1 read and estimate (the estimate's
// files written); 2 read, estimate and score against the truth; 3 the same with eskf and its
// smoother instead (issue 14: under 1 GB).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "bench/pipeline.h"
#include "bench/scenario.h"
#include "common/atomic_file.h"
#include "common/board_log.h"
#include "common/recording_io.h"
#include "common/truth_io.h"

namespace {

namespace fs = std::filesystem;
constexpr int kRepeats = 994;  // 994 x 38 s = 10.49 h, 2.81 M board samples

struct LongRecording {
  fs::path recording, answer;
  long lines = 0;
};

// Writes the stretched recording once per process.
const LongRecording& long_recording() {
  static const LongRecording made = [] {
    using namespace navbench;
    const fs::path root = fs::temp_directory_path() / "navbench_bench_long_log";
    const fs::path short_dir = root / "short";
    bench::Scenario scenario = bench::load_scenario("trolley_out_and_back");
    scenario.gnss.enabled = false;  // the seed's board: reference points only
    bench::simulate_to_dir(scenario, 1, short_dir);
    const auto dirs = bench::simulation_dirs(short_dir);
    LongRecording r{root / "recording", root / "answer", 0};
    fs::create_directories(r.recording);
    fs::create_directories(r.answer);

    const BoardLog log = read_board_log(dirs.recording / "board.log");
    SessionInfo session = read_session_info(dirs.recording / "recording.json");
    const double period_s = session.duration_s;
    {
      AtomicFileWriter out(r.recording / "board.log");
      for (int k = 0; k < kRepeats; ++k)
        for (const auto& slot : log.slots) {
          out.buffer() += format_board_line(slot.sample);
          out.flush_if_full();
          ++r.lines;
        }
      out.commit();
    }
    session.duration_s = period_s * kRepeats;
    write_session_info(r.recording / "recording.json", session);
    const auto points = read_reference_points(dirs.recording / "reference_points.csv");
    std::vector<ReferencePoint> every;  // the trolley's three points in every period
    for (int k = 0; k < kRepeats; ++k)
      for (std::size_t i = k == 0 ? 0 : 1; i < points.size(); ++i)
        every.push_back({points[i].t_ns + static_cast<TimeNs>(k) * from_seconds(period_s), points[i].p_n, points[i].sigma_m});
    write_reference_points(r.recording / "reference_points.csv", every);

    const Truth one = read_truth_csv(dirs.answer / "truth.csv");
    Truth truth = one;
    truth.samples.clear();
    truth.samples.reserve(one.samples.size() * kRepeats);
    for (int k = 0; k < kRepeats; ++k)
      for (std::size_t i = 0; i < one.samples.size(); ++i) {
        if (k > 0 && i == 0) continue;  // the last sample of the period before is this one
        TruthSample s = one.samples[i];
        s.t_ns += static_cast<TimeNs>(k) * from_seconds(period_s);
        s.distance_m += k * one.samples.back().distance_m;
        truth.samples.push_back(s);
      }
    truth.duration_s = session.duration_s;
    write_truth_csv(r.answer / "truth.csv", truth);
    std::ifstream meta_in(dirs.answer / "meta.json");
    auto meta = nlohmann::json::parse(meta_in);
    meta["duration_s"] = session.duration_s;
    meta["samples"] = r.lines;
    write_file_atomic(r.answer / "meta.json", meta.dump(2) + "\n");
    return r;
  }();
  return made;
}

// Runs one stage in a child; returns its peak resident size (MB), or -1 when it failed.
double child_peak_mb(int stage, const LongRecording& r) {
  const fs::path out = r.recording.parent_path() / "estimate";
  const pid_t pid = ::fork();
  if (pid == 0) {
    try {
      if (stage == 0) {
        const auto log = navbench::read_board_log(r.recording / "board.log");
        benchmark::DoNotOptimize(log.slots.data());
      } else {
        navbench::bench::estimate_dir(stage == 3 ? "eskf" : "thesis-parallel-double", r.recording, out);
        if (stage >= 2) benchmark::DoNotOptimize(navbench::bench::score_estimate(r.answer, out).data());
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench_long_log: %s\n", e.what());
      ::_exit(1);
    }
    ::_exit(0);
  }
  int status = 0;
  rusage usage{};
  ::wait4(pid, &status, 0, &usage);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1;
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

void BM_LongLog(benchmark::State& state) {
  const LongRecording& r = long_recording();
  double peak_mb = 0;
  for (auto _ : state) {
    peak_mb = child_peak_mb(static_cast<int>(state.range(0)), r);
    if (peak_mb < 0) state.SkipWithError("the child failed (see stderr)");
  }
  state.counters["peak_MB"] = peak_mb;
  state.counters["lines"] = static_cast<double>(r.lines);
  const char* labels[] = {"read", "read+estimate", "read+estimate+score", "read+eskf+smoother+score"};
  state.SetLabel(labels[state.range(0)]);
}
BENCHMARK(BM_LongLog)->DenseRange(0, 3)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();

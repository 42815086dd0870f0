#!/usr/bin/env bash
# The tests again under AddressSanitizer (with LeakSanitizer) and UndefinedBehaviorSanitizer,
# in their own build folder with Clang, then every libFuzzer target for a bounded time
# (issue 18). Part of `./navbench.sh test`, so CI runs it; NAVBENCH_SANITIZERS=0 skips it
# while iterating locally.
#   cmake/sanitized_tests.sh BUILD_DIR
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="$1"
jobs=$(nproc 2>/dev/null || echo 2)
fuzz_seconds="${NAVBENCH_FUZZ_SECONDS:-6}"  # per target: 8 targets, about a minute in all

# line tables only: stack traces keep file and line, and the build is a quarter faster than with -g
flags="-O1 -gline-tables-only -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=undefined"
CC=clang CXX=clang++ cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DNAVBENCH_BUILD_BENCHMARKS=OFF -DNAVBENCH_BUILD_FUZZERS=ON -DNAVBENCH_PRECOMPILED_HEADERS=ON -DNAVBENCH_UNITY_BUILD=ON >/dev/null
cmake --build "$build" -j "$jobs"

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$here/cmake/lsan.supp:print_suppressions=0"
# The long end-to-end tests (the whole standard suite, the report rendered in Chromium,
# three static hours for the Allan fit, the metamorphic turns, four shards, the aided INS
# through three outages, a two-hour solve) run the same code as the shorter tests on more
# data; under the sanitizers' 2-5x slowdown they would take most of CI's half hour, so they
# run only in the plain build above.
heavy="Gate.StandardSuiteHoldsTheProjectBaseline|Report.RendersInHeadlessChromiumWithEveryPlotDrawn"
heavy+="|Allan.RecoversTheModernPresetsNoiseFromThreeStaticHours|Metamorphic\.|Shards.FourShardsMerged"
heavy+="|EskfScenario.OutagesAreBridged|InterpolationSolver.ConvergesToTheTruthOnATwoHourRecording"
heavy+="|Platforms.FullStrapdownOfTheTruth"
# and the end-to-end runs of a second or more each (simulate, estimate, score through the
# command or the pipeline): the same code the short tests run, on more data. Issue 15's
# 2.5 ms physics step doubled their cost and CI passed 30 minutes; the sanitizers still see
# every reader and every estimator through the short tests and the fuzzers
heavy+="|Resume\.|EskfScenario\.|AttitudeOnSimulation\.|ThesisParallelDoubleScenario\.|ThesisInterpolationScenario\."
heavy+="|ExternalEstimator.ThePythonExampleIsScoredLikeABuiltIn|ExternalEstimator.ATrackThatCoversTooLittleIsAFailedRun"
heavy+="|Gate.DegradedEstimatorFailsTheCheckWithTheRegressionListed|Gate.FailuresAreCountedAndOneMoreIsARegression"
heavy+="|Pipeline.RunWritesTheSameResultsWithOneAndTwoThreads|Pipeline.FirstSeedRunsThoseSeedsAsTheyRunByHand|Realism\.|DisturbanceStudy.SweepsScoresAndNamesAWinner"
# and one that holds numbers to bench/baseline.json, which GCC's optimised build made: Clang's
# -O1 rounds differently, and the seed's trolley method moves by more than the gate's 10 %
heavy+="|Gate.CheckUsesTheBaselinesSeedCountAndRefusesAnother"
ctest --test-dir "$build" --output-on-failure -j "$jobs" -E "$heavy"

# Each fuzzer from its seeds (tests/fuzz/corpus/NAME, plus the shipped scenarios and boards)
# into a scratch corpus; a crash, leak, sanitizer report, an input slower than 10 s or one
# that needs over 2 GB fails.
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
for target in board_log nmea track truth recording scenario board_preset broad_import; do
  seeds=()
  [[ -d $here/tests/fuzz/corpus/$target ]] && seeds+=("$here/tests/fuzz/corpus/$target")
  [[ $target == scenario ]] && seeds+=("$here/scenarios")
  [[ $target == board_preset ]] && seeds+=("$here/sensormodel/boards")
  mkdir -p "$scratch/$target"
  echo "fuzzing $target for ${fuzz_seconds} s"
  (cd "$scratch" && "$build/tests/fuzz/fuzz_$target" -max_total_time="$fuzz_seconds" -timeout=10 -rss_limit_mb=2048 \
      -print_final_stats=1 "$scratch/$target" "${seeds[@]}" > "$scratch/$target.log" 2>&1) || {
    tail -60 "$scratch/$target.log"
    echo "fuzz_$target found a problem; the input that shows it is above (artifact in $scratch)" >&2
    trap - EXIT
    exit 1
  }
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$scratch/$target.log" | tr '\n' ' '
  echo
done

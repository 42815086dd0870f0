# libFuzzer targets for every reader of user files (issue 18). Built only with Clang and
# -DNAVBENCH_BUILD_FUZZERS=ON (the sanitizer build navbench.sh makes); each links the
# project with AddressSanitizer and UndefinedBehaviorSanitizer. Seed corpora: corpus/NAME/,
# plus the shipped scenarios and boards. cmake/run_fuzzers.sh runs each for a bounded time.
function(navbench_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE navbench_bench navbench_warnings)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

navbench_fuzzer(fuzz_board_log)
navbench_fuzzer(fuzz_nmea)
navbench_fuzzer(fuzz_track)
navbench_fuzzer(fuzz_truth)
navbench_fuzzer(fuzz_recording)
navbench_fuzzer(fuzz_scenario)
navbench_fuzzer(fuzz_board_preset)
navbench_fuzzer(fuzz_broad_import)
target_link_libraries(fuzz_broad_import PRIVATE HDF5::HDF5)

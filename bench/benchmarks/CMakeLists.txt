# Google Benchmark programs (built, not run by the tests).
add_executable(bench_simulator bench_simulator.cpp)
target_link_libraries(bench_simulator PRIVATE navbench_bench benchmark::benchmark navbench_warnings)
add_executable(bench_estimator bench_estimator.cpp)
target_link_libraries(bench_estimator PRIVATE navbench_bench benchmark::benchmark TBB::tbb navbench_warnings)
add_executable(bench_long_log bench_long_log.cpp)
target_link_libraries(bench_long_log PRIVATE navbench_bench benchmark::benchmark navbench_warnings)

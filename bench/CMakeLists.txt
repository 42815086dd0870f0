# navbench_bench: metrics, pipeline and suite runner; the navbench command; benchmarks.
add_library(navbench_bench
  allan.cpp
  scenario.cpp
  scenario_transform.cpp
  calibration_errors.cpp
  detection_metrics.cpp
  metrics.cpp
  track_scoring.cpp
  pipeline.cpp
  imu_pipeline.cpp
  scoreboard.cpp
  suite_runner.cpp
  progress_bar.cpp
  disturbance_study.cpp
  disturbance_study_report.cpp
  run_marker.cpp
  results_io.cpp
  interrupt.cpp
  external_estimator.cpp
  gate.cpp
  outputs.cpp
  report.cpp
  svg_plot.cpp
  html.cpp
  headline.cpp
  text_table.cpp
  compare.cpp
  realism.cpp
  realdata/broad_import.cpp
  realdata/xio_import.cpp
  realdata/orientation_metrics.cpp
  realdata/real_suite.cpp)
target_link_libraries(navbench_bench
  PUBLIC navbench_common navbench_recording navbench_truth navbench_sim navbench_sensormodel navbench_estimator Threads::Threads
  PRIVATE navbench_warnings TBB::tbb HDF5::HDF5)

add_executable(navbench
  cli/main.cpp
  cli/parse.cpp
  cli/cmd_simulate.cpp
  cli/cmd_estimate.cpp
  cli/cmd_score.cpp
  cli/cmd_run.cpp
  cli/cmd_list.cpp
  cli/cmd_interpolate.cpp
  cli/cmd_convert_wmm.cpp
  cli/cmd_plot.cpp
  cli/cmd_allan.cpp
  cli/cmd_calibrate.cpp
  cli/cmd_import.cpp
  cli/cmd_compare.cpp
  cli/cmd_realism.cpp
  cli/cmd_study_disturbance.cpp)
target_link_libraries(navbench PRIVATE navbench_bench CLI11::CLI11 navbench_warnings)

if(NAVBENCH_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
navbench_precompile(navbench_bench)

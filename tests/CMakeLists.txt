# googletest suites, mirroring the source folders.
include(GoogleTest)
function(navbench_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE navbench_bench GTest::gtest_main navbench_warnings)
  navbench_precompile(${name} <gtest/gtest.h>)
  target_compile_definitions(${name} PRIVATE
    NAVBENCH_CLI="$<TARGET_FILE:navbench>"
    NAVBENCH_SOURCE_DIR="${NAVBENCH_SOURCE_DIR}"
    NAVBENCH_BUILD_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

navbench_test(test_common
  common/board_log_test.cpp
  common/board_datasheet_test.cpp
  common/sample_clock_test.cpp
  common/csv_track_test.cpp
  common/earth_field_test.cpp
  common/gnss_test.cpp
  common/random_stream_test.cpp
  common/yaml_options_test.cpp)
navbench_test(test_sim
  sim/path_test.cpp
  sim/rk4_stepper_test.cpp
  sim/route_test.cpp
  sim/carrier_test.cpp
  sim/mujoco_model_test.cpp
  sim/gait_test.cpp
  sim/floor_surface_test.cpp)
navbench_test(test_sensormodel
  sensormodel/board_model_test.cpp
  sensormodel/gnss_receiver_test.cpp
  sensormodel/triad_test.cpp
  sensormodel/magnetic_disturbance_test.cpp
  sensormodel/magnetic_environment_test.cpp)
navbench_test(test_estimator
  estimator/block_average_test.cpp
  estimator/parallel_double_test.cpp
  estimator/thesis_parallel_double_scenario_test.cpp
  estimator/gyro_mag_detector_test.cpp
  estimator/disturbance/disturbance_tests_test.cpp
  estimator/static_calibration_test.cpp
  estimator/magnetometer_angles_test.cpp
  estimator/interpolation_pass_test.cpp
  estimator/interpolation_solver_test.cpp
  estimator/mag_calibration_test.cpp
  estimator/thesis_interpolation_scenario_test.cpp
  estimator/estimate_io_test.cpp
  estimator/attitude/attitude_core_test.cpp
  estimator/attitude/madgwick_reference_test.cpp
  estimator/ins/fusion_jacobian_test.cpp
  estimator/ins/climb_fusion_test.cpp
  estimator/ins/step_fusion_test.cpp
  estimator/ins/stride_fusion_test.cpp
  estimator/ins/motion_detectors_test.cpp
  estimator/ins/wheeled_stop_test.cpp
  estimator/ins/strapdown_test.cpp
  estimator/ins/rts_smoother_test.cpp
  estimator/zupt/zupt_ins_test.cpp
  estimator/ins/eskf_start_test.cpp
  estimator/ins/eskf_scenario_test.cpp
  estimator/ins/carried_calibration_test.cpp)
target_link_libraries(test_estimator PRIVATE TBB::tbb)  # the pass's tests pick the thread count
navbench_test(test_bench
  bench/cli_test.cpp
  bench/metrics_test.cpp
  bench/pipeline_test.cpp
  bench/imu_pipeline_test.cpp
  bench/gate_test.cpp
  bench/external_test.cpp
  bench/shard_test.cpp
  bench/resume_test.cpp
  bench/report_test.cpp
  bench/realism_test.cpp
  bench/detection_metrics_test.cpp
  bench/disturbance_study_test.cpp
  bench/allan_test.cpp
  bench/metamorphic_test.cpp
  bench/docs_test.cpp
  bench/scenario_test.cpp
  bench/calibration_errors_test.cpp
  bench/compare_test.cpp
  bench/run_marker_test.cpp
  bench/install_test.cpp
  bench/realdata/orientation_metrics_test.cpp
  bench/realdata/real_data_test.cpp
  bench/realdata/attitude_on_simulation_test.cpp)
target_link_libraries(test_bench PRIVATE HDF5::HDF5)  # the importer test writes a broken file
add_dependencies(test_bench navbench)

# The layer rules (cmake/NavbenchLayers.cmake): a probe estimator that reaches the truth
# library through a helper fails to configure; a clean one configures; no estimator source
# includes a truth, sim, sensormodel or bench header.
add_test(NAME Layers.EstimatorReachingTruthFailsToConfigure
  COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/layers -B ${CMAKE_CURRENT_BINARY_DIR}/layers_leak
          -DNAVBENCH_SOURCE_DIR=${NAVBENCH_SOURCE_DIR} -DPROBE_LEAK=ON)
set_tests_properties(Layers.EstimatorReachingTruthFailsToConfigure PROPERTIES
  PASS_REGULAR_EXPRESSION "layer rule broken: navbench_estimator links navbench_truth")
add_test(NAME Layers.CleanEstimatorConfigures
  COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/layers -B ${CMAKE_CURRENT_BINARY_DIR}/layers_clean
          -DNAVBENCH_SOURCE_DIR=${NAVBENCH_SOURCE_DIR} -DPROBE_LEAK=OFF)
add_test(NAME Layers.EstimatorSourcesIncludeNoTruthHeader
  COMMAND ${CMAKE_COMMAND} -DNAVBENCH_SOURCE_DIR=${NAVBENCH_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_includes.cmake)

if(NAVBENCH_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

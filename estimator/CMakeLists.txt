# navbench_estimator: reads recordings (never truth) and estimates tracks and calibration.
add_library(navbench_estimator
  attitude_filter.cpp
  block_average.cpp
  board_readings.cpp
  interpolation_pass.cpp
  interpolation_solver.cpp
  thesis_interpolation.cpp
  gyro_mag_detector.cpp
  magnetometer_angles.cpp
  mag_calibration.cpp
  parallel_double_solver.cpp
  recording_driver.cpp
  start_frame.cpp
  estimate_io.cpp
  static_calibration.cpp
  registry.cpp
  thesis_parallel_double.cpp
  attitude/attitude_core.cpp
  attitude/gyro_bias_estimator.cpp
  attitude/madgwick_reference.cpp
  attitude/magnetic_reference.cpp
  imu_registry.cpp
  attitude/rest_detector.cpp
  zupt/stance_detector.cpp
  zupt/zupt_ins.cpp)
target_link_libraries(navbench_estimator
  PUBLIC navbench_common navbench_recording
  PRIVATE navbench_warnings TBB::tbb)

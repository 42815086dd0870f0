# The plain data that the three layers exchange, as three libraries so that the answer key
# stays out of the estimators' reach:
#   navbench_common     utilities every layer uses (errors, CSV, atomic files, options from
#                       YAML, named random streams, the datasheet, normal gravity, data paths)
#   navbench_recording  what a user has: board log, recording.json, reference points, NMEA,
#                       estimate tracks (read and written by estimators and the bench)
#   navbench_truth      ground truth (truth.csv, truth.tum): sim/, sensormodel/ and bench/ only;
#                       navbench_check_no_truth() fails the configure step if an estimator
#                       target reaches it.
add_library(navbench_common
  atomic_file.cpp
  csv.cpp
  random_stream.cpp
  sample_clock.cpp
  board_datasheet.cpp
  yaml_options.cpp
  data_paths.cpp
  normal_gravity.cpp
  earth_field.cpp
  json_file.cpp)
target_include_directories(navbench_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(navbench_common
  PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json fmt::fmt
  PRIVATE PkgConfig::GeographicLib navbench_warnings)
target_compile_definitions(navbench_common PRIVATE NAVBENCH_SOURCE_DIR="${NAVBENCH_SOURCE_DIR}")

add_library(navbench_recording
  board_log.cpp
  gnss.cpp
  recording_io.cpp
  imu_io.cpp
  track_io.cpp)
target_link_libraries(navbench_recording
  PUBLIC navbench_common
  PRIVATE PkgConfig::GeographicLib navbench_warnings)

add_library(navbench_truth
  truth.cpp
  truth_io.cpp
  orientation_truth_io.cpp)
target_link_libraries(navbench_truth
  PUBLIC navbench_common
  PRIVATE navbench_warnings)

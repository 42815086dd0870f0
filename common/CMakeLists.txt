# navbench_common: the plain data that the three layers exchange (truth, recording, track),
# their file formats, and small utilities (errors, options from YAML, random streams).
add_library(navbench_common
  atomic_file.cpp
  board_log.cpp
  csv.cpp
  random_stream.cpp
  recording_io.cpp
  track_io.cpp
  truth.cpp
  truth_io.cpp
  board_datasheet.cpp
  yaml_options.cpp
  data_paths.cpp
  gnss.cpp
  normal_gravity.cpp)
target_include_directories(navbench_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(navbench_common
  PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json fmt::fmt
  PRIVATE PkgConfig::GeographicLib navbench_warnings)
target_compile_definitions(navbench_common PRIVATE NAVBENCH_SOURCE_DIR="${NAVBENCH_SOURCE_DIR}")

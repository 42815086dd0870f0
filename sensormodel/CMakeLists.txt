# navbench_sensormodel: Truth -> board log in ADC counts, reference points, answer key.
add_library(navbench_sensormodel
  board_model.cpp
  board_preset.cpp
  gnss_receiver.cpp
  magnetic_disturbance.cpp
  magnetic_environment.cpp
  sensor_spec.cpp
  triad.cpp)
target_link_libraries(navbench_sensormodel
  PUBLIC navbench_common navbench_recording navbench_truth
  PRIVATE PkgConfig::GeographicLib navbench_warnings)

# navbench_sim: scenarios and MuJoCo-driven platforms -> Truth.
add_library(navbench_sim
  car.cpp
  carrier.cpp
  gait.cpp
  mujoco_model.cpp
  path.cpp
  pedestrian.cpp
  platform.cpp
  floor_surface.cpp
  platform_path.cpp
  rk4_stepper.cpp
  route.cpp
  physics_spec.cpp
  simulate.cpp
  trolley.cpp
  truth_recorder.cpp
  wander.cpp)
target_link_libraries(navbench_sim
  PUBLIC navbench_common navbench_truth mujoco::mujoco
  PRIVATE PkgConfig::GeographicLib navbench_warnings)

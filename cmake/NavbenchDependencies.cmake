# Dependencies, all from Debian packages (cmake/packages.txt).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# MuJoCo 2.2.2's config names /usr/include/libqhull_r (libqhull-dev) and needs OpenGL.
find_package(mujoco 2.2.2 REQUIRED CONFIG)
find_package(yaml-cpp REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED CONFIG)
find_package(fmt REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(TBB REQUIRED CONFIG)
find_package(Threads REQUIRED)
# GeographicLib 2.1.2 ships no CMake config, only a pkg-config file.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GeographicLib REQUIRED IMPORTED_TARGET geographiclib)
if(NAVBENCH_BUILD_TESTS)
  find_package(GTest REQUIRED CONFIG)
endif()
if(NAVBENCH_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED CONFIG)
endif()

# Where the source tree's data lives (scenarios, board presets, data/), for the built tools.
set(NAVBENCH_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
# BROAD's trials are HDF5 files (libhdf5-dev; the C++ API reads them).
find_package(HDF5 REQUIRED COMPONENTS CXX)

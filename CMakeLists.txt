cmake_minimum_required(VERSION 3.25)
project(navbench VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(NAVBENCH_WERROR "Treat compiler warnings as errors" ON)
option(NAVBENCH_BUILD_TESTS "Build the googletest suite" ON)
option(NAVBENCH_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(NavbenchWarnings)
include(NavbenchDependencies)

add_subdirectory(common)
add_subdirectory(sim)
add_subdirectory(sensormodel)
add_subdirectory(estimator)
add_subdirectory(bench)

if(NAVBENCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

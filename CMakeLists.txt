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
include(NavbenchLayers)

add_subdirectory(common)
add_subdirectory(sim)
add_subdirectory(sensormodel)
add_subdirectory(estimator)
add_subdirectory(bench)
navbench_check_layers()

# cmake --install build --prefix P: P/bin/navbench and its data in P/share/navbench (found from
# there, common/data_paths.h); cpack -G DEB (in build/) builds a Debian package of the same.
install(TARGETS navbench RUNTIME DESTINATION bin)
install(DIRECTORY scenarios data DESTINATION share/navbench)
install(DIRECTORY sensormodel/boards DESTINATION share/navbench/sensormodel)
install(FILES sim/models/walker.xml DESTINATION share/navbench/sim/models)
install(FILES bench/baseline.json DESTINATION share/navbench/bench)
set(CPACK_PACKAGE_NAME navbench)
set(CPACK_PACKAGE_CONTACT "navbench developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Simulation and validation bench for inertial navigation with low-cost boards")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_GENERATOR DEB)
include(CPack)

if(NAVBENCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

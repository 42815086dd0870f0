# Unity builds: each target's sources compiled 16 to a translation unit, so the heavy headers
# (Eigen, fmt, nlohmann::json, yaml-cpp, googletest) are parsed and their templates
# instantiated once per batch instead of once per file. Off by default for a plain cmake
# configure (an edit then recompiles one file, not its batch); navbench.sh (the README's
# commands, CI) and the sanitized pass turn it on. Measured on two cores, 2026-12-21, both
# with precompiled headers, one after the other: the Release build of everything 10 min 18 s
# without, 5 min 53 s with. It needs file-local names to be unique within a target: two files'
# anonymous-namespace helpers of the same name collide in one batch (the compiler says which),
# and the cure is one shared helper or a name that says what the file's own one is.
option(NAVBENCH_UNITY_BUILD "Compile each target's sources in batches of 16 files" OFF)
if(NAVBENCH_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 16)
endif()

# Precompiled headers: Eigen, fmt, nlohmann::json, yaml-cpp and the standard containers make
# up most of every translation unit's compile time, and each target compiles them once into
# its own header instead of once per file. Off by default for a plain cmake configure;
# navbench.sh (the README's commands, CI) and the sanitized pass turn it on. Measured on two
# cores, 2026-12-20: the Release build of everything 8 min 46 s with it (about 10-11 min
# without, earlier sessions), the sanitized build 9 min 38 s; the results are the same to the
# byte (a run of two scenarios x two seeds, results.json and board.log compared).
option(NAVBENCH_PRECOMPILED_HEADERS "Precompile the heavy third-party headers once per target" OFF)

function(navbench_precompile target)
  if(NOT NAVBENCH_PRECOMPILED_HEADERS)
    return()
  endif()
  target_precompile_headers(${target} PRIVATE
    <algorithm> <cmath> <filesystem> <map> <memory> <optional> <string> <vector>
    <Eigen/Core> <Eigen/Geometry> <fmt/format.h> <nlohmann/json.hpp> <yaml-cpp/yaml.h> ${ARGN})
endfunction()

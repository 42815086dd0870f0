# cmake -DNAVBENCH_SOURCE_DIR=... -P check_includes.cmake: no estimator source includes a
# truth, simulator, sensor-model or bench header (the link check catches calls; this catches
# a header-only use of the answer key's types).
file(GLOB_RECURSE sources "${NAVBENCH_SOURCE_DIR}/estimator/*.h" "${NAVBENCH_SOURCE_DIR}/estimator/*.cpp")
set(broken "")
foreach(file IN LISTS sources)
  file(STRINGS "${file}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"(common/truth|sim/|sensormodel/|bench/)")
  foreach(line IN LISTS lines)
    list(APPEND broken "${file}: ${line}")
  endforeach()
endforeach()
if(broken)
  list(JOIN broken "\n" text)
  message(FATAL_ERROR "estimator sources include headers beyond the recording:\n${text}")
endif()
message(STATUS "estimator includes: recording and common headers only")

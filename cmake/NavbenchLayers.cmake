# Layer rules checked when the project is configured: an estimator sees only what a real
# user has, so no estimator target may reach the truth library (ground truth and the answer
# key), the simulator or the sensor model, directly or through another library; and the
# sensor model must not reach the simulator (it turns plain Truth into counts).

# Every target that `target` links, directly or through the libraries it links (their
# PUBLIC and INTERFACE dependencies), into `out_var`.
function(navbench_link_closure target out_var)
  set(seen "")
  set(todo "${target}")
  while(todo)
    list(POP_FRONT todo current)
    if(current IN_LIST seen OR NOT TARGET "${current}")
      continue()
    endif()
    list(APPEND seen "${current}")
    get_target_property(type "${current}" TYPE)
    set(deps "")
    if(NOT type STREQUAL "INTERFACE_LIBRARY")
      get_target_property(direct "${current}" LINK_LIBRARIES)
      if(direct)
        list(APPEND deps ${direct})
      endif()
    endif()
    get_target_property(interface "${current}" INTERFACE_LINK_LIBRARIES)
    if(interface)
      list(APPEND deps ${interface})
    endif()
    foreach(dep IN LISTS deps)
      # $<LINK_ONLY:x> from PRIVATE dependencies of static libraries
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" dep "${dep}")
      list(APPEND todo "${dep}")
    endforeach()
  endwhile()
  list(REMOVE_ITEM seen "${target}")
  set(${out_var} "${seen}" PARENT_SCOPE)
endfunction()

# Fails the configure step when `target` reaches any of the FORBIDDEN targets.
function(navbench_forbid_links target)
  cmake_parse_arguments(ARG "" "" "FORBIDDEN" ${ARGN})
  navbench_link_closure("${target}" closure)
  foreach(bad IN LISTS ARG_FORBIDDEN)
    if(bad IN_LIST closure)
      message(FATAL_ERROR "layer rule broken: ${target} links ${bad} (directly or through another library); "
                          "estimators read recordings only, and the sensor model reads plain Truth")
    endif()
  endforeach()
endfunction()

function(navbench_check_layers)
  navbench_forbid_links(navbench_estimator FORBIDDEN navbench_truth navbench_sim navbench_sensormodel mujoco::mujoco)
  navbench_forbid_links(navbench_sensormodel FORBIDDEN navbench_sim mujoco::mujoco)
endfunction()

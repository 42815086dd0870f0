# Warnings for navbench's own targets (dependencies are included as SYSTEM headers).
# No -Wnull-dereference: at -O2 it reports false positives inside nlohmann::json.
add_library(navbench_warnings INTERFACE)
target_compile_options(navbench_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Woverloaded-virtual
  -Wcast-align -Wdouble-promotion -Wimplicit-fallthrough
  $<$<BOOL:${NAVBENCH_WERROR}>:-Werror>)

// The scenario loader (every settings block: physics, platform, sensors, user facts, expect).
#include "bench/scenario.h"
#include "tests/fuzz/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)navbench::bench::load_scenario_file(navbench::fuzz::input_file(data, size, "scenario.yaml"));
  } catch (const std::exception&) {
  }
  return 0;
}

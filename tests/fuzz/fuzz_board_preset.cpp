// The board loader (datasheets, error terms, recorder).
#include "sensormodel/board_preset.h"
#include "tests/fuzz/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)navbench::sensormodel::load_board_preset(navbench::fuzz::input_file(data, size, "board.yaml"));
  } catch (const std::exception&) {
  }
  return 0;
}

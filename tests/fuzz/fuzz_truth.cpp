// The answer key's truth.csv.
#include "common/truth_io.h"
#include "tests/fuzz/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)navbench::read_truth_csv(navbench::fuzz::input_file(data, size, "truth.csv"));
  } catch (const std::exception&) {
  }
  return 0;
}

// The NMEA reader: a damaged sentence is counted with its line, never a crash.
#include "common/gnss.h"
#include "tests/fuzz/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)navbench::read_nmea(navbench::fuzz::input_file(data, size, "gnss.nmea"));
  } catch (const std::exception&) {
  }
  return 0;
}

// An external estimator's track, as estimate.csv or estimate.tum (the first byte picks).
#include "common/track_io.h"
#include "tests/fuzz/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  try {
    const char* name = (data[0] & 1) ? "estimate.tum" : "estimate.csv";
    (void)navbench::read_track(navbench::fuzz::input_file(data + 1, size - 1, name));
  } catch (const std::exception&) {
  }
  return 0;
}

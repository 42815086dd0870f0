// What sits beside a board log: recording.json, reference_points.csv and imu.csv (the
// first byte picks the reader).
#include "common/imu_io.h"
#include "common/recording_io.h"
#include "tests/fuzz/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  try {
    switch (data[0] % 3) {
      case 0:
        (void)navbench::read_session_info(navbench::fuzz::input_file(data + 1, size - 1, "recording.json"));
        break;
      case 1:
        (void)navbench::read_reference_points(navbench::fuzz::input_file(data + 1, size - 1, "reference_points.csv"));
        break;
      default:
        (void)navbench::read_imu_csv(navbench::fuzz::input_file(data + 1, size - 1, "imu.csv"));
    }
  } catch (const std::exception&) {
  }
  return 0;
}

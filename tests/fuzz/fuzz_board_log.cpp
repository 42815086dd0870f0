// The board-log reader: damaged lines are counted and skipped, never a crash.
#include "common/board_log.h"
#include "tests/fuzz/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto log = navbench::read_board_log(navbench::fuzz::input_file(data, size, "board.log"));
    (void)navbench::describe_damage("board.log", log.report);
  } catch (const std::exception&) {
  }
  return 0;
}

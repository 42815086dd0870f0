// The log's one clock, and count_board_log_slots against the reader it must agree with.
#include <filesystem>
#include <fstream>
#include <random>

#include <unistd.h>

#include <gtest/gtest.h>

#include "common/board_log.h"
#include "common/error.h"
#include "common/sample_clock.h"

namespace navbench {
namespace {

TEST(SampleClock, SamplesSitInTheMiddleOfTheirIntervals) {
  const SampleClock clock(38.0, 2829);  // the seed's walk (BOARD.md sec 1)
  EXPECT_DOUBLE_EQ(clock.dt_s(), 38.0 / 2829);
  EXPECT_DOUBLE_EQ(clock.sample_time_s(0), 0.5 * 38.0 / 2829);
  EXPECT_EQ(clock.boundary_time_ns(2829), from_seconds(38.0));
  EXPECT_EQ(clock.samples_in(1.0), 74u);  // 74.447 Hz
  EXPECT_THROW(SampleClock(0.0, 10), InputError);
  EXPECT_THROW(SampleClock(10.0, 0), InputError);
  EXPECT_THROW(SampleClock(std::nan(""), 10), InputError);
}

std::size_t reader_slots(const std::filesystem::path& path) {
  BoardLogReader reader(path);
  std::size_t n = 0;
  while (reader.next()) ++n;
  return n;
}

// Random logs: good lines, damaged lines, empty lines, LF or CR LF, with and without a final
// line end, and tiny files; the count always equals what the reader delivers.
TEST(SampleClock, SlotCountAgreesWithTheReaderOnRandomLogs) {
  std::mt19937 rng(7);
  const auto path = std::filesystem::temp_directory_path() / ("navbench_slot_count_" + std::to_string(::getpid()) + ".log");
  for (int trial = 0; trial < 200; ++trial) {
    std::string text;
    const int lines = static_cast<int>(rng() % 12);
    for (int i = 0; i < lines; ++i) {
      switch (rng() % 4) {
        case 0: text += "7F5,800,801,7FF,7F0,800,800,224,269,5F9,58A,5D9"; break;
        case 1: text += "7F5,800,GG"; break;
        case 2: break;  // an empty line
        default: text += "933,7F5,800,801,7FF,7F0,800,800,224,269,5F9,58A";
      }
      if (i + 1 < lines || rng() % 2) text += rng() % 2 ? "\r\n" : "\n";
    }
    std::ofstream(path, std::ios::binary) << text;
    EXPECT_EQ(count_board_log_slots(path), reader_slots(path)) << "log: [" << text << "]";
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace navbench

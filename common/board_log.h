#pragma once
// The seed's board log (BOARD.md sec 1, Listing 5.1): one sample per line, 12 comma-separated
// upper-case hexadecimal ADC codes without prefix or padding, lines ending in CR LF, no
// timestamps. The recorder cuts the first and the last line, so readers drop both; a line
// with missing or garbled values is counted, reported with its line number and skipped
// (its time slot is kept, so the time base of the rest stays right).
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/recording.h"

namespace navbench {

// "933,7F5,...,5D9\r\n"
std::string format_board_line(const BoardSample& sample);

// Parses one line (without its line ending) of a board whose ADC has `bits` bits (the
// seed's: 12; a 16-bit digital board writes the same format with up to four digits).
// On failure returns nullopt and sets `why`.
std::optional<BoardSample> parse_board_line(std::string_view line, std::string* why, int bits = 12);

struct LogDamage {
  long line = 0;       // 1-based line number in the file
  std::string reason;  // names the field
};

struct BoardLogReport {
  long lines_read = 0;          // every line of the file, the dropped first and last included
  long samples = 0;             // valid samples delivered
  long damaged = 0;             // damaged lines (slots delivered with valid = false)
  std::vector<LogDamage> first_damages;  // the first kMaxListedDamages of them
  static constexpr std::size_t kMaxListedDamages = 20;
};

// One time slot of the log. Damaged lines keep their slot so that time stays right.
struct LogSlot {
  long line = 0;  // 1-based line number
  bool valid = false;
  BoardSample sample;
};

// The number of time slots BoardLogReader delivers for the file (every line but the cut
// first and last), counted without parsing: the recording driver needs N for the sample
// clock before it streams the log.
std::size_t count_board_log_slots(const std::filesystem::path& path);

// Streams a board log in bounded memory (one line of look-ahead to drop the last line).
class BoardLogReader {
 public:
  explicit BoardLogReader(const std::filesystem::path& path, int bits = 12);

  std::optional<LogSlot> next();
  const BoardLogReport& report() const { return report_; }
  const std::string& file() const { return file_; }
  // the bytes of the file read so far (line ends included), for progress reports
  std::uintmax_t bytes_read() const { return bytes_read_; }

 private:
  bool read_line(std::string& line);

  std::string file_;
  std::ifstream in_;
  std::string pending_;
  bool has_pending_ = false;
  long pending_line_ = 0;
  BoardLogReport report_;
  int bits_ = 12;
  std::uintmax_t bytes_read_ = 0;
};

// Whole-file convenience for tools and tests.
struct BoardLog {
  std::vector<LogSlot> slots;
  BoardLogReport report;
};
BoardLog read_board_log(const std::filesystem::path& path, int bits = 12);

// One line per damaged slot, e.g. "board.log:17: field 'gyro_z': 'G7' is not hexadecimal".
std::string describe_damage(const std::string& file, const BoardLogReport& report);

}  // namespace navbench

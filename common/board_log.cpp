#include "common/board_log.h"

#include <fmt/format.h>

#include "common/error.h"

namespace navbench {
namespace {

constexpr const char* kColumnNames[kLogColumns] = {
    "temperature", "accel_y", "accel_x", "accel_z", "gyro_y", "gyro_x",
    "gyro_z",      "gas_1",   "gas_2",   "mag_x",   "mag_z",  "mag_y"};

bool is_blank(char c) { return c == ' ' || c == '\t'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return s;
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

// A code of `bits` bits: hex digits without padding (Listing 5.1 has none).
std::optional<std::uint16_t> parse_code(std::string_view text, int column, int bits, std::string* why) {
  const std::string_view value = trim(text);
  const char* name = kColumnNames[column];
  if (value.empty()) {
    *why = fmt::format("field '{}' (column {}): value missing", name, column + 1);
    return std::nullopt;
  }
  unsigned code = 0;
  for (char c : value) {
    const int digit = hex_digit(c);
    if (digit < 0) {
      *why = fmt::format("field '{}' (column {}): '{}' is not hexadecimal", name, column + 1, printable_excerpt(value));
      return std::nullopt;
    }
    code = code * 16 + static_cast<unsigned>(digit);
    if (code > (1u << bits) - 1) {
      *why = fmt::format("field '{}' (column {}): '{}' exceeds the {}-bit range", name, column + 1, printable_excerpt(value), bits);
      return std::nullopt;
    }
  }
  return static_cast<std::uint16_t>(code);
}

}  // namespace

const char* log_column_name(int column) { return kColumnNames[column]; }

std::string format_board_line(const BoardSample& sample) {
  std::string line;
  line.reserve(48);
  for (int c = 0; c < kLogColumns; ++c) {
    if (c > 0) line += ',';
    line += fmt::format("{:X}", sample.counts[c]);
  }
  line += "\r\n";
  return line;
}

std::optional<BoardSample> parse_board_line(std::string_view line, std::string* why, int bits) {
  BoardSample sample;
  int column = 0;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::string_view field =
        line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    if (column >= kLogColumns) {
      *why = fmt::format("expected {} values, found more", kLogColumns);
      return std::nullopt;
    }
    const auto code = parse_code(field, column, bits, why);
    if (!code) return std::nullopt;
    sample.counts[column++] = *code;
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (column != kLogColumns) {
    *why = fmt::format("expected {} values, found {} (next missing: '{}')", kLogColumns, column,
                       kColumnNames[column]);
    return std::nullopt;
  }
  return sample;
}

std::size_t count_board_log_slots(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), 0, "", "cannot open board log");
  // lines as std::getline counts them: every '\n', and bytes after the last one
  std::size_t lines = 0;
  char last = '\n';
  std::vector<char> buffer(1 << 16);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const auto n = static_cast<std::size_t>(in.gcount());
    for (std::size_t i = 0; i < n; ++i) lines += buffer[i] == '\n';
    if (n > 0) last = buffer[n - 1];
  }
  if (last != '\n') ++lines;
  return lines >= 2 ? lines - 2 : 0;
}

BoardLogReader::BoardLogReader(const std::filesystem::path& path, int bits)
    : file_(path.string()), in_(path, std::ios::binary), bits_(bits) {
  if (!in_) throw InputError(file_, 0, "", "cannot open board log");
  // The recorder cuts the first line: read it and drop it.
  std::string first;
  if (read_line(first)) {
    has_pending_ = read_line(pending_);
    pending_line_ = report_.lines_read;
  }
}

bool BoardLogReader::read_line(std::string& line) {
  if (!std::getline(in_, line)) return false;
  bytes_read_ += line.size() + (in_.eof() ? 0 : 1);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  ++report_.lines_read;
  return true;
}

std::optional<LogSlot> BoardLogReader::next() {
  if (!has_pending_) return std::nullopt;
  std::string following;
  if (!read_line(following)) return std::nullopt;  // the pending line is the last: dropped
  LogSlot slot;
  slot.line = pending_line_;
  std::string why;
  if (auto sample = parse_board_line(pending_, &why, bits_)) {
    slot.valid = true;
    slot.sample = *sample;
    ++report_.samples;
  } else {
    ++report_.damaged;
    if (report_.first_damages.size() < BoardLogReport::kMaxListedDamages)
      report_.first_damages.push_back({slot.line, why});
  }
  pending_ = std::move(following);
  pending_line_ = report_.lines_read;
  return slot;
}

BoardLog read_board_log(const std::filesystem::path& path, int bits) {
  BoardLogReader reader(path, bits);
  BoardLog log;
  while (auto slot = reader.next()) log.slots.push_back(*slot);
  log.report = reader.report();
  return log;
}

std::string describe_damage(const std::string& file, const BoardLogReport& report) {
  std::string text;
  for (const auto& d : report.first_damages) text += fmt::format("{}:{}: {}\n", file, d.line, d.reason);
  if (report.damaged > static_cast<long>(report.first_damages.size()))
    text += fmt::format("{}: ... and {} more damaged lines\n", file,
                        report.damaged - static_cast<long>(report.first_damages.size()));
  return text;
}

}  // namespace navbench

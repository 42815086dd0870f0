#include "common/csv.h"

#include <algorithm>
#include <charconv>
#include <fstream>

#include <fmt/format.h>

#include "common/error.h"

namespace navbench {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    std::string cell = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    while (!cell.empty() && (cell.back() == ' ' || cell.back() == '\r')) cell.pop_back();
    while (!cell.empty() && cell.front() == ' ') cell.erase(cell.begin());
    cells.push_back(std::move(cell));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return cells;
}

int column_in(const std::vector<std::string>& header, const std::string& file, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) throw InputError(file, 1, name, "column missing from the header");
  return static_cast<int>(it - header.begin());
}

}  // namespace

int CsvTable::column(const std::string& name) const { return column_in(header, file, name); }

bool CsvTable::has_column(const std::string& name) const {
  return std::find(header.begin(), header.end(), name) != header.end();
}

CsvRowReader::CsvRowReader(const std::filesystem::path& path) : in_(path, std::ios::binary), file_(path.string()) {
  if (!in_) throw InputError(file_, 0, "", "cannot open");
  if (!next_line()) throw InputError(file_, 0, "", "empty file (no header)");
  header_ = split(line_);
}

int CsvRowReader::column(const std::string& name) const { return column_in(header_, file_, name); }

bool CsvRowReader::has_column(const std::string& name) const {
  return std::find(header_.begin(), header_.end(), name) != header_.end();
}

// The next line that is neither empty nor a comment, without its CR (as for_each_data_line).
bool CsvRowReader::next_line() {
  while (std::getline(in_, line_)) {
    ++line_no_;
    if (!line_.empty() && line_.back() == '\r') line_.pop_back();
    if (!line_.empty() && line_.front() != '#') return true;
  }
  return false;
}

bool CsvRowReader::next(std::vector<double>& row, long& line) {
  if (!next_line()) return false;
  const auto cells = split(line_);
  if (cells.size() != header_.size())
    throw InputError(file_, line_no_, "", fmt::format("expected {} values, found {}", header_.size(), cells.size()));
  row.resize(cells.size());
  for (std::size_t c = 0; c < cells.size(); ++c) row[c] = parse_number(cells[c], file_, line_no_, header_[c]);
  line = line_no_;
  return true;
}

void for_each_data_line(std::istream& in, const std::function<void(long, const std::string&)>& fn) {
  std::string line;
  long line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line.front() == '#') continue;
    fn(line_no, line);
  }
}

double parse_number(const std::string& text, const std::string& file, long line, const std::string& field) {
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size())
    throw InputError(file, line, field, fmt::format("'{}' is not a number", printable_excerpt(text)));
  return value;
}

CsvTable read_csv(const std::filesystem::path& path) {
  CsvRowReader reader(path);
  CsvTable table;
  table.file = reader.file();
  table.header = reader.header();
  std::vector<double> row;
  for (long line = 0; reader.next(row, line);) {
    table.rows.push_back(row);
    table.row_lines.push_back(line);
  }
  return table;
}

std::string csv_number(double value) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return ec == std::errc() ? std::string(buffer, end) : std::string("nan");
}

void append_csv_number(std::string& out, double value) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (ec == std::errc())
    out.append(buffer, end);
  else
    out += "nan";
}

std::string csv_line(const std::vector<std::string>& cells) {
  std::string line;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i) line += ',';
    line += cells[i];
  }
  line += '\n';
  return line;
}

}  // namespace navbench

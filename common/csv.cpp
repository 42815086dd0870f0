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

}  // namespace

int CsvTable::column(const std::string& name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) throw InputError(file, 1, name, "column missing from the header");
  return static_cast<int>(it - header.begin());
}

bool CsvTable::has_column(const std::string& name) const {
  return std::find(header.begin(), header.end(), name) != header.end();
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
    throw InputError(file, line, field, fmt::format("'{}' is not a number", text));
  return value;
}

CsvTable read_csv(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  CsvTable table;
  table.file = path.string();
  if (!in) throw InputError(table.file, 0, "", "cannot open");
  for_each_data_line(in, [&](long line_no, const std::string& line) {
    auto cells = split(line);
    if (table.header.empty()) {
      table.header = std::move(cells);
      return;
    }
    if (cells.size() != table.header.size())
      throw InputError(table.file, line_no, "",
                       fmt::format("expected {} values, found {}", table.header.size(), cells.size()));
    std::vector<double> row(cells.size());
    for (std::size_t c = 0; c < cells.size(); ++c) row[c] = parse_number(cells[c], table.file, line_no, table.header[c]);
    table.rows.push_back(std::move(row));
    table.row_lines.push_back(line_no);
  });
  if (table.header.empty()) throw InputError(table.file, 0, "", "empty file (no header)");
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

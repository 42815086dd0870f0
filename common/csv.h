#pragma once
// Numeric CSV tables with a header row naming each column and its unit ("p_e_m").
// Lines starting with '#' are comments. Errors name the file, line and column.
#include <filesystem>
#include <functional>
#include <istream>
#include <string>
#include <vector>

namespace navbench {

struct CsvTable {
  std::string file;
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::vector<long> row_lines;  // 1-based file line of each row, for error messages

  // Index of a column; throws InputError naming the file and the missing column.
  int column(const std::string& name) const;
  bool has_column(const std::string& name) const;
};

CsvTable read_csv(const std::filesystem::path& path);

// Calls fn(line_number, line) for every line that is neither empty nor a '#' comment, with a
// trailing CR removed (CR LF and LF files read alike). Shared by the text readers.
void for_each_data_line(std::istream& in, const std::function<void(long, const std::string&)>& fn);

// The whole of `text` as a double; otherwise InputError naming file, line and field.
double parse_number(const std::string& text, const std::string& file, long line, const std::string& field);

// Shortest text that reads back to the same double ("%.17g" trimmed), so files round-trip.
// Appends csv_number(value) to out without a temporary string (for large files).
void append_csv_number(std::string& out, double value);
std::string csv_number(double value);

// Joins already formatted cells with commas and ends the line with '\n'.
std::string csv_line(const std::vector<std::string>& cells);

}  // namespace navbench

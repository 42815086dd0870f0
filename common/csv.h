#pragma once
// Numeric CSV tables with a header row naming each column and its unit ("p_e_m").
// Lines starting with '#' are comments. Errors name the file, line and column.
#include <filesystem>
#include <fstream>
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

// The same file read a row at a time, for files too long to hold as a table (a 10.5-hour
// truth.csv is 3.8 M rows: 1.5 GB as text, 0.8 GB as a table).
class CsvRowReader {
 public:
  explicit CsvRowReader(const std::filesystem::path& path);  // reads the header; errors name the file
  const std::string& file() const { return file_; }
  const std::vector<std::string>& header() const { return header_; }
  int column(const std::string& name) const;  // throws InputError naming the file and the column
  bool has_column(const std::string& name) const;
  // The next data row and its 1-based line; false after the last. A row with another number
  // of values than the header, or a cell that is not a number, is an InputError.
  bool next(std::vector<double>& row, long& line);

 private:
  bool next_line();
  std::ifstream in_;
  std::string file_, line_;
  std::vector<std::string> header_;
  long line_no_ = 0;
};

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

#include "bench/text_table.h"

#include <algorithm>

#include <fmt/format.h>

namespace navbench::bench {

std::string aligned_table(const std::vector<std::string>& header, const TextRows& rows) {
  std::vector<std::size_t> width(header.size());
  for (std::size_t c = 0; c < header.size(); ++c) {
    width[c] = header[c].size();
    for (const auto& r : rows) width[c] = std::max(width[c], c < r.size() ? r[c].size() : 0);
  }
  auto line = [&](const std::vector<std::string>& r) {
    std::string l;
    for (std::size_t c = 0; c < r.size(); ++c) l += fmt::format("{:<{}}", r[c], c < width.size() ? width[c] + 2 : 0);
    while (!l.empty() && l.back() == ' ') l.pop_back();
    return l + "\n";
  };
  std::string text = line(header);
  for (const auto& r : rows) text += line(r);
  return text;
}

std::string markdown_table(const std::vector<std::string>& header, const TextRows& rows, std::size_t text_columns) {
  std::string md = "|", rule = "|";
  for (std::size_t i = 0; i < header.size(); ++i) {
    md += " " + header[i] + " |";
    rule += i < text_columns ? "---|" : "---:|";
  }
  md += "\n" + rule + "\n";
  for (const auto& row : rows) {
    md += "|";
    for (const auto& cell : row) md += " " + cell + " |";
    md += "\n";
  }
  return md;
}

}  // namespace navbench::bench

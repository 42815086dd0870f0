#include "bench/html.h"

namespace navbench::bench {

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return out;
}

std::string html_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  std::string t = "<table><tr>";
  for (const auto& h : header) t += "<th>" + escape(h) + "</th>";
  t += "</tr>\n";
  for (const auto& row : rows) {
    t += "<tr>";
    for (std::size_t i = 0; i < row.size(); ++i) t += (i < 2 ? "<td>" : "<td class=\"n\">") + escape(row[i]) + "</td>";
    t += "</tr>\n";
  }
  return t + "</table>\n";
}

}  // namespace navbench::bench

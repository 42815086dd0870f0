#pragma once
// The few HTML pieces the reports share: text escaped for HTML, and a table whose first two
// columns are names and the rest numbers (right-aligned).
#include <string>
#include <vector>

namespace navbench::bench {

std::string escape(const std::string& text);
std::string html_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);

}  // namespace navbench::bench

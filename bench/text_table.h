#pragma once
// Tables as text: columns padded to their widest cell (a terminal), or Markdown.
#include <string>
#include <vector>

namespace navbench::bench {

using TextRows = std::vector<std::vector<std::string>>;

std::string aligned_table(const std::vector<std::string>& header, const TextRows& rows);
// The first text_columns columns left-aligned, the rest (numbers) right-aligned.
std::string markdown_table(const std::vector<std::string>& header, const TextRows& rows, std::size_t text_columns);

}  // namespace navbench::bench

#include <charconv>
#include <cstdint>

#include "bench/cli/commands.h"

namespace navbench::cli {

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!item.empty()) out.push_back(item);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

const CLI::Validator& seed_validator() {
  static const CLI::Validator validator(
      [](std::string& text) -> std::string {
        std::uint64_t value = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (text.empty() || ec != std::errc() || end != text.data() + text.size())
          return "a seed is a whole number from 0 to 18446744073709551615 in digits, got '" + text + "'";
        return {};
      },
      "SEED");
  return validator;
}

Vec3 parse_vec3(const std::string& text, const std::string& option) {
  const auto parts = split_list(text);
  if (parts.size() != 3) throw CLI::ValidationError(option, "expected X,Y,Z (three numbers), got '" + text + "'");
  Vec3 v;
  for (int i = 0; i < 3; ++i) {
    const std::string& p = parts[static_cast<std::size_t>(i)];
    const auto [end, ec] = std::from_chars(p.data(), p.data() + p.size(), v[i]);
    if (ec != std::errc() || end != p.data() + p.size())
      throw CLI::ValidationError(option, "'" + p + "' is not a number");
  }
  return v;
}

}  // namespace navbench::cli

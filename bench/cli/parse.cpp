#include <charconv>
#include <cmath>
#include <cstdint>
#include <map>
#include <mutex>

#include <fmt/format.h>

#include "bench/cli/commands.h"

namespace navbench::cli {

// "LAT,LON" in degrees, both numbers parsed whole and in range.
std::pair<double, double> parse_lat_lon(const std::string& text) {
  const auto comma = text.find(',');
  try {
    if (comma != std::string::npos) {
      std::size_t used_lat = 0, used_lon = 0;
      const std::string lat_text = text.substr(0, comma), lon_text = text.substr(comma + 1);
      const double lat = std::stod(lat_text, &used_lat), lon = std::stod(lon_text, &used_lon);
      if (used_lat == lat_text.size() && used_lon == lon_text.size() && std::abs(lat) <= 90.0 && std::abs(lon) <= 180.0)
        return {lat, lon};
    }
  } catch (const std::exception&) {
  }
  throw CLI::ValidationError("--move-to", "expected LAT,LON in degrees (|LAT| <= 90, |LON| <= 180), got '" + text + "'");
}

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

// CLI11's PositiveNumber and NonNegativeNumber let "nan" through (every comparison with NaN
// is false); these read the whole text as a finite number first.
const CLI::Validator& finite_number_at_least(double lowest, bool strict) {
  static std::map<std::pair<double, bool>, CLI::Validator> validators;
  static std::mutex mutex;
  const std::lock_guard lock(mutex);
  const auto key = std::make_pair(lowest, strict);
  if (!validators.count(key))
    validators.emplace(key, CLI::Validator(
                                [lowest, strict](std::string& text) -> std::string {
                                  double value = 0;
                                  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
                                  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
                                    return "expected a finite number, got '" + text + "'";
                                  if (strict ? !(value > lowest) : !(value >= lowest))
                                    return fmt::format("must be {} {}, got {}", strict ? ">" : ">=", lowest, text);
                                  return {};
                                },
                                "NUMBER"));
  return validators.at(key);
}

const CLI::Validator& positive_number() { return finite_number_at_least(0.0, true); }
const CLI::Validator& non_negative_number() { return finite_number_at_least(0.0, false); }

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

#pragma once
// Errors caused by bad input carry the file, line and field that caused them, so that the
// user can fix the input; they are reported, never turned into a crash or a wrong answer.
#include <stdexcept>
#include <string>
#include <string_view>

#include <fmt/format.h>

namespace navbench {

class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, long line, const std::string& field, const std::string& what)
      : std::runtime_error(format(file, line, field, what)) {}
  explicit InputError(const std::string& what) : std::runtime_error(what) {}

 private:
  static std::string format(const std::string& file, long line, const std::string& field,
                            const std::string& what) {
    std::string where = file;
    if (line > 0) where += fmt::format(":{}", line);
    if (!field.empty()) where += fmt::format(": field '{}'", field);
    return fmt::format("{}: {}", where, what);
  }
};

// Text from a bad input as it may be quoted in a message shown on a terminal: bytes that are
// not printable ASCII as \xHH, and at most 24 characters of it (a junk file's "field" can be
// a whole line of binary bytes, which would otherwise reach the terminal as control codes).
inline std::string printable_excerpt(std::string_view text) {
  constexpr std::size_t kShown = 24;
  std::string out;
  for (std::size_t i = 0; i < text.size() && i < kShown; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f)
      out += static_cast<char>(c);
    else
      out += fmt::format("\\x{:02X}", c);
  }
  if (text.size() > kShown) out += fmt::format("... ({} bytes)", text.size());
  return out;
}

// An estimator or solver that cannot give a meaningful answer says why instead.
class SolveError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace navbench

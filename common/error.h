#pragma once
// Errors caused by bad input carry the file, line and field that caused them, so that the
// user can fix the input; they are reported, never turned into a crash or a wrong answer.
#include <stdexcept>
#include <string>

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

// An estimator or solver that cannot give a meaningful answer says why instead.
class SolveError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace navbench

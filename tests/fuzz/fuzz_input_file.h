#pragma once
// libFuzzer targets read their input through the same file readers a user's file goes
// through: the bytes are written to a scratch file (one per process and extension) first.
// A reader may refuse the input with an exception (that is its job); a crash, a leak, a
// sanitizer report or a hang is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include <unistd.h>

namespace navbench::fuzz {

inline std::filesystem::path input_file(const std::uint8_t* data, std::size_t size, const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("navbench_fuzz_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  return path;
}

}  // namespace navbench::fuzz

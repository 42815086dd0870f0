#pragma once
// Helpers for tests that run the navbench command.
#include <array>
#include <cstdio>
#include <cstdlib>
#include <system_error>
#include <vector>
#include <filesystem>

#include <gtest/gtest.h>
#include <unistd.h>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace navbench::testing {

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

inline CommandResult run_navbench(const std::string& args) {
  const std::string command = std::string(NAVBENCH_CLI) + " " + args + " 2>&1";
  CommandResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return result;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe)) result.output += buffer.data();
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Directories made by fresh_dir in this process. They are removed at exit when every test
// in the process passed (a gate test leaves 3 GB, and repeated runs filled a 250 GB disk),
// and kept when one failed, for a look (NAVBENCH_KEEP_TEST_DIRS=1 keeps them always).
inline std::vector<std::filesystem::path>& made_test_dirs() {
  static std::vector<std::filesystem::path> dirs;
  return dirs;
}
inline void remove_made_test_dirs() {
  if (std::getenv("NAVBENCH_KEEP_TEST_DIRS") || !::testing::UnitTest::GetInstance()->Passed()) return;
  for (const auto& dir : made_test_dirs()) {
    std::error_code ignored;
    std::filesystem::remove_all(dir, ignored);
  }
}

// A new empty directory for this test. The running test's name and the process id are part
// of the path: ctest runs tests side by side, and several tests (or two checkouts' runs on
// one machine) would otherwise share a directory and delete each other's files.
inline std::filesystem::path fresh_dir(const std::string& name) {
  // the list first: statics and atexit handlers end in reverse order, so the list must be
  // constructed before the handler is registered to outlive it
  static const bool cleanup_registered = (made_test_dirs(), std::atexit(remove_made_test_dirs) == 0);
  (void)cleanup_registered;
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string test = info ? std::string(info->test_suite_name()) + "." + info->name() : "none";
  const auto dir = std::filesystem::temp_directory_path() /
                   ("navbench_test_" + std::to_string(::getpid()) + "_" + test + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  made_test_dirs().push_back(dir);
  return dir;
}

}  // namespace navbench::testing

// Data that is not the project's (../shared beside the clone): a test that reads it skips,
// naming what is missing, where it is absent (ctest lists it as skipped).
#define NAVBENCH_SKIP_WITHOUT(data_path) \
  if (!std::filesystem::exists(data_path)) GTEST_SKIP() << "no " << std::filesystem::path(data_path).string()

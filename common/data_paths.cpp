#include "common/data_paths.h"

#include <cstdlib>
#include <system_error>

namespace navbench {
namespace {

// An installed navbench (cmake --install, the Debian package) keeps its data in
// PREFIX/share/navbench beside PREFIX/bin/navbench.
std::filesystem::path installed_root() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  const auto share = exe.parent_path().parent_path() / "share" / "navbench";
  return std::filesystem::is_directory(share / "scenarios", ec) ? share : std::filesystem::path();
}

}  // namespace

std::filesystem::path project_root() {
  if (const char* root = std::getenv("NAVBENCH_ROOT"); root && *root) return root;
  static const std::filesystem::path installed = installed_root();
  if (!installed.empty()) return installed;
  return NAVBENCH_SOURCE_DIR;
}

std::filesystem::path scenarios_dir() { return project_root() / "scenarios"; }
std::filesystem::path boards_dir() { return project_root() / "sensormodel" / "boards"; }
std::filesystem::path data_dir() { return project_root() / "data"; }

}  // namespace navbench

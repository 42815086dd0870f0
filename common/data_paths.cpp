#include "common/data_paths.h"

#include <cstdlib>

namespace navbench {

std::filesystem::path project_root() {
  if (const char* root = std::getenv("NAVBENCH_ROOT"); root && *root) return root;
  return NAVBENCH_SOURCE_DIR;
}

std::filesystem::path scenarios_dir() { return project_root() / "scenarios"; }
std::filesystem::path boards_dir() { return project_root() / "sensormodel" / "boards"; }
std::filesystem::path data_dir() { return project_root() / "data"; }

}  // namespace navbench

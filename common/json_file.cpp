#include "common/json_file.h"

#include <fstream>

#include "common/error.h"

namespace navbench {

nlohmann::json read_json_file(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::ifstream in(path);
  if (!in) throw InputError(file, 0, "", "cannot open");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(file, 0, "", e.what());
  }
}

}  // namespace navbench

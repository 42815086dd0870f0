#include "common/yaml_options.h"

namespace navbench {

void throw_yaml_error(const std::string& file, const YAML::Node& node, const std::string& key,
                      const std::string& what) {
  const long line = node.IsDefined() && node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
  throw InputError(file, line, key, what);
}

YAML::Node load_yaml_file(const std::filesystem::path& path) {
  try {
    return YAML::LoadFile(path.string());
  } catch (const YAML::BadFile&) {
    throw InputError(path.string(), 0, "", "cannot open");
  } catch (const YAML::ParserException& e) {
    throw InputError(path.string(), e.mark.line + 1, "", e.msg);
  }
}

}  // namespace navbench

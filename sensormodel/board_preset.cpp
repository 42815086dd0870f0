#include "sensormodel/board_preset.h"

#include <algorithm>

#include "common/data_paths.h"
#include "common/yaml_options.h"

namespace navbench::sensormodel {

BoardPreset load_board_preset(const std::filesystem::path& path) {
  const YAML::Node root = load_yaml_file(path);
  BoardPreset preset;
  load_options(root, path.string(), "", preset);
  if (preset.name.empty()) preset.name = path.stem().string();
  preset.datasheet.name = preset.name;
  if (preset.errors.gas.mean_counts.size() != 2)
    throw InputError(path.string(), 0, "errors.gas.mean_counts", "needs 2 values");
  return preset;
}

BoardPreset load_board_preset_by_name(const std::string& name) { return load_board_preset(existing_board_preset_path(name)); }

std::vector<std::string> list_board_presets() {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(boards_dir()))
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace navbench::sensormodel

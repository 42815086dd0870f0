#include "common/board_datasheet.h"

#include <numbers>

#include "common/data_paths.h"
#include "common/yaml_options.h"

namespace navbench {

double BoardDatasheet::temperature_counts_to_degC(double counts) const {
  const double ratio = temperature.supply_V / temperature.reference_supply_V;
  const double v_out = counts * adc.volts_per_count() - temperature.ground_offset_V;
  return (v_out - ratio * temperature.offset_V) / (ratio * temperature.slope_V_per_degC);
}

double BoardDatasheet::degC_to_temperature_counts(double degC) const {
  const double ratio = temperature.supply_V / temperature.reference_supply_V;
  const double v_out = ratio * (temperature.offset_V + temperature.slope_V_per_degC * degC);
  return (v_out + temperature.ground_offset_V) / adc.volts_per_count();
}



std::filesystem::path board_preset_path(const std::string& name) {
  return boards_dir() / (name + ".yaml");
}

BoardDatasheet load_board_datasheet(const std::filesystem::path& preset_file) {
  const YAML::Node root = load_yaml_file(preset_file);
  BoardDatasheet sheet;
  if (!root["datasheet"]) throw InputError(preset_file.string(), 0, "datasheet", "section missing");
  load_options(root["datasheet"], preset_file.string(), "datasheet", sheet);
  sheet.name = root["name"] ? root["name"].as<std::string>() : preset_file.stem().string();
  return sheet;
}

std::filesystem::path existing_board_preset_path(const std::string& name) {
  const auto path = board_preset_path(name);
  if (!std::filesystem::exists(path)) throw InputError(fmt::format("unknown board preset '{}' (no {})", name, path.string()));
  return path;
}

BoardDatasheet load_board_datasheet_by_name(const std::string& name) { return load_board_datasheet(existing_board_preset_path(name)); }

}  // namespace navbench

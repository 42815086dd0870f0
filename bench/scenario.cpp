#include "bench/scenario.h"

#include <algorithm>

#include <fmt/format.h>

#include "common/data_paths.h"
#include "common/error.h"
#include "common/yaml_options.h"

namespace navbench::bench {
namespace {


// A file path (with an extension) as given; a name, also "study/NAME", under `dir`.
std::filesystem::path resolve(const std::string& name_or_file, const std::filesystem::path& dir) {
  const std::filesystem::path as_path(name_or_file);
  if (as_path.has_extension()) return as_path;
  return dir / (name_or_file + ".yaml");
}

struct SuiteSpec {
  std::string description;
  std::vector<std::string> scenarios;
  template <class V> void visit(V& v) {
    v("description", description, "what the suite is for");
    v("scenarios", scenarios, "scenario names");
  }
};

// What no single owner can check: the user's facts against the physics.
void validate_across_owners(const Scenario& s, const YAML::Node& root) {
  for (std::size_t i = 0; i < s.reference_points.size(); ++i)
    if (s.reference_points[i].t_s > s.duration_s)
      throw_yaml_error(s.file, root["reference_points"][i] ? root["reference_points"][i] : root, "reference_points",
                       "time after the end of the recording");
}

}  // namespace

Scenario load_scenario_file(const std::filesystem::path& path) {
  const YAML::Node root = load_yaml_file(path);
  // an empty file would simulate a minute of defaults, which nobody meant
  if (!root || root.IsNull() || (root.IsMap() && root.size() == 0))
    throw InputError(path.string(), 0, "", "the scenario file is empty (it states no path, duration or board; docs/scenarios.md)");
  Scenario spec;
  spec.name = path.stem().string();
  load_options(root, path.string(), "", spec);
  spec.file = path.string();
  sim::validate_physics(spec, root);
  sensormodel::validate_sensors(spec, root, spec.file);
  validate_across_owners(spec, root);
  return spec;
}

Scenario load_scenario(const std::string& name_or_file) {
  const auto path = resolve(name_or_file, scenarios_dir());
  if (!std::filesystem::exists(path)) {
    std::string known;
    for (const auto& n : list_scenarios()) known += (known.empty() ? "" : ", ") + n;
    throw InputError(fmt::format("unknown scenario '{}' (no {}; known: {})", name_or_file, path.string(), known));
  }
  return load_scenario_file(path);
}

std::vector<std::string> list_scenarios() {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(scenarios_dir()))
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<std::string> load_suite(const std::string& name_or_file) {
  const auto path = resolve(name_or_file, scenarios_dir() / "suites");
  if (!std::filesystem::exists(path)) throw InputError(fmt::format("unknown suite '{}' (no {})", name_or_file, path.string()));
  const YAML::Node root = load_yaml_file(path);
  SuiteSpec suite;
  load_options(root, path.string(), "", suite);
  if (suite.scenarios.empty()) throw InputError(path.string(), 0, "scenarios", "suite lists no scenarios");
  return suite.scenarios;
}

}  // namespace navbench::bench

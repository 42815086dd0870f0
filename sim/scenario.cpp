#include "sim/scenario.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "common/data_paths.h"
#include "common/error.h"
#include "common/yaml_options.h"

namespace navbench::sim {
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

void validate(const ScenarioSpec& s, const YAML::Node& root) {
  auto fail = [&](const char* key, const YAML::Node& node, const std::string& what) {
    throw_yaml_error(s.file, node ? node : root, key, what);
  };
  if (s.platform != "walker" && s.platform != "runner" && s.platform != "trolley" && s.platform != "car")
    fail("platform", root["platform"], "unknown platform '" + s.platform + "' (known: walker, runner, trolley, car)");
  if (s.integrator != "rk4" && s.integrator != "euler")
    fail("integrator", root["integrator"], "unknown integrator '" + s.integrator + "' (known: rk4, euler)");
  if (s.walker.hold != "flat" && s.walker.hold != "free" && s.walker.hold != "swing")
    fail("walker.hold", root["walker"]["hold"], "unknown hold '" + s.walker.hold + "' (known: flat, free, swing)");
  double previous = 0.0;
  for (std::size_t i = 0; i < s.path.legs.size(); ++i) {
    const Leg& leg = s.path.legs[i];
    const YAML::Node node = root["path"]["legs"][i];
    if (leg.depart_s < previous) fail("path.legs", node, "leg departs before the previous one arrives");
    if (leg.arrive_s <= leg.depart_s) fail("path.legs", node, "arrive_s must be after depart_s");
    if (leg.arrive_s - leg.depart_s < 2.0 * s.path.ramp_s)
      fail("path.legs", node, "leg shorter than two speed ramps (path.ramp_s)");
    if (leg.arrive_s > s.duration_s) fail("path.legs", node, "leg arrives after the end of the recording");
    if (!std::isnan(leg.yaw_deg) && leg.depart_s - previous < 0.5)
      fail("path.legs", node, "a leg that turns (yaw_deg) needs at least 0.5 s standing before it departs");
    previous = leg.arrive_s;
  }
  if (!s.path.route.shape.empty()) {
    const YAML::Node node = root["path"]["route"];
    if (!s.path.legs.empty()) fail("path.route", node, "give either legs or a route, not both");
    if (s.path.route.shape == "polygon" && root["path"]["yaw_deg"])
      fail("path.yaw_deg", root["path"]["yaw_deg"], "a polygon route starts along its first side: remove yaw_deg");
    double arrive_s = 0.0;
    try {
      arrive_s = Route(s.path.route, s.path.start, 0.0, s.path.ramp_s).arrive_s();
    } catch (const InputError& e) {
      fail("path.route", node, e.what());
    }
    if (arrive_s > s.duration_s)
      fail("path.route", node, fmt::format("the route takes until {:.1f} s, after the end of the recording ({} s)", arrive_s, s.duration_s));
  }
  for (std::size_t i = 1; i < s.ambient.size(); ++i)
    if (s.ambient[i].t_s <= s.ambient[i - 1].t_s) fail("ambient", root["ambient"][i], "times must increase");
  for (std::size_t i = 0; i < s.gnss.outages.size(); ++i)
    if (s.gnss.outages[i].end_s <= s.gnss.outages[i].start_s)
      fail("gnss.outages", root["gnss"]["outages"][i], "end_s must be after start_s");
  for (std::size_t i = 0; i < s.reference_points.size(); ++i)
    if (s.reference_points[i].t_s > s.duration_s)
      fail("reference_points", root["reference_points"][i], "time after the end of the recording");
}

}  // namespace

ScenarioSpec load_scenario_file(const std::filesystem::path& path) {
  const YAML::Node root = load_yaml_file(path);
  ScenarioSpec spec;
  spec.name = path.stem().string();
  load_options(root, path.string(), "", spec);
  spec.file = path.string();
  validate(spec, root);
  return spec;
}

ScenarioSpec load_scenario(const std::string& name_or_file) {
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

}  // namespace navbench::sim

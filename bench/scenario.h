#pragma once
// A scenario file (scenarios/NAME.yaml), read by one loader: its settings belong to their
// owners (physics and platform to sim/, board, GNSS, magnetic environment and recorder to
// sensormodel/, what the user knows to common/, the CI gate to bench/), and the file keeps
// them side by side at its top level. Every key is declared once in its owner's visit() with
// its unit; unknown keys are rejected with file and line.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/gate_spec.h"
#include "common/user_facts.h"
#include "sensormodel/sensor_spec.h"
#include "sim/physics_spec.h"

namespace navbench::bench {

struct Scenario : sim::PhysicsSpec, sensormodel::SensorSpec, UserFacts, GateSpec {
  std::string name;
  std::string description;
  std::uint64_t seed = 1;  // default seed (--seed overrides)

  const sim::PhysicsSpec& physics() const { return *this; }
  const sensormodel::SensorSpec& sensors() const { return *this; }
  const UserFacts& user() const { return *this; }
  const GateSpec& gate() const { return *this; }

  template <class V> void visit(V& v) {
    v("name", name, "scenario name");
    v("description", description, "what the scenario models");
    v("seed", seed, "default seed of every random stream");
    sim::PhysicsSpec::visit(v);
    sensormodel::SensorSpec::visit(v);
    UserFacts::visit(v);
    GateSpec::visit(v);
  }
};

// Loads a scenario by name (scenarios/NAME.yaml, also "study/NAME") or from a file path;
// validates it (each owner's checks, then those across owners).
Scenario load_scenario(const std::string& name_or_file);
Scenario load_scenario_file(const std::filesystem::path& path);
std::vector<std::string> list_scenarios();
// A suite: scenarios/suites/NAME.yaml (`scenarios: [a, b]`) or a file.
std::vector<std::string> load_suite(const std::string& name_or_file);

}  // namespace navbench::bench

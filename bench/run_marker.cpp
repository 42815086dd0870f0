#include "bench/run_marker.h"

#include <fstream>

#include <nlohmann/json.hpp>

#include "bench/results_io.h"
#include "common/atomic_file.h"
#include "common/error.h"

namespace navbench::bench {

std::filesystem::path run_marker_path(const std::filesystem::path& out) { return out / "run-incomplete.json"; }

void begin_run(const std::filesystem::path& out, const RunMarker& m) {
  nlohmann::ordered_json j = {
      {"note", "this run did not finish: `navbench run --resume " + out.string() + "` completes it"},
      {"cwd", m.cwd.string()},
      {"plan", plan_to_json(m.plan)},
      {"shard", {m.shard.first, m.shard.second}},
      {"check", m.check},
      {"update_baseline", m.update_baseline},
      {"baseline", m.baseline},
      {"real_data", m.real_data},
      {"disturbance_study", m.disturbance_study},
  };
  if (m.external) j["external"] = {{"name", m.external->name}, {"command", m.external->command}, {"timeout_s", m.external->timeout_s}};
  std::filesystem::create_directories(out);
  write_file_atomic(run_marker_path(out), j.dump(2) + "\n");  // first: the folder is marked before anything else goes
  for (const char* old : {"results.json", "scoreboard.md", "timing.json", "report.html"}) std::filesystem::remove(out / old);
}

void finish_run(const std::filesystem::path& out) { std::filesystem::remove(run_marker_path(out)); }

RunMarker read_run_marker(const std::filesystem::path& out) {
  const auto path = run_marker_path(out);
  std::ifstream in(path);
  if (!in) {
    if (std::filesystem::exists(out / "results.json"))
      throw InputError(out.string(), 0, "", "its run finished (results.json is there, no run-incomplete.json): nothing to resume");
    throw InputError(out.string(), 0, "", "holds no interrupted navbench run (no run-incomplete.json)");
  }
  RunMarker m;
  std::string field;
  try {
    const auto j = nlohmann::ordered_json::parse(in);
    auto at = [&](const char* key) -> const nlohmann::ordered_json& {
      field = key;
      return j.at(key);
    };
    m.cwd = at("cwd").get<std::string>();
    m.plan = plan_from_json(at("plan"));
    m.shard = {at("shard").at(0).get<int>(), at("shard").at(1).get<int>()};
    m.check = at("check").get<bool>();
    m.update_baseline = at("update_baseline").get<bool>();
    m.baseline = at("baseline").get<std::string>();
    m.real_data = at("real_data").get<std::string>();
    if (j.contains("disturbance_study")) m.disturbance_study = at("disturbance_study").get<std::string>();
    if (j.contains("external")) {
      const auto& e = at("external");
      m.external = ExternalEstimator{e.at("name").get<std::string>(), e.at("command").get<std::string>(), e.at("timeout_s").get<double>()};
    }
  } catch (const nlohmann::ordered_json::exception& e) {
    throw InputError(path.string(), 0, field, std::string("not a navbench run marker: ") + e.what());
  }
  return m;
}

}  // namespace navbench::bench

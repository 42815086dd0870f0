#include "bench/imu_pipeline.h"

#include <chrono>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "bench/pipeline.h"
#include "bench/stopwatch.h"
#include "common/error.h"
#include "common/imu_io.h"
#include "common/yaml_options.h"
#include "estimator/imu_registry.h"

namespace navbench::bench {

std::optional<std::filesystem::path> imu_recording_dir(const std::filesystem::path& dir) {
  for (const auto& d : {dir, dir / "recording"})
    if (std::filesystem::exists(d / "imu_session.json")) return d;
  return std::nullopt;
}

namespace {

void require_imu_estimator(const std::string& name, const std::filesystem::path& recording_dir) {
  std::string names;
  for (const auto& info : estimator::list_imu_estimators()) {
    if (info.name == name) return;
    names += (names.empty() ? "" : ", ") + info.name;
  }
  throw InputError(recording_dir.string(), 0, "estimator",
                   fmt::format("'{}' does not run on an imported SI recording (imu.csv); these do: {}", name, names));
}

}  // namespace

ImuEstimateResult estimate_imu_dir(const std::string& name, const std::filesystem::path& recording_dir,
                                   const std::filesystem::path& out_dir, const std::filesystem::path& options_file) {
  require_imu_estimator(name, recording_dir);
  YAML::Node options;
  if (!options_file.empty()) options = load_yaml_file(options_file);
  const auto estimator = estimator::make_imu_estimator(name, options, options_file.string());
  const ImuRecording recording = read_imu_recording(recording_dir);
  const auto start = std::chrono::steady_clock::now();
  const estimator::Estimate estimate = estimator::run_imu_estimator(*estimator, recording);
  ImuEstimateResult result;
  result.wall_s = seconds_since(start);
  result.samples = recording.samples.size();
  write_estimate(out_dir, estimate);
  return result;
}

}  // namespace navbench::bench

#pragma once
// `navbench estimate` on an imported SI recording (imu.csv and imu_session.json, written by
// `navbench import`): the estimators that read SI samples (estimator/imu_registry.h), not the
// board's counts.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

namespace navbench::bench {

// dir itself, or dir/recording (an import's trial folder), when it holds imu_session.json.
std::optional<std::filesystem::path> imu_recording_dir(const std::filesystem::path& dir);

struct ImuEstimateResult {
  std::size_t samples = 0;
  double wall_s = 0.0;
};

// Runs an SI-recording estimator on recording_dir and writes its estimate (write_estimate).
// An estimator of board logs, or an unknown name, is an error that lists the ones that run here.
ImuEstimateResult estimate_imu_dir(const std::string& estimator, const std::filesystem::path& recording_dir,
                                   const std::filesystem::path& out_dir, const std::filesystem::path& options_file = {});

}  // namespace navbench::bench

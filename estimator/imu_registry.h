#pragma once
// The estimators on SI recordings (imu.csv), by name:
//   madgwick-reference   Madgwick's release as BROAD's authors ran it (madgwick_reference.h)
//   madgwick-corrected   the same with the reference field as the paper has it
//   attitude-9d          navbench's attitude core with the magnetometer (attitude_core.h)
//   attitude-6d          the same without it: heading from the first sample, then the gyro
//   zupt-ins             foot-mounted INS with zero-velocity updates (zupt/zupt_ins.h)
// Each returns a causal track (orientation at every sample; positions from zupt-ins).
#include <memory>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "estimator/imu_estimator.h"

namespace navbench::estimator {

struct ImuEstimatorInfo {
  std::string name, description;
  bool needs_magnetometer = false;
};

std::vector<ImuEstimatorInfo> list_imu_estimators();
// options: a YAML mapping of the estimator's options (may be null); file names it in errors.
std::unique_ptr<ImuEstimator> make_imu_estimator(const std::string& name, const YAML::Node& options = {},
                                                         const std::string& file = "");

}  // namespace navbench::estimator

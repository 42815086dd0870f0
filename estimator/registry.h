#pragma once
// Estimators by name, for the command line and the suite runner.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "estimator/estimator.h"

namespace navbench::estimator {

struct EstimatorInfo {
  std::string name;
  std::string description;
};

std::vector<EstimatorInfo> list_estimators();
std::vector<std::string> default_estimators();

// Options come from an optional YAML mapping (unknown keys rejected); `file` names it in errors.
std::unique_ptr<Estimator> make_estimator(const std::string& name, const YAML::Node& options = {},
                                          const std::string& file = "");

}  // namespace navbench::estimator

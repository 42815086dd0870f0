#include "estimator/registry.h"

#include "common/error.h"
#include "common/yaml_options.h"
#include "estimator/thesis_parallel_double.h"

namespace navbench::estimator {

std::vector<EstimatorInfo> list_estimators() {
  return {{"thesis-parallel-double",
           "the seed's parallel-board double integration (eq 2.23) as linear least squares in (sigma, sigma*offset)"}};
}

std::vector<std::string> default_estimators() { return {"thesis-parallel-double"}; }

std::unique_ptr<Estimator> make_estimator(const std::string& name, const YAML::Node& options, const std::string& file) {
  if (name == "thesis-parallel-double") {
    ThesisParallelDoubleOptions opt;
    load_options(options, file, name, opt);
    return std::make_unique<ThesisParallelDouble>(opt);
  }
  std::string known;
  for (const auto& e : list_estimators()) known += (known.empty() ? "" : ", ") + e.name;
  throw InputError(fmt::format("unknown estimator '{}' (known: {})", name, known));
}

}  // namespace navbench::estimator

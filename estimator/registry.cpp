#include "estimator/registry.h"

#include "common/error.h"
#include "common/yaml_options.h"
#include "estimator/gyro_mag_detector.h"
#include "estimator/thesis_parallel_double.h"

namespace navbench::estimator {

std::vector<EstimatorInfo> list_estimators() {
  return {{"thesis-parallel-double",
           "the seed's parallel-board double integration (eq 2.23) as linear least squares in (sigma, sigma*offset)"},
          {"thesis-parallel-double-gnss", "the same, with every GNSS fix as a known position (2 m, 1 sigma) besides the reference points"},
          {"gyro-mag-consistency", "magnetic-disturbance detector: magnetometer heading gated against the gyro-propagated heading (the seed's proposal)"}};
}

std::vector<std::string> default_estimators() {
  return {"thesis-parallel-double", "thesis-parallel-double-gnss", "gyro-mag-consistency"};
}

std::unique_ptr<Estimator> make_estimator(const std::string& name, const YAML::Node& options, const std::string& file) {
  if (name == "thesis-parallel-double" || name == "thesis-parallel-double-gnss") {
    ThesisParallelDoubleOptions opt;
    opt.gnss_fixes = name == "thesis-parallel-double-gnss";
    load_options(options, file, name, opt);
    return std::make_unique<ThesisParallelDouble>(opt);
  }
  if (name == "gyro-mag-consistency") {
    GyroMagOptions opt;
    load_options(options, file, name, opt);
    return std::make_unique<GyroMagDetector>(opt);
  }
  std::string known;
  for (const auto& e : list_estimators()) known += (known.empty() ? "" : ", ") + e.name;
  throw InputError(fmt::format("unknown estimator '{}' (known: {})", name, known));
}

}  // namespace navbench::estimator

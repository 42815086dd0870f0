#include "estimator/disturbance/disturbance_tests.h"

#include <algorithm>

#include <fmt/format.h>

#include "common/error.h"

namespace navbench::estimator {
namespace {

class CombinedTest final : public DisturbanceTest {
 public:
  explicit CombinedTest(std::vector<std::unique_ptr<DisturbanceTest>> tests) : tests_(std::move(tests)) {}
  double update(const MagSample& s) override {
    double score = 0.0;
    for (auto& test : tests_) score = std::max(score, test->update(s));  // every test sees every sample
    return score;
  }

 private:
  std::vector<std::unique_ptr<DisturbanceTest>> tests_;
};

}  // namespace

const std::vector<std::string>& disturbance_test_names() {
  static const std::vector<std::string> names = {"field-norm", "dip-angle", "quasi-static", "gyro-consistency", "combined"};
  return names;
}

bool is_disturbance_test(const std::string& name) {
  const auto& names = disturbance_test_names();
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::unique_ptr<DisturbanceTest> make_disturbance_test(const std::string& name, const DisturbanceTestOptions& options,
                                                       const PlaceField& place) {
  if (name == "field-norm") return std::make_unique<FieldNormTest>(options.field_norm, place);
  if (name == "dip-angle") return std::make_unique<DipAngleTest>(options.dip_angle, place);
  if (name == "quasi-static") return std::make_unique<QuasiStaticTest>(options.quasi_static);
  if (name == "gyro-consistency") return std::make_unique<GyroConsistencyTest>(options.gyro_consistency, place);
  if (name == "combined") {
    if (options.combined.empty()) throw InputError("combined disturbance test: the list of tests it joins is empty");
    std::vector<std::unique_ptr<DisturbanceTest>> tests;
    for (const auto& part : options.combined) {
      if (part == "combined") throw InputError("combined disturbance test: it cannot join itself");
      tests.push_back(make_disturbance_test(part, options, place));
    }
    return std::make_unique<CombinedTest>(std::move(tests));
  }
  std::string known;
  for (const auto& n : disturbance_test_names()) known += (known.empty() ? "" : ", ") + n;
  throw InputError(fmt::format("unknown magnetic-disturbance test '{}' (known: {})", name, known));
}

}  // namespace navbench::estimator

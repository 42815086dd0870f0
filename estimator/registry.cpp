#include "estimator/registry.h"

#include <tuple>

#include "common/error.h"
#include "common/yaml_options.h"
#include "estimator/disturbance/disturbance_detector.h"
#include "estimator/gyro_mag_detector.h"
#include "estimator/ins/eskf.h"
#include "estimator/pdr.h"
#include "estimator/thesis_interpolation.h"
#include "estimator/thesis_parallel_double.h"

namespace navbench::estimator {

std::vector<EstimatorInfo> list_estimators() {
  return {{"thesis-parallel-double",
           "the seed's parallel-board double integration (eq 2.23) as linear least squares in (sigma, sigma*offset)"},
          {"thesis-parallel-double-gnss", "the same, with every GNSS fix as a known position (2 m, 1 sigma) besides the reference points"},
          {"thesis-parallel-single", "the seed's parallel-board single integration with direction (eq 2.25): speed |v| along the board's travel axis, Levenberg-Marquardt"},
          {"thesis-parallel-single-gnss", "the same, with every GNSS fix as a known position"},
          {"thesis-free-double", "the seed's free-moving double integration (eq 2.27-2.28) with scale, offset and gravity unknown, attitude from a gyro-accelerometer-magnetometer filter"},
          {"thesis-free-double-gnss", "the same, with every GNSS fix as a known position"},
          {"thesis-free-single", "the seed's free-moving single integration with direction (eq 2.29), Levenberg-Marquardt"},
          {"thesis-free-single-gnss", "the same, with every GNSS fix as a known position"},
          {"eskf", "aided INS: 32-state error-state Kalman filter (position, velocity, attitude, accelerometer and gyro bias and scale, step length, "
                   "the receiver's correlated error, the magnetometer's hard iron and sensitivity, a wheeled carrier's mount pitch) with GNSS, reference points, rest, carrier "
                   "constraints, steps and the magnetometer's field, and an RTS smoother"},
          {"dead-reckoning", "the same strapdown INS with no aiding after the static start (the baseline of what aiding buys)"},
          {"pdr", "pedestrian dead reckoning: every detected step a fixed 0.7 m along the board's heading from the orientation filter (a baseline)"},
          {"gyro-mag-consistency", "magnetic-disturbance detector: magnetometer heading gated against the gyro-propagated heading (the seed's proposal, fixed 3 deg gate)"},
          {"field-norm", "magnetic-disturbance detector: |B| against the start's (or WMM's)"},
          {"dip-angle", "magnetic-disturbance detector: angle between gravity and the field against the start's (or WMM's) inclination"},
          {"quasi-static", "magnetic-disturbance detector: spread of the field turned into the gyro's frame over a window (Afzal et al. 2011)"},
          {"gyro-consistency", "magnetic-disturbance detector: measured field direction against one carried by the gyro, gate widening with rotation; "
                               "the disturbance study's winner (docs/disturbance.md)"},
          {"combined", "magnetic-disturbance detector: the largest of field-norm, dip-angle and gyro-consistency"}};
}

std::vector<std::string> default_estimators() {
  return {"thesis-parallel-double", "thesis-parallel-double-gnss", "thesis-parallel-single", "thesis-parallel-single-gnss",
          "thesis-free-double",     "thesis-free-double-gnss",     "thesis-free-single",     "thesis-free-single-gnss",
          "eskf", "dead-reckoning", "pdr", "gyro-mag-consistency", "gyro-consistency"};
}

std::unique_ptr<Estimator> make_estimator(const std::string& name, const YAML::Node& options, const std::string& file) {
  if (name == "thesis-parallel-double" || name == "thesis-parallel-double-gnss") {
    ThesisParallelDoubleOptions opt;
    opt.gnss_fixes = name == "thesis-parallel-double-gnss";
    load_options(options, file, name, opt);
    return std::make_unique<ThesisParallelDouble>(opt);
  }
  for (const auto& [base, free_board, integration] :
       {std::tuple{"thesis-parallel-single", false, Integration::kSingle}, std::tuple{"thesis-free-double", true, Integration::kDouble},
        std::tuple{"thesis-free-single", true, Integration::kSingle}}) {
    if (name != base && name != std::string(base) + "-gnss") continue;
    ThesisInterpolationOptions opt;
    opt.gnss_fixes = name != base;
    load_options(options, file, name, opt);
    return std::make_unique<ThesisInterpolation>(name, free_board, integration, opt);
  }
  if (name == "eskf" || name == "dead-reckoning") {
    ins::EskfOptions opt;
    opt.dead_reckoning = name == "dead-reckoning";
    load_options(options, file, name, opt);
    if (const std::string why = mag_gate_error(opt.mag_gate); !why.empty()) {
      const long line = options.IsMap() && options["mag_gate"] ? options["mag_gate"].Mark().line + 1 : 0;
      throw InputError(file, line, name + ".mag_gate", why);
    }
    return std::make_unique<Eskf>(opt);
  }
  if (name == "pdr") {
    PdrOptions opt;
    load_options(options, file, name, opt);
    return std::make_unique<Pdr>(opt);
  }
  if (name == "gyro-mag-consistency") {
    GyroMagOptions opt;
    load_options(options, file, name, opt);
    return std::make_unique<GyroMagDetector>(opt);
  }
  if (is_disturbance_test(name)) {
    DisturbanceDetectorOptions opt;
    // every test flags at its own gate: where the disturbance study's winner flags too
    // (gyro-consistency at 1.0 since 2026-12-25, docs/disturbance.md)
    load_options(options, file, name, opt);
    return std::make_unique<DisturbanceDetector>(name, opt);
  }
  std::string known;
  for (const auto& e : list_estimators()) known += (known.empty() ? "" : ", ") + e.name;
  throw InputError(fmt::format("unknown estimator '{}' (known: {})", name, known));
}

}  // namespace navbench::estimator

#pragma once
// estimate.json: the typed estimate's calibration and diagnostics, and which track
// estimate.csv holds (schema in docs/formats.md). The tracks themselves are estimate.csv /
// estimate.tum (the primary: smoothed when there is one) and estimate_causal.csv / .tum
// (the causal one, when both are given). External estimators may write the same; the
// reader checks every field and names the file and the field in its errors.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "estimator/estimate.h"

namespace navbench::estimator {

nlohmann::ordered_json estimate_json(const Estimate& estimate);

// What estimate.json holds (the tracks stay empty: they are separate files).
struct EstimateFile {
  TrackKind primary = TrackKind::kSmoothed;  // the kind of the track in estimate.csv / .tum
  Calibration calibration;
  Diagnostics diagnostics;
};
EstimateFile parse_estimate_json(const nlohmann::json& j, const std::string& file);
EstimateFile read_estimate_json(const std::filesystem::path& path);

}  // namespace navbench::estimator

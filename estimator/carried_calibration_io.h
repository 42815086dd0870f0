#pragma once
// calibration.json: the carried calibration (carried_calibration.h), written atomically; a
// malformed file is an error naming the file and the field.
#include <filesystem>

#include "estimator/carried_calibration.h"

namespace navbench::estimator {

void write_carried_calibration(const std::filesystem::path& path, const CarriedCalibration& c);
CarriedCalibration read_carried_calibration(const std::filesystem::path& path);

}  // namespace navbench::estimator

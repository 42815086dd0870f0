#pragma once
// BROAD trials (Laidig, Caruso, Cereatti, Seel, Data 6(7), 2021; CC BY 4.0) turned into the
// bench's SI recording (imu.csv, imu_session.json) and its answer key (orientation.csv).
// Read with the HDF5 C++ library. A missing dataset or attribute, a wrong shape or a
// non-finite IMU sample is an error naming the file and the dataset.
#include <filesystem>

#include "common/imu_recording.h"
#include "common/orientation_truth.h"

namespace navbench::realdata {

inline constexpr const char* kBroadCitation =
    "D. Laidig, M. Caruso, A. Cereatti, T. Seel, \"BROAD - A Benchmark for Robust Inertial Orientation Estimation\", "
    "Data 6(7):72, 2021, doi:10.3390/data6070072 (CC BY 4.0)";

struct BroadTrial {
  ImuRecording recording;
  OrientationTruth answer;
};

BroadTrial read_broad_trial(const std::filesystem::path& hdf5_file);

// Writes OUT/recording/{imu.csv, imu_session.json} and OUT/answer/orientation.csv.
void write_imported(const std::filesystem::path& out, const ImuRecording& recording, const OrientationTruth* answer);

}  // namespace navbench::realdata
